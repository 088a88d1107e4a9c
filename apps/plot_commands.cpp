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

// One CSV line's fields; a field may be quoted ("a, b" and "" for a quote inside).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> f(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      f.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      f.emplace_back();
    } else if (c != '\r') {
      f.back() += c;
    }
  }
  return f;
}

double parse_csv_number(const std::string& path, int line, const std::string& column, const std::string& s) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !std::isfinite(v))
    throw cmdp::InputError(path, line, column + " '" + s + "' is not a number");
  return v;
}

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
      return s.empty() && allow_empty ? std::nan("") : parse_csv_number(path, number, what, s);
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

std::vector<cmdp::SuccessCurve> read_curves_csv(const std::string& path, PlotCurvesArgs& a) {
  std::ifstream in(path);
  if (!in) throw cmdp::InputError(path, 0, "cannot open this file");
  std::string line;
  if (!std::getline(in, line)) throw cmdp::InputError(path, 1, "empty file: expected a header line");
  const std::vector<std::string> header = csv_fields(line);
  const auto column = [&](const std::string& name) -> int {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  if (a.x.empty()) {
    if (header.size() < 2) throw cmdp::InputError(path, 1, "the header has one column: name the x column with --x");
    a.x = header[1];
  }
  const int xi = column(a.x);
  std::vector<int> series;  // the series columns the CSV has
  for (const std::string& name : a.series)
    if (column(name) >= 0) series.push_back(column(name));
  const int ri = column("success_rate"), li = column("ci_lo"), hi = column("ci_hi");
  if (xi < 0) throw cmdp::InputError(path, 1, "no column '" + a.x + "' in the header (--x)");
  if (ri < 0 || li < 0 || hi < 0)
    throw cmdp::InputError(path, 1, "the header needs the columns success_rate, ci_lo and ci_hi (cmdp robustness's CSV has them)");
  std::vector<cmdp::SuccessCurve> curves;
  std::vector<std::vector<int>> lines;  // each point's line, for the error of a repeated x
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = csv_fields(line);
    if (f.size() != header.size())
      throw cmdp::InputError(path, number, std::to_string(f.size()) + " fields where the header has " + std::to_string(header.size()));
    std::string label;
    for (int c : series) label += (label.empty() ? "" : ", ") + f[c];
    if (label.empty()) label = a.x;
    auto it = std::find_if(curves.begin(), curves.end(), [&](const cmdp::SuccessCurve& c) { return c.label == label; });
    if (it == curves.end()) {
      curves.push_back({label, {}, {}, {}, {}});
      lines.emplace_back();
      it = curves.end() - 1;
    }
    const double x = parse_csv_number(path, number, a.x, f[xi]);
    if (a.log_x && !(x > 0))
      throw cmdp::InputError(path, number, "--log-x needs every " + a.x + " positive, got " + f[xi]);
    const double r = parse_csv_number(path, number, "success_rate", f[ri]);
    const double lo = parse_csv_number(path, number, "ci_lo", f[li]);
    const double up = parse_csv_number(path, number, "ci_hi", f[hi]);
    if (!(0 <= lo && lo <= r && r <= up && up <= 1))
      throw cmdp::InputError(path, number, "expected 0 <= ci_lo <= success_rate <= ci_hi <= 1");
    const std::size_t k = static_cast<std::size_t>(it - curves.begin());
    const auto dup = std::find(it->x.begin(), it->x.end(), x);
    if (dup != it->x.end())
      throw cmdp::InputError(path, number, "'" + label + "' has a second point at " + a.x + " = " + f[xi] + " (the first on line " +
                                               std::to_string(lines[k][dup - it->x.begin()]) +
                                               "): the CSV has another axis; plot a file of one axis");
    it->x.push_back(x);
    it->rate.push_back(r);
    it->lo.push_back(lo);
    it->hi.push_back(up);
    lines[k].push_back(number);
  }
  if (curves.empty()) throw cmdp::InputError(path, 0, "no rows after the header");
  for (cmdp::SuccessCurve& c : curves) {  // lines drawn in the order of x
    std::vector<std::size_t> order(c.x.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return c.x[i] < c.x[j]; });
    cmdp::SuccessCurve sorted{c.label, {}, {}, {}, {}};
    for (std::size_t i : order) {
      sorted.x.push_back(c.x[i]);
      sorted.rate.push_back(c.rate[i]);
      sorted.lo.push_back(c.lo[i]);
      sorted.hi.push_back(c.hi[i]);
    }
    c = std::move(sorted);
  }
  return curves;
}

int cmd_plot_curves(PlotCurvesArgs a) {
  const std::vector<cmdp::SuccessCurve> curves = read_curves_csv(a.file, a);
  cmdp::PlotOptions po;
  po.width = a.width;
  po.height = a.height;
  po.title = a.title;
  const std::string xlabel = a.xlabel.empty() ? a.x : a.xlabel;
  if (po.title.empty()) po.title = "success against " + xlabel;
  cmdp::plot_success_curves(a.output, curves, xlabel, po, a.log_x);
  std::printf("wrote %s (%zu curve%s)\n", a.output.c_str(), curves.size(), curves.size() == 1 ? "" : "s");
  return 0;
}

void add_plot_curves_options(CLI::App* cmd, PlotCurvesArgs& a) {
  cmd->add_option("csv", a.file, "CSV with a header naming the x column, success_rate, ci_lo, ci_hi (cmdp robustness's)")->required();
  cmd->add_option("-o,--output", a.output, "picture (.png or .svg)")->required();
  cmd->add_option("--x", a.x, "the column across (default: the second)");
  cmd->add_option("--series", a.series, "a curve per combination of these columns' values (those the CSV has)")
      ->capture_default_str();
  cmd->add_option("--xlabel", a.xlabel, "the x axis's label (default: the column's name)");
  cmd->add_option("--title", a.title, "the picture's title (default: success against the x label)");
  cmd->add_flag("--log-x", a.log_x, "a logarithmic x axis, ticked at the points' values");
  cmd->add_option("--width", a.width, "pixels")->capture_default_str()->check(CLI::Range(100, 10000));
  cmd->add_option("--height", a.height, "pixels")->capture_default_str()->check(CLI::Range(100, 10000));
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
