#include "cmdp/act_lines.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "cmdp/error.hpp"

namespace cmdp {

const char* const kActUsage =
    "usage: cmdp_act PLAN.h5 [--budget N] [--scene-in-base POSE] [--pivot-in-tool POSE] [--twist-in base|tool]\n"
    "                [--box LO,HI,...] [--max-speed V] [--max-angular-speed W] [--watchdog S] [--max-jump D]\n"
    "                [--max-jump-angle A]  (poses on stdin, one per line; decisions on stdout)\n";

namespace {

// A flag's value as comma-separated finite numbers; InputError naming the flag.
std::vector<double> numbers_of(const std::string& flag, const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v))
      throw InputError("cmdp_act", 0, flag + " takes finite numbers separated by commas, got '" + text + "'");
    out.push_back(v);
  }
  if (out.empty()) throw InputError("cmdp_act", 0, flag + " takes finite numbers separated by commas, got ''");
  return out;
}

double number_of(const std::string& flag, const std::string& text) {
  const std::vector<double> v = numbers_of(flag, text);
  if (v.size() != 1) throw InputError("cmdp_act", 0, flag + " takes one number, got '" + text + "'");
  return v[0];
}

Pose pose_of(const Scene& scene, const std::string& flag, const std::string& text) {
  const std::vector<double> v = numbers_of(flag, text);
  const int dim = scene.space->dim();
  if (static_cast<int>(v.size()) != dim)
    throw InputError("cmdp_act", 0, flag + " takes a pose of " + std::to_string(dim) + " numbers, got '" + text + "'");
  Pose p;
  for (int i = 0; i < dim; ++i) p[i] = v[static_cast<std::size_t>(i)];
  return p;
}

}  // namespace

void configure_act(PlanRuntime& runtime, const std::vector<std::string>& options) {
  const Scene& scene = runtime.scene();
  RobotFrames frames;
  SafetyLimits limits;
  for (std::size_t i = 0; i < options.size(); i += 2) {
    const std::string& flag = options[i];
    if (i + 1 >= options.size()) throw InputError("cmdp_act", 0, flag + " needs a value\n" + kActUsage);
    const std::string& value = options[i + 1];
    if (flag == "--budget") {
      char* end = nullptr;
      const long budget = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || budget < 0 || budget > 1000000000)
        throw InputError("cmdp_act", 0, "--budget takes a number of steps (0: none), got '" + value + "'");
      runtime.set_step_budget(static_cast<int>(budget));
    } else if (flag == "--scene-in-base") {
      frames.scene_in_base = pose_of(scene, flag, value);
    } else if (flag == "--pivot-in-tool") {
      frames.pivot_in_tool = pose_of(scene, flag, value);
    } else if (flag == "--twist-in") {
      if (value != "base" && value != "tool") throw InputError("cmdp_act", 0, "--twist-in takes base or tool, got '" + value + "'");
      frames.twist_in = value == "tool" ? TwistAxes::Tool : TwistAxes::Base;
    } else if (flag == "--box") {
      const std::vector<double> v = numbers_of(flag, value);
      if (v.size() % 2 != 0) throw InputError("cmdp_act", 0, "--box takes LO,HI pairs, got '" + value + "'");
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
      throw InputError("cmdp_act", 0, "unknown option '" + flag + "'\n" + kActUsage);
    }
  }
  try {
    runtime.set_frames(frames);
    runtime.set_limits(limits);
  } catch (const InputError& e) {
    throw InputError("cmdp_act", 0, e.reason());
  }
}


std::string answer_act_line(PlanRuntime& runtime, const std::string& line, long n) {
  const int dim = runtime.scene().space->dim(), twist_dim = runtime.scene().space->twist_dim();
  if (line.find_first_not_of(" \t\r") == std::string::npos) {
    runtime.reset();
    return "";
  }
  if (line.find("stop") != std::string::npos && line.find_first_not_of(" \t\rstop") == std::string::npos) {
    runtime.stop();
    return "";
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
    throw InputError("stdin", static_cast<int>(n),
                     "expected " + std::to_string(dim) + " numbers (a pose), or " + std::to_string(dim + 1) +
                         " (the time in seconds, then the pose), got '" + line + "'");
  Pose pose;
  for (int i = 0; i < dim; ++i) pose[i] = numbers[static_cast<std::size_t>(i + (timed ? 1 : 0))];
  const Decision d = timed ? runtime.decide(pose, numbers[0]) : runtime.decide(pose);  // faults, no throw
  std::string out;
  char number[32];
  for (int i = 0; i < twist_dim; ++i) {
    std::snprintf(number, sizeof number, i ? " %.17g" : "%.17g", d.command[i]);
    out += number;
  }
  out += std::string(" ") + to_string(d.status) + (d.reason.empty() ? "" : " ") + d.reason + "\n";
  return out;
}

}  // namespace cmdp
