// A robot's control loop, reduced to its interface with a plan: `cmdp_act PLAN [OPTIONS]` reads one
// measured pose per line from stdin ("x y theta" for SE2, "x y z rx ry rz" for SE3, the tool in the
// robot's base frame and the scene's units; a line "t x y theta" leads with the measurement's time in
// seconds, for a loop at any rate: a new plan step once dt has passed, the step's command held until
// then) and answers each with the decision (PlanRuntime::decide), flushed at once: the tool's twist in
// the scene's units per second ("vx vy omega", SE3 "vx vy vz wx wy wz"), then the status -- acting,
// reached, outside, stuck, budget_spent, stopped or fault -- and for every status but acting its
// reason. An empty line starts a new execution (PlanRuntime::reset), a line "stop" stops it (zero
// commands until the next empty line). A pose that is not finite ("nan") is a fault, not an error.
// Options (docs/runtime.md): --budget N (decisions that act per execution; default the scene's
// task.step_budget, 0 none); --scene-in-base X,Y,.. and --pivot-in-tool X,Y,.. (poses: the frames);
// --twist-in base|tool; limits --box LO,HI,LO,HI[,LO,HI], --max-speed V, --max-angular-speed W,
// --watchdog S, --max-jump D, --max-jump-angle A.
// Links cmdp::cmdp_runtime only: the plan-file reader, the executor and Box2D's geometry.
//   printf '0 2.3 0\n0 2.2 0\n' | build/cmdp_act plan.h5
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cmdp/error.hpp"
#include "cmdp/runtime.hpp"

namespace {

constexpr const char* kUsage =
    "usage: cmdp_act PLAN.h5 [--budget N] [--scene-in-base POSE] [--pivot-in-tool POSE] [--twist-in base|tool]\n"
    "                [--box LO,HI,...] [--max-speed V] [--max-angular-speed W] [--watchdog S] [--max-jump D]\n"
    "                [--max-jump-angle A]  (poses on stdin, one per line; decisions on stdout)\n";

// A flag's value as comma-separated finite numbers; InputError naming the flag.
std::vector<double> numbers_of(const std::string& flag, const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v))
      throw cmdp::InputError("cmdp_act", 0, flag + " takes finite numbers separated by commas, got '" + text + "'");
    out.push_back(v);
  }
  if (out.empty()) throw cmdp::InputError("cmdp_act", 0, flag + " takes finite numbers separated by commas, got ''");
  return out;
}

double number_of(const std::string& flag, const std::string& text) {
  const std::vector<double> v = numbers_of(flag, text);
  if (v.size() != 1) throw cmdp::InputError("cmdp_act", 0, flag + " takes one number, got '" + text + "'");
  return v[0];
}

cmdp::Pose pose_of(const cmdp::Scene& scene, const std::string& flag, const std::string& text) {
  const std::vector<double> v = numbers_of(flag, text);
  const int dim = scene.space->dim();
  if (static_cast<int>(v.size()) != dim)
    throw cmdp::InputError("cmdp_act", 0, flag + " takes a pose of " + std::to_string(dim) + " numbers, got '" + text + "'");
  cmdp::Pose p;
  for (int i = 0; i < dim; ++i) p[i] = v[static_cast<std::size_t>(i)];
  return p;
}

// The options after the plan file, applied to `runtime`.
void configure(cmdp::PlanRuntime& runtime, int argc, char** argv) {
  const cmdp::Scene& scene = runtime.scene();
  cmdp::RobotFrames frames;
  cmdp::SafetyLimits limits;
  for (int i = 2; i < argc; i += 2) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) throw cmdp::InputError("cmdp_act", 0, flag + " needs a value\n" + kUsage);
    const std::string value = argv[i + 1];
    if (flag == "--budget") {
      char* end = nullptr;
      const long budget = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || budget < 0 || budget > 1000000000)
        throw cmdp::InputError("cmdp_act", 0, "--budget takes a number of steps (0: none), got '" + value + "'");
      runtime.set_step_budget(static_cast<int>(budget));
    } else if (flag == "--scene-in-base") {
      frames.scene_in_base = pose_of(scene, flag, value);
    } else if (flag == "--pivot-in-tool") {
      frames.pivot_in_tool = pose_of(scene, flag, value);
    } else if (flag == "--twist-in") {
      if (value != "base" && value != "tool") throw cmdp::InputError("cmdp_act", 0, "--twist-in takes base or tool, got '" + value + "'");
      frames.twist_in = value == "tool" ? cmdp::TwistAxes::Tool : cmdp::TwistAxes::Base;
    } else if (flag == "--box") {
      const std::vector<double> v = numbers_of(flag, value);
      if (v.size() % 2 != 0) throw cmdp::InputError("cmdp_act", 0, "--box takes LO,HI pairs, got '" + value + "'");
      for (std::size_t k = 0; k < v.size(); k += 2) limits.box.push_back({v[k], v[k + 1]});
    } else if (flag == "--max-speed") {
      limits.max_speed = number_of(flag, value);
    } else if (flag == "--max-angular-speed") {
      limits.max_angular_speed = number_of(flag, value);
    } else if (flag == "--watchdog") {
      limits.watchdog = number_of(flag, value);
    } else if (flag == "--max-jump") {
      limits.max_jump = number_of(flag, value);
    } else if (flag == "--max-jump-angle") {
      limits.max_jump_angle = number_of(flag, value);
    } else {
      throw cmdp::InputError("cmdp_act", 0, "unknown option '" + flag + "'\n" + kUsage);
    }
  }
  try {
    runtime.set_frames(frames);
    runtime.set_limits(limits);
  } catch (const cmdp::InputError& e) {
    throw cmdp::InputError("cmdp_act", 0, e.reason());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]).rfind("--", 0) == 0) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  try {
    cmdp::PlanRuntime runtime(argv[1]);
    configure(runtime, argc, argv);
    const int dim = runtime.scene().space->dim(), twist_dim = runtime.scene().space->twist_dim();
    std::string line;
    for (long n = 1; std::getline(std::cin, line); ++n) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) {
        runtime.reset();
        continue;
      }
      if (line.find("stop") != std::string::npos && line.find_first_not_of(" \t\rstop") == std::string::npos) {
        runtime.stop();
        continue;
      }
      std::istringstream in(line);
      std::vector<double> numbers;
      for (std::string word; in >> word;) {
        char* end = nullptr;
        const double v = std::strtod(word.c_str(), &end);
        if (*end != '\0' || word.empty() || numbers.size() > static_cast<std::size_t>(dim)) {
          numbers.clear();
          break;
        }
        numbers.push_back(v);
      }
      const bool timed = numbers.size() == static_cast<std::size_t>(dim) + 1;
      if (numbers.size() != static_cast<std::size_t>(dim) && !timed)
        throw cmdp::InputError("stdin", static_cast<int>(n),
                               "expected " + std::to_string(dim) + " numbers (a pose), or " + std::to_string(dim + 1) +
                                   " (the time in seconds, then the pose), got '" + line + "'");
      cmdp::Pose pose;
      for (int i = 0; i < dim; ++i) pose[i] = numbers[static_cast<std::size_t>(i + (timed ? 1 : 0))];
      const cmdp::Decision d = timed ? runtime.decide(pose, numbers[0]) : runtime.decide(pose);  // faults, no throw
      for (int i = 0; i < twist_dim; ++i) std::printf(i ? " %.17g" : "%.17g", d.command[i]);
      std::printf(" %s%s%s\n", cmdp::to_string(d.status), d.reason.empty() ? "" : " ", d.reason.c_str());
      std::fflush(stdout);
    }
  } catch (const cmdp::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
