#include "scene_commands.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <vector>

#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/api/report.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/scene.hpp"

namespace cmdp_app {

using json = nlohmann::ordered_json;

namespace {
// "A,B,C,..." -> n finite numbers, or an InputError naming the option.
std::vector<double> parse_numbers(const std::string& text, const std::string& option, std::size_t n,
                                  const std::string& form) {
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
  if (out.size() != n || (!text.empty() && text.back() == ','))
    throw cmdp::InputError("cmdp", 0, option + " expects " + form + " (" + std::to_string(n) + " numbers), got '" + text + "'");
  return out;
}

// "X,Y,THETA" or "VX,VY,VZ,WX,WY,WZ": the space's names, upper case.
std::string form_of(const cmdp::StateSpace& space, bool twist) {
  std::string f;
  for (int i = 0; i < (twist ? space.twist_dim() : space.dim()); ++i) {
    std::string n = twist ? space.twist_name(i) : space.axis_name(i);
    for (char& c : n) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    f += (i ? "," : "") + n;
  }
  return f;
}

}  // namespace

int cmd_scenes() {
  for (const auto& b : cmdp::builtin_scenes()) {
    const cmdp::Scene s = cmdp::parse_scene(b.text, b.file);
    std::printf("%-16s %s (%zu goal region%s; %s)\n", b.name, s.description.c_str(), s.goals.size(),
                s.goals.size() == 1 ? "" : "s", b.file);
  }
  return 0;
}


int cmd_simulate(const SimulateArgs& a) {
  cmdp::Scene scene = cmdp::load_scene(a.scene);
  const cmdp::StateSpace& space = *scene.space;
  const auto p = parse_numbers(a.pose, "--pose", space.dim(), form_of(space, false));
  const auto c = parse_numbers(a.command, "--command", space.twist_dim(), form_of(space, true));
  if (a.steps < 0) throw cmdp::InputError("cmdp", 0, "--steps must not be negative");
  if (a.has_sigma) {
    if (!(a.sigma >= 0) || !std::isfinite(a.sigma)) throw cmdp::InputError("cmdp", 0, "--sigma must be a finite number >= 0");
    scene.noise.sigma.assign(scene.noise.sigma.size(), a.sigma);
  }
  const auto noise = cmdp::make_noise_model(scene);
  cmdp::EngineOptions def;
  def.name = a.engine;
  def.analytic_free_space = !a.engine_only;
  const auto engine = cmdp::make_engine(scene, def);
  const auto simulator = engine->make_simulator();
  cmdp::Simulator& sim = *simulator;
  cmdp::Pose pose;
  for (int i = 0; i < space.dim(); ++i) pose[i] = p[i];
  pose = cmdp::pose_to_planner(scene, pose);  // --pose and the table in the scene's units
  cmdp::check_pose(scene, pose, "cmdp", 0, "--pose");
  cmdp::Twist command;
  for (int i = 0; i < space.twist_dim(); ++i) command[i] = c[i];

  json steps = json::array();
  auto record = [&](int k, bool engine) {
    json row;
    row["step"] = k;
    const cmdp::Pose shown = cmdp::pose_to_scene(scene, pose);
    for (int i = 0; i < scene.space->dim(); ++i) row[scene.space->axis_name(i)] = shown[i];
    row["valid"] = sim.is_valid(pose);
    row["in_contact"] = sim.in_contact(pose);
    row["clearance"] = scene.units.to_scene(sim.clearance(pose));
    row["engine"] = engine;
    row["goal"] = scene.goal_index(pose) >= 0 ? json(scene.goals[scene.goal_index(pose)].name) : json(nullptr);
    steps.push_back(row);
  };
  record(0, false);
  cmdp::CounterRng bias_rng(a.seed, cmdp::Stream::Simulate, 0, 1);  // one run is one episode
  const cmdp::EpisodeNoise run_noise(*noise, bias_rng);
  for (int k = 1; k <= a.steps; ++k) {
    cmdp::CounterRng rng(a.seed, cmdp::Stream::Simulate, static_cast<std::uint64_t>(k));
    const cmdp::Twist w = run_noise.sample(pose, command, rng);
    const auto before = sim.stats().engine_calls;
    pose = sim.propagate(pose, command, w, scene.physics.dt);
    record(k, sim.stats().engine_calls > before);
  }

  if (a.json) {
    json out;
    out["scene"] = scene.name;
    out["seed"] = a.seed;
    out["dt"] = scene.units.seconds(scene.physics.dt);
    out["units"] = cmdp::units_json(scene);
    out["sigma"] = scene.noise.sigma;
    json cmd = json::array();
    for (int i = 0; i < scene.space->twist_dim(); ++i) cmd.push_back(command[i]);
    out["command"] = cmd;
    out["steps"] = steps;
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("%4s", "step");
    for (int i = 0; i < space.dim(); ++i) std::printf(" %10s", space.axis_name(i));
    std::printf(" %6s %8s %10s %6s\n", "valid", "contact", "clearance", "engine");
    for (const auto& r : steps) {
      std::printf("%4d", r["step"].get<int>());
      for (int i = 0; i < space.dim(); ++i) std::printf(" %10.6g", r[space.axis_name(i)].get<double>());
      std::printf(" %6s %8s %10.4g %6s\n", r["valid"].get<bool>() ? "yes" : "no", r["in_contact"].get<bool>() ? "yes" : "no",
                  r["clearance"].get<double>(), r["engine"].get<bool>() ? "yes" : "no");
    }
  }
  return 0;
}


}  // namespace cmdp_app
