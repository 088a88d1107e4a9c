// cmdp: the command-line tool. It only wires the library together; see docs/ for the concepts.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cmdp/baselines/waypoint.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/policy/mdp_policy.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/sim/box2d_simulator.hpp"

#include "run_method.hpp"

using json = nlohmann::ordered_json;
using cmdp_app::print_summary;
using cmdp_app::run_method;
using cmdp_app::RunArgs;

namespace {

// "A,B,C" -> three finite numbers, or an InputError naming the option.
std::vector<double> parse_triple(const std::string& text, const std::string& option, const std::string& form) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw cmdp::InputError("cmdp", 0, option + " expects " + form + ", got '" + text + "' ('" + item + "' is not a finite number)");
    out.push_back(v);
  }
  if (out.size() != 3 || (!text.empty() && text.back() == ','))
    throw cmdp::InputError("cmdp", 0, option + " expects " + form + " (three numbers), got '" + text + "'");
  return out;
}

int cmd_scenes() {
  for (const auto& b : cmdp::builtin_scenes()) {
    const cmdp::Scene s = cmdp::parse_scene(b.text, b.file);
    std::printf("%-16s %s (%zu goal region%s; %s)\n", b.name, s.description.c_str(), s.goals.size(),
                s.goals.size() == 1 ? "" : "s", b.file);
  }
  return 0;
}

struct SimulateArgs {
  std::string scene, pose, command;
  int steps = 10;
  unsigned long long seed = 0;
  double sigma = 0.0;
  bool has_sigma = false;
  bool json = false, engine_only = false;
};

int cmd_simulate(const SimulateArgs& a) {
  cmdp::Scene scene = cmdp::load_scene(a.scene);
  const auto p = parse_triple(a.pose, "--pose", "X,Y,THETA");
  const auto c = parse_triple(a.command, "--command", "VX,VY,OMEGA");
  if (a.steps < 0) throw cmdp::InputError("cmdp", 0, "--steps must not be negative");
  if (a.has_sigma) {
    if (!(a.sigma >= 0) || !std::isfinite(a.sigma)) throw cmdp::InputError("cmdp", 0, "--sigma must be a finite number >= 0");
    scene.noise.sigma.fill(a.sigma);
  }
  const auto noise = cmdp::make_noise_model(scene);
  cmdp::SimOptions opt;
  opt.analytic_free_space = !a.engine_only;
  cmdp::Box2DSimulator sim(scene, opt);
  cmdp::Pose pose{p[0], p[1], p[2]};
  const cmdp::Twist command{c[0], c[1], c[2]};

  json steps = json::array();
  auto record = [&](int k, bool engine) {
    json row;
    row["step"] = k;
    row["x"] = pose.x;
    row["y"] = pose.y;
    row["theta"] = pose.theta;
    row["valid"] = sim.is_valid(pose);
    row["in_contact"] = sim.in_contact(pose);
    row["clearance"] = sim.clearance(pose);
    row["engine"] = engine;
    row["goal"] = scene.goal_index(pose) >= 0 ? json(scene.goals[scene.goal_index(pose)].name) : json(nullptr);
    steps.push_back(row);
  };
  record(0, false);
  for (int k = 1; k <= a.steps; ++k) {
    cmdp::CounterRng rng(a.seed, cmdp::Stream::Simulate, static_cast<std::uint64_t>(k));
    const cmdp::Twist w = noise->sample(pose, command, rng);
    const auto before = sim.stats().engine_calls;
    pose = sim.propagate(pose, command, w, scene.physics.dt);
    record(k, sim.stats().engine_calls > before);
  }

  if (a.json) {
    json out;
    out["scene"] = scene.name;
    out["seed"] = a.seed;
    out["dt"] = scene.physics.dt;
    out["sigma"] = scene.noise.sigma;
    out["command"] = {command.vx, command.vy, command.omega};
    out["steps"] = steps;
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("%4s %10s %10s %10s %6s %8s %10s %6s\n", "step", "x", "y", "theta", "valid", "contact", "clearance",
                "engine");
    for (const auto& r : steps)
      std::printf("%4d %10.5f %10.5f %10.5f %6s %8s %10.5f %6s\n", r["step"].get<int>(), r["x"].get<double>(),
                  r["y"].get<double>(), r["theta"].get<double>(), r["valid"].get<bool>() ? "yes" : "no",
                  r["in_contact"].get<bool>() ? "yes" : "no", r["clearance"].get<double>(),
                  r["engine"].get<bool>() ? "yes" : "no");
  }
  return 0;
}


int cmd_run(const RunArgs& a) {
  const json report = run_method(cmdp::load_scene(a.scene), a);
  if (a.json) std::cout << report.dump(2) << "\n";
  else print_summary(report);
  return 0;
}

struct TuneArgs {
  std::string scene = "peg_in_hole";
  int trials = 500;
  unsigned long long seed = 1;
  int threads = 0;
};

int cmd_tune_waypoint(const TuneArgs& a) {
  const cmdp::Scene scene = cmdp::load_scene(a.scene);
  cmdp::EvalOptions eo;
  eo.trials = a.trials;
  eo.seed = a.seed;
  eo.threads = cmdp::resolve_threads(a.threads);
  const auto grid = cmdp::tune_waypoint(scene, eo, {0.0, 0.03, 0.06, 0.1, 0.2}, {0.03, 0.05, 0.1, 0.2}, {0, 2, 3, 6});
  std::printf("%-8s %-10s %-7s %-6s %9s %10s\n", "margin", "waypoint_y", "arrive", "retry", "success%", "mean_steps");
  for (const auto& c : grid)
    std::printf("%-8.2f %-10.2f %-7.2f %-6d %9.1f %10.2f\n", c.margin, c.plan.waypoint.y, c.plan.arrive,
                c.plan.retry_after, 100 * c.evaluation.success_rate, c.evaluation.mean_steps);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cmdp: near-optimal contact-leveraging manipulation policies under action uncertainty"};
  app.set_version_flag("--version", std::string("cmdp ") + CMDP_VERSION);
  app.require_subcommand(1);

  app.add_subcommand("scenes", "list the built-in scenes");

  SimulateArgs sim;
  auto* simulate = app.add_subcommand("simulate", "propagate one pose under a constant noisy command");
  simulate->add_option("--scene", sim.scene, "scene file or built-in name")->required();
  simulate->add_option("--pose", sim.pose, "start pose X,Y,THETA")->required();
  simulate->add_option("--command", sim.command, "commanded twist VX,VY,OMEGA (unit norm in the paper)")->required();
  simulate->add_option("--steps", sim.steps, "number of steps of length dt")->capture_default_str();
  simulate->add_option("--seed", sim.seed, "noise seed")->capture_default_str();
  auto* sigma_opt = simulate->add_option("--sigma", sim.sigma, "override the scene's noise sigma (all axes)");
  simulate->add_flag("--json", sim.json, "print one JSON object");
  simulate->add_flag("--engine-only", sim.engine_only, "run every step through Box2D (no analytic free-space path)");

  RunArgs run;
  auto* run_cmd = app.add_subcommand("run", "plan (where the method plans) and evaluate in one process");
  run_cmd->add_option("--scene", run.scene, "scene file or built-in name")->capture_default_str();
  run_cmd->add_option("--method", run.method, "full | composite | waypoint")->capture_default_str();
  std::string contact_test = "probe", tau = "distance";
  run_cmd->add_option("--depth", run.plan.composite.depth, "composite: cloud depth n (sigmas)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 20.0));
  run_cmd->add_option("--contact-test", contact_test, "composite: probe (Alg. 1) | clearance")
      ->capture_default_str()
      ->check(CLI::IsMember({"probe", "clearance"}));
  run_cmd->add_option("--decimate-radius", run.plan.composite.decimate_radius, "composite: decimation radius r")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  run_cmd->add_option("--decimate-k", run.plan.composite.decimate_neighbours,
                      "composite: drop states with more than k neighbours within r (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  run_cmd->add_option("--far-radius", run.plan.composite.far_radius, "composite: NUMTOOFAR distance")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 10.0));
  run_cmd->add_option("--max-targets", run.plan.composite.max_targets, "composite: options per surface point")
      ->capture_default_str();
  run_cmd->add_option("--tau", tau, "composite: distance (the paper) | measured")
      ->capture_default_str()
      ->check(CLI::IsMember({"distance", "measured"}));
  run_cmd->add_option("--samples", run.plan.samples, "sampled states")->capture_default_str();
  run_cmd->add_option("--goal-samples", run.plan.goal_samples, "explicit states per goal region")->capture_default_str();
  run_cmd->add_option("--sims", run.plan.samples_per_action,
                      "Monte Carlo outcomes per state and action (default: 24 full, 12 composite)")
      ->check(CLI::Range(1, 100000));
  run_cmd->add_option("--action-resolution", run.plan.action_resolution, "1: 26 actions, 2: 98, 3: 218")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  run_cmd->add_option("--trials", run.trials, "evaluation trials")->capture_default_str();
  run_cmd->add_option("--seed", run.plan.seed, "seed for planning and evaluation")->capture_default_str();
  run_cmd->add_option("--threads", run.plan.threads, "worker threads (0: all cores)")->capture_default_str();
  run_cmd->add_flag("--json", run.json, "print one JSON object");
  run_cmd->add_flag("--engine-only", run.engine_only, "every step through Box2D (no analytic free-space path)");
  run_cmd->add_flag("--quiet", run.quiet, "no progress bars");
  run_cmd->add_option("--waypoint-margin", run.waypoint_margin, "waypoint: clearance of the pre-insertion waypoint")
      ->capture_default_str();
  run_cmd->add_option("--waypoint-arrive", run.waypoint_arrive, "waypoint: distance at which it is reached")
      ->capture_default_str();
  run_cmd->add_option("--waypoint-retry", run.waypoint_retry,
                      "waypoint: back up and retry after this many steps without progress (0: never)")
      ->capture_default_str();

  TuneArgs tune;
  auto* tune_cmd = app.add_subcommand("tune-waypoint", "grid-search the waypoint controller's parameters");
  tune_cmd->add_option("--scene", tune.scene, "scene file or built-in name")->capture_default_str();
  tune_cmd->add_option("--trials", tune.trials, "trials per grid point")->capture_default_str();
  tune_cmd->add_option("--seed", tune.seed, "evaluation seed (use another than the one you report)")
      ->capture_default_str();
  tune_cmd->add_option("--threads", tune.threads, "worker threads (0: all cores)")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "cmdp: error: " << e.what() << "\n(run 'cmdp --help' for usage)\n";
    return 2;
  }

  try {
    if (app.got_subcommand("scenes")) return cmd_scenes();
    if (app.got_subcommand("run")) {
      run.plan.composite.test = cmdp::parse_contact_test(contact_test);
      run.plan.composite.tau = cmdp::parse_tau_mode(tau);
      return cmd_run(run);
    }
    if (app.got_subcommand("tune-waypoint")) return cmd_tune_waypoint(tune);
    if (app.got_subcommand("simulate")) {
      sim.has_sigma = sigma_opt->count() > 0;
      return cmd_simulate(sim);
    }
  } catch (const cmdp::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cmdp: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
