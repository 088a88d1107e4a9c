#include "cmdp/policy/robot_loop.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "cmdp/error.hpp"
#include "cmdp/space/se3.hpp"

namespace cmdp {

RobotLoop::RobotLoop(const Scene& scene, Controller& controller, int step_budget)
    : scene_(&scene), controller_(&controller), supervisor_(scene, controller, step_budget) {
  controller.run_ahead(true);  // a robot moves for dt between decisions: the executor's work for the next one goes then
}

namespace {

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

double norm(const Twist& t, int from, int to) {
  double s = 0.0;
  for (int i = from; i < to; ++i) s += t[i] * t[i];
  return std::sqrt(s);
}

// Angle between two measured orientations (SE2: theta; SE3: the relative rotation's).
double turn_between(const StateSpace& space, const Pose& a, const Pose& b) {
  if (space.dim() == 3) return std::abs(b[2] - a[2]);
  double phi[3];
  se3::relative_rotvec(a, b, phi);
  return std::sqrt(phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2]);
}

}  // namespace

void RobotLoop::set_frames(const RobotFrames& frames) {
  for (const Pose* p : {&frames.scene_in_base, &frames.pivot_in_tool})
    check_pose(*scene_, pose_to_planner(*scene_, *p), "runtime", 0,
               p == &frames.scene_in_base ? "the scene's frame in the base frame" : "the pivot in the tool frame");
  frames_ = frames;
}

void RobotLoop::set_limits(const SafetyLimits& limits) {
  const auto bad = [](double v) { return !std::isfinite(v) || v < 0.0; };
  const std::pair<const char*, double> values[] = {{"max_speed", limits.max_speed},
                                                   {"max_angular_speed", limits.max_angular_speed},
                                                   {"watchdog", limits.watchdog},
                                                   {"max_jump", limits.max_jump},
                                                   {"max_jump_angle", limits.max_jump_angle}};
  for (const auto& [name, v] : values)
    if (bad(v)) throw InputError("runtime", 0, std::string(name) + " must be a finite number, 0 or more (0: no limit), got " + number(v));
  const int axes = scene_->space->length_axes();
  if (!limits.box.empty() && static_cast<int>(limits.box.size()) != axes)
    throw InputError("runtime", 0, "the safety box needs one [lo, hi] per length axis (" + std::to_string(axes) + "), got " +
                                       std::to_string(limits.box.size()));
  for (std::size_t i = 0; i < limits.box.size(); ++i)
    if (!std::isfinite(limits.box[i].lo) || !std::isfinite(limits.box[i].hi) || limits.box[i].lo > limits.box[i].hi)
      throw InputError("runtime", 0, std::string("the safety box's ") + scene_->space->axis_name(static_cast<int>(i)) +
                                         " must be finite with lo <= hi, got [" + number(limits.box[i].lo) + ", " +
                                         number(limits.box[i].hi) + "]");
  limits_ = limits;
}

void RobotLoop::reset() {
  supervisor_.reset();
  fault_.clear();
  measured_ = timed_ = false;
}

Decision RobotLoop::decide(const Pose& tool_in_base) { return decision(tool_in_base, nullptr); }

Decision RobotLoop::decide(const Pose& tool_in_base, double seconds) { return decision(tool_in_base, &seconds); }

Twist RobotLoop::act(const Pose& tool_in_base) {
  const Pose pivot = pose_to_planner(*scene_, pivot_in_scene(*scene_->space, frames_, tool_in_base));
  check_pose(*scene_, pivot, "runtime", 0, "the measured pose");
  return tool_twist(*scene_->space, frames_, tool_in_base, twist_to_scene(*scene_, controller_->act(pivot)));
}

Decision RobotLoop::fault(std::string reason) {
  fault_ = std::move(reason);
  Decision d;
  d.status = DecisionStatus::Fault;
  d.reason = fault_;
  d.step = supervisor_.steps();
  return d;
}

std::string RobotLoop::measurement_fault(const Pose& tool, const double* seconds) const {
  const StateSpace& space = *scene_->space;
  const std::string unit = scene_->units.suffix();
  for (int i = 0; i < space.dim(); ++i)
    if (!std::isfinite(tool[i])) return std::string("the measured pose is not finite: ") + space.axis_name(i) + " = " + number(tool[i]);
  if (seconds) {
    if (!std::isfinite(*seconds)) return "the measurement time is not finite: " + number(*seconds);
    if (timed_ && *seconds < last_t_)
      return "measurement times must not decrease: " + number(*seconds) + " s after " + number(last_t_) + " s";
    if (timed_ && limits_.watchdog > 0 && *seconds - last_t_ > limits_.watchdog)
      return "no measurement for " + number(*seconds - last_t_) + " s (the watchdog allows " + number(limits_.watchdog) + " s)";
  }
  for (std::size_t i = 0; i < limits_.box.size(); ++i)
    if (!limits_.box[i].contains(tool[static_cast<int>(i)]))
      return std::string("the tool's ") + space.axis_name(static_cast<int>(i)) + " = " + number(tool[static_cast<int>(i)]) + unit +
             " is outside the safety box [" + number(limits_.box[i].lo) + ", " + number(limits_.box[i].hi) + "]" + unit;
  if (measured_) {
    double moved = 0.0;
    for (int i = 0; i < space.length_axes(); ++i) moved += (tool[i] - last_[i]) * (tool[i] - last_[i]);
    moved = std::sqrt(moved);
    if (limits_.max_jump > 0 && moved > limits_.max_jump)
      return "the tool's position jumped " + number(moved) + unit + " since the last measurement (at most " +
             number(limits_.max_jump) + unit + ")";
    const double turned = turn_between(space, last_, tool);
    if (limits_.max_jump_angle > 0 && turned > limits_.max_jump_angle)
      return "the tool's orientation jumped " + number(turned) + " rad since the last measurement (at most " +
             number(limits_.max_jump_angle) + " rad)";
  }
  return "";
}

std::string RobotLoop::command_fault(const Twist& twist) const {
  const StateSpace& space = *scene_->space;
  const int lengths = space.length_axes();
  const double speed = norm(twist, 0, lengths), turn = norm(twist, lengths, space.twist_dim());
  const std::string unit = scene_->units.length == "unitless" ? "" : " " + scene_->units.length + "/s";
  if (!std::isfinite(speed) || !std::isfinite(turn)) return "the executor's command is not finite";
  if (limits_.max_speed > 0 && speed > limits_.max_speed)
    return "the command's speed " + number(speed) + unit + " is over the limit of " + number(limits_.max_speed) + unit;
  if (limits_.max_angular_speed > 0 && turn > limits_.max_angular_speed)
    return "the command's angular speed " + number(turn) + " rad/s is over the limit of " + number(limits_.max_angular_speed) + " rad/s";
  return "";
}

Decision RobotLoop::decision(const Pose& tool, const double* seconds) {
  if (!fault_.empty()) return fault(fault_);
  if (std::string why = measurement_fault(tool, seconds); !why.empty()) return fault(std::move(why));
  const Pose pivot = pose_to_planner(*scene_, pivot_in_scene(*scene_->space, frames_, tool));
  try {
    check_pose(*scene_, pivot, "runtime", 0, "the measured pose");
  } catch (const InputError& e) {
    return fault(e.reason());
  }
  measured_ = true;
  last_ = tool;
  if (seconds) {
    timed_ = true;
    last_t_ = *seconds;
  }
  Decision d = seconds ? supervisor_.decide_at(pivot, scene_->units.planner_time(*seconds)) : supervisor_.decide(pivot);
  d.command = tool_twist(*scene_->space, frames_, tool, twist_to_scene(*scene_, d.command));
  if (std::string why = command_fault(d.command); !why.empty()) return fault(std::move(why));
  return d;
}

}  // namespace cmdp
