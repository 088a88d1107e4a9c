#include "cmdp/policy/supervisor.hpp"

#include <cmath>
#include <cstdio>

#include "cmdp/error.hpp"

namespace cmdp {

const char* to_string(DecisionStatus s) {
  switch (s) {
    case DecisionStatus::Acting: return "acting";
    case DecisionStatus::Reached: return "reached";
    case DecisionStatus::Outside: return "outside";
    case DecisionStatus::Stuck: return "stuck";
    case DecisionStatus::BudgetSpent: return "budget_spent";
    case DecisionStatus::Stopped: return "stopped";
    case DecisionStatus::Fault: return "fault";
  }
  return "acting";
}

Supervisor::Supervisor(const Scene& scene, Controller& controller, int step_budget)
    : scene_(&scene), controller_(&controller) {
  set_step_budget(step_budget);
}

void Supervisor::set_step_budget(int steps) {
  if (steps < 0) throw InputError("runtime", 0, "the step budget must not be negative, got " + std::to_string(steps));
  budget_ = steps;
}

void Supervisor::reset() {
  steps_ = 0;
  stopped_ = false;
  recent_.clear();
  timed_ = false;
  held_ = Decision{};
  controller_->reset();
}

Decision Supervisor::decide(const Pose& pose) {
  Decision d;
  return halted(pose, d) ? d : step(pose);
}

Decision Supervisor::decide_at(const Pose& pose, double t) {
  if (!std::isfinite(t)) throw InputError("runtime", 0, "the measurement time must be a finite number");
  if (timed_ && t < step_began_)
    throw InputError("runtime", 0, "measurement times must not decrease (" + std::to_string(t) + " after a step begun at " +
                                       std::to_string(step_began_) + ")");
  Decision d;
  d.step = steps_;
  if (halted(pose, d)) return d;
  // Within a step (a millionth of dt's slack: times summed from a loop's period round down).
  if (timed_ && held_.status == DecisionStatus::Acting && t < step_began_ + scene_->physics.dt * (1 - 1e-6)) return held_;
  held_ = step(pose);
  timed_ = true;
  step_began_ = t;
  return held_;
}

// In the scene's units, for a reason's text.
namespace {
double shown(const Scene& scene, int axis, double planner) {
  return axis < scene.space->length_axes() ? scene.units.to_scene(planner) : planner;
}
}  // namespace

bool Supervisor::halted(const Pose& pose, Decision& d) const {
  const StateSpace& space = *scene_->space;
  if (stopped_) {
    d.status = DecisionStatus::Stopped;
    d.reason = "stopped (reset to start a new execution)";
  } else if (const int g = scene_->goal_index(pose); g >= 0) {
    d.status = DecisionStatus::Reached;
    d.reason = "in goal region '" + scene_->goals[static_cast<std::size_t>(g)].name + "'";
  } else if (!scene_->workspace.contains(pose)) {
    d.status = DecisionStatus::Outside;
    int i = 0;
    while (i + 1 < space.dim() && scene_->workspace.axis[i].contains(pose[i])) ++i;
    const Interval& w = scene_->workspace.axis[i];
    char text[160];
    std::snprintf(text, sizeof text, "%s = %.6g is outside the plan's workspace [%.6g, %.6g]: the plan has no states there",
                  space.axis_name(i), shown(*scene_, i, pose[i]), shown(*scene_, i, w.lo), shown(*scene_, i, w.hi));
    d.reason = text;
  } else {
    return false;
  }
  return true;
}

Decision Supervisor::step(const Pose& pose) {
  Decision d;
  d.step = steps_;
  const StateSpace& space = *scene_->space;
  if (stuck(pose)) {
    d.status = DecisionStatus::Stuck;
    char text[160];
    std::snprintf(text, sizeof text, "the body moved %.3g%s in its last %d steps (a step moves it up to %.3g%s)",
                  scene_->units.to_scene(space.distance(recent_.front(), pose)), scene_->units.suffix().c_str(),
                  kStuckWindow, scene_->units.to_scene(scene_->physics.dt), scene_->units.suffix().c_str());
    d.reason = text;
  } else if (budget_ > 0 && steps_ >= budget_) {
    d.status = DecisionStatus::BudgetSpent;
    d.reason = "the step budget of " + std::to_string(budget_) + " decisions is spent";
  } else {
    ++steps_;
    d.step = steps_;
    d.command = controller_->act(pose);
    recent_.push_back(pose);
    if (recent_.size() > static_cast<std::size_t>(kStuckWindow)) recent_.pop_front();
  }
  return d;
}

bool Supervisor::stuck(const Pose& pose) const {
  return recent_.size() == static_cast<std::size_t>(kStuckWindow) &&
         scene_->space->distance(recent_.front(), pose) < kStuckShare * scene_->physics.dt;
}

}  // namespace cmdp
