#include "cmdp/policy/supervisor.hpp"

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
  controller_->reset();
}

Decision Supervisor::decide(const Pose& pose) {
  Decision d;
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
                  space.axis_name(i), pose[i], w.lo, w.hi);
    d.reason = text;
  } else if (stuck(pose)) {
    d.status = DecisionStatus::Stuck;
    char text[160];
    std::snprintf(text, sizeof text, "the body moved %.3g in its last %d steps (a step moves it up to %.3g)",
                  space.distance(recent_.front(), pose), kStuckWindow, scene_->physics.dt);
    d.reason = text;
  } else if (budget_ > 0 && steps_ >= budget_) {
    d.status = DecisionStatus::BudgetSpent;
    d.reason = "the step budget of " + std::to_string(budget_) + " decisions is spent";
  } else {
    ++steps_;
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
