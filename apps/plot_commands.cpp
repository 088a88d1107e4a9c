#include "plot_commands.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>

#include "cmdp/api/evaluation.hpp"
#include "cmdp/api/view.hpp"
#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/mdp/feedback_option.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/policy/composite_executor.hpp"
#include "cmdp/rng.hpp"
#include "run_method.hpp"

namespace cmdp_app {
namespace {

}  // namespace

int cmd_plot(const PlotArgs& a) {
  if (a.output.empty()) throw cmdp::InputError("cmdp", 0, "cmdp plot needs -o FILE (.png or .svg; .gif for animation)");
  if (a.flights < 1 || a.flights > 10000) throw cmdp::InputError("cmdp", 0, "--flights must be between 1 and 10000");
  cmdp::Projection projection;
  try {
    projection = cmdp::parse_projection(a.projection);
  } catch (const std::invalid_argument& e) {
    throw cmdp::InputError("cmdp", 0, std::string("--projection: ") + e.what());
  }
  cmdp::PlanArtifact art = cmdp::read_plan_file(a.file);
  if (!art.complete)
    throw cmdp::InputError(a.file, 0, "this plan is unfinished: run 'cmdp plan --resume " + a.file + "' first");
  const cmdp::Scene& scene = art.scene;
  const cmdp::Plan& plan = *art.plan;
  const std::uint64_t seed = a.has_seed ? a.seed : art.options.seed;
  cmdp::PlotOptions po;
  po.width = a.width;
  po.height = a.height;
  const std::string name = scene.name + ", " + cmdp::to_string(plan.method) + " (" + std::to_string(plan.mdp.num_states()) + " states)";

  const auto engine = cmdp::make_engine(scene, art.engine, a.file);
  const auto simulator = engine->make_simulator();
  cmdp::Simulator& sim = *simulator;
  const auto noise = cmdp::make_noise_model(scene);
  // The executed path: the controller believes the plan's scene, the path runs in the world.
  const std::optional<cmdp::Perturbation> perturbation = parse_perturb(a.perturb);
  if (perturbation && a.kind == "options")
    throw cmdp::InputError("cmdp", 0, "--perturb changes the executed path: use it with value, rollout or animation");
  if (!a.engine.empty() && a.kind == "options")
    throw cmdp::InputError("cmdp", 0, "--engine runs the executed path: use it with value, rollout or animation");
  const cmdp::Scene world = evaluation_world(scene, perturbation);
  std::vector<cmdp::Pose> path;
  cmdp::TrialResult trial;
  if (a.kind == "value" || a.kind == "rollout" || a.kind == "animation") {
    auto controller = cmdp::make_executor(scene, *engine, plan);
    const auto world_engine = cmdp::trials_engine(world, art, *engine, a.engine, "--engine", a.file);
    const auto world_sim = world_engine->make_simulator();
    trial = cmdp::rollout(world, *cmdp::make_noise_model(world), *controller, *world_sim, seed, a.trial, &path);
  }
  const std::string outcome = trial.success ? "reached the goal in " + std::to_string(trial.steps) + " steps"
                                            : "did not reach the goal";
  if (a.kind == "value") {
    po.title = name + ": value" + (projection == cmdp::Projection::XTheta ? " (x-theta)" : "") + ", one path";
    cmdp::plot_value(a.output, scene, plan.mdp, cmdp::state_values(plan), path, po, projection);
  } else if (a.kind == "rollout") {
    po.title = name + ": trial " + std::to_string(a.trial) + " (seed " + std::to_string(seed) + ")" +
               (a.engine.empty() ? "" : " in " + a.engine) + ", " + outcome;
    cmdp::plot_rollout(a.output, world, path, po);
  } else if (a.kind == "animation") {
    po.title = name + ", " + outcome;
    cmdp::animate_rollout(a.output, world, path, po);
  } else if (a.kind == "options") {
    // The cone (Fig. 2): the executor's first search from trial `a.trial`'s start pose picks a
    // target; the feedback law flies there `flights` times under noise.
    const bool has_options = !plan.mdp.option_target.empty();
    cmdp::OptionCone cone;
    if (has_options) {
      const cmdp::CompositeExecutor executor(scene, engine->make_checker(), plan.mdp, plan.solution, *plan.tree,
                                             plan.executor);
      cone.origin = cmdp::start_pose(scene, sim, seed, a.trial);
      const std::uint32_t target = executor.search(cone.origin);
      cone.target = plan.mdp.states[target];
      for (int m = 0; m < a.flights; ++m) {
        cmdp::CounterRng rng(seed, cmdp::Stream::Validation, static_cast<std::uint64_t>(a.trial), target,
                             static_cast<std::uint64_t>(m));
        std::vector<cmdp::Pose> flight;
        cmdp::fly_feedback(scene, *noise, sim, *plan.tree, plan.mdp.states, cone.origin, cone.target,
                           plan.executor.flight, rng, &flight);
        cone.flights.push_back(std::move(flight));
      }
    } else {
      std::fprintf(stderr, "note: %s has no feedback options (a %s plan); the picture says so\n", a.file.c_str(),
                   cmdp::to_string(plan.method));
    }
    po.title = name + ": feedback options" + (has_options ? ", and " + std::to_string(a.flights) + " flights from a start" : "");
    cmdp::plot_options(a.output, scene, plan.mdp, has_options ? &cone : nullptr, po);
  } else {
    throw cmdp::InputError("cmdp", 0, "--kind must be value, rollout, options or animation, got '" + a.kind + "'");
  }
  if (path.empty()) std::printf("wrote %s\n", a.output.c_str());
  else std::printf("wrote %s (trial %d %s)\n", a.output.c_str(), a.trial, outcome.c_str());
  return 0;
}

std::vector<cmdp::SweepPoint> read_sweep_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw cmdp::InputError(path, 0, "cannot open this file");
  std::string line;
  if (!std::getline(in, line) || line.rfind("method,samples,depth,success_rate,mean_steps", 0) != 0)
    throw cmdp::InputError(path, 1, "not a cmdp sweep CSV (expected the header 'method,samples,depth,success_rate,mean_steps,...')");
  std::vector<cmdp::SweepPoint> points;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string item; std::getline(ss, item, ',');) f.push_back(item);
    if (f.size() < 5) throw cmdp::InputError(path, number, "expected at least 5 comma-separated fields");
    cmdp::SweepPoint p;
    const std::optional<cmdp::Method> method = cmdp::parse_method(f[0]);
    if (!method || !cmdp::builds_transitions(*method))
      throw cmdp::InputError(path, number, "method must be full or composite, got '" + f[0] + "'");
    const auto num = [&](const std::string& s, const char* what, bool allow_empty) {
      if (s.empty() && allow_empty) return std::nan("");
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(s, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != s.size()) throw cmdp::InputError(path, number, std::string(what) + " '" + s + "' is not a number");
      return v;
    };
    p.samples = num(f[1], "samples", false);
    p.method = *method;
    p.depth = p.method == cmdp::Method::Composite ? num(f[2], "depth", false) : 0.0;
    p.success_rate = num(f[3], "success_rate", false);
    p.mean_steps = num(f[4], "mean_steps", true);
    if (!(p.samples >= 1) || !(p.success_rate >= 0 && p.success_rate <= 1))
      throw cmdp::InputError(path, number, "samples must be >= 1 and success_rate in [0, 1]");
    points.push_back(p);
  }
  if (points.empty()) throw cmdp::InputError(path, 0, "no rows after the header");
  return points;
}

int cmd_plot_sweep(const PlotSweepArgs& a) {
  if (a.output.empty()) throw cmdp::InputError("cmdp", 0, "cmdp plot-sweep needs -o FILE.png|.svg");
  cmdp::PlotOptions po;
  po.width = a.width;
  po.height = a.height;
  cmdp::plot_sweep(a.output, read_sweep_csv(a.file), po);
  std::printf("wrote %s\n", a.output.c_str());
  return 0;
}

CLI::Option* add_plot_options(CLI::App* cmd, PlotArgs& a) {
  cmd->add_option("plan", a.file, "plan file")->required();
  cmd->add_option("-o,--output", a.output, "picture (.png or .svg; .gif for --kind animation)")->required();
  cmd->add_option("--kind", a.kind, "value | rollout | options | animation")
      ->capture_default_str()
      ->check(CLI::IsMember({"value", "rollout", "options", "animation"}));
  cmd->add_option("--projection", a.projection, "value: xy | xtheta")
      ->capture_default_str()
      ->check(CLI::IsMember({"xy", "xtheta"}));
  auto* seed = cmd->add_option("--seed", a.seed, "seed of the executed path (default: the plan's)")
                   ->check(CLI::NonNegativeNumber);
  cmd->add_option("--trial", a.trial, "which evaluation trial to draw (value, rollout, animation)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--width", a.width, "pixels")->capture_default_str()->check(CLI::Range(100, 10000));
  cmd->add_option("--height", a.height, "pixels")->capture_default_str()->check(CLI::Range(100, 10000));
  cmd->add_option("--flights", a.flights, "options: noisy flights drawn for one option")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--engine", a.engine, "value, rollout, animation: the path runs in this physics engine (default: the plan's)");
  return seed;
}

void add_plot_sweep_options(CLI::App* cmd, PlotSweepArgs& a) {
  cmd->add_option("csv", a.file, "CSV written by cmdp sweep")->required();
  cmd->add_option("-o,--output", a.output, "picture (.png or .svg)")->required();
  cmd->add_option("--width", a.width, "pixels")->capture_default_str()->check(CLI::Range(100, 10000));
  cmd->add_option("--height", a.height, "pixels")->capture_default_str()->check(CLI::Range(100, 10000));
}

int cmd_view(const ViewArgs& a) {
  std::vector<cmdp::PlanArtifact> arts;
  arts.reserve(a.files.size());
  for (const std::string& f : a.files) arts.push_back(cmdp::read_plan_file(f));
  std::vector<const cmdp::PlanArtifact*> plans;
  for (const auto& art : arts) plans.push_back(&art);
  cmdp::ViewRequest r;
  r.files = a.files;
  r.trials = a.trials;
  if (a.has_seed) r.seed = a.seed;
  r.threads = a.threads;
  r.progress = !a.quiet;
  r.perturb = a.perturb;
  r.engine = a.engine;
  r.shown = a.rollouts;
  r.max_options = a.max_options;
  const cmdp::ViewSummary summary = cmdp::write_view(a.output, plans, r);
  for (std::size_t i = 0; i < summary.plans.size(); ++i) {
    const auto& p = summary.plans[i];
    std::printf("%s: %zu states, %zu feedback options drawn", a.files[i].c_str(), p.states, p.options);
    if (p.trials > 0) std::printf(", %zu rollouts kept of %d (%d reached the goal)", p.rollouts, p.trials, p.successes);
    std::printf("\n");
  }
  std::printf("wrote %s (%.1f MB): open it in a browser\n", a.output.c_str(), summary.bytes / 1e6);
  return 0;
}

CLI::Option* add_view_options(CLI::App* cmd, ViewArgs& a) {
  cmd->add_option("plans", a.files, "plan files (several: side by side, one camera, the same trials)")->required();
  cmd->add_option("-o,--output", a.output, "the page to write (.html)")->required();
  cmd->add_option("--trials", a.trials, "evaluation trials rolled out per plan (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  auto* seed = cmd->add_option("--seed", a.seed, "seed of the rollouts (default: each plan's)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", a.threads, "worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("--engine", a.engine, "run the rollouts in this physics engine (default: the plan's)");
  cmd->add_option("--rollouts", a.rollouts, "which rollouts the page keeps: all | failures | successes")
      ->capture_default_str()
      ->check(CLI::IsMember({"all", "failures", "successes"}));
  cmd->add_option("--max-options", a.max_options, "feedback options drawn at most (evenly strided)")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  cmd->add_flag("--quiet", a.quiet, "no progress bars");
  return seed;
}

}  // namespace cmdp_app
