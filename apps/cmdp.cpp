// cmdp: the command-line tool. It only wires the library together; see docs/ for the concepts.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cmdp/error.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/sim/box2d_simulator.hpp"

using json = nlohmann::ordered_json;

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
