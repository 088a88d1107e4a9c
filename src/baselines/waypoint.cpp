#include "cmdp/baselines/waypoint.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace cmdp {

WaypointPlan make_waypoint_plan(const Scene& scene, const GeometryChecker& sim, int goal_index, double margin) {
  if (goal_index < 0) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t g = 0; g < scene.goals.size(); ++g) {
      const double d = scene.space->distance(scene.goals[g].center(), scene.start.center());
      if (d < best) {
        best = d;
        goal_index = static_cast<int>(g);
      }
    }
  }
  if (goal_index < 0 || goal_index >= static_cast<int>(scene.goals.size()))
    throw std::invalid_argument("no such goal region for the waypoint controller");
  WaypointPlan plan;
  plan.goal = scene.goals[goal_index].center();
  plan.waypoint = plan.goal;
  plan.space = scene.space;
  // "Up" is SE2's +y here (the paper's tasks); the approach direction is the scene's to give.
  const int up = se2::kY;
  while (sim.clearance(plan.waypoint) < margin && plan.waypoint[up] < scene.workspace.axis[up].hi)
    plan.waypoint[up] += 0.01;
  return plan;
}

void WaypointController::reset() {
  descending_ = false;
  since_progress_ = 0;
  best_ = 0.0;
}

Twist WaypointController::act(const Pose& pose) {
  const StateSpace& space = *plan_.space;
  const double to_goal = space.command_distance(pose, plan_.goal);
  if (!descending_ && space.command_distance(pose, plan_.waypoint) <= plan_.arrive) {
    descending_ = true;
    since_progress_ = 0;
    best_ = to_goal;
  }
  if (descending_ && plan_.retry_after > 0) {
    if (to_goal < best_ - plan_.progress) {
      best_ = to_goal;
      since_progress_ = 0;
    } else if (++since_progress_ > plan_.retry_after) {
      descending_ = false;  // jammed: back to the waypoint and try again
    }
  }
  return space.feedback(pose, descending_ ? plan_.goal : plan_.waypoint);
}

}  // namespace cmdp

namespace cmdp {

std::vector<WaypointCandidate> tune_waypoint(const Scene& scene, const Engine& engine, const EvalOptions& eval,
                                             const std::vector<double>& margins, const std::vector<double>& arrivals,
                                             const std::vector<int>& retries) {
  const auto geometry = engine.make_checker();
  std::vector<WaypointCandidate> out;
  for (double margin : margins)
    for (double arrive : arrivals)
      for (int retry : retries) {
        WaypointCandidate c;
        c.margin = margin;
        c.plan = make_waypoint_plan(scene, *geometry, -1, margin);
        c.plan.arrive = arrive;
        c.plan.retry_after = retry;
        const WaypointPlan plan = c.plan;
        c.evaluation =
            evaluate(scene, engine, [plan] { return std::make_unique<WaypointController>(plan); }, eval, nullptr);
        c.evaluation.results.clear();
        out.push_back(std::move(c));
      }
  std::stable_sort(out.begin(), out.end(), [](const WaypointCandidate& a, const WaypointCandidate& b) {
    if (a.evaluation.successes != b.evaluation.successes) return a.evaluation.successes > b.evaluation.successes;
    return a.evaluation.mean_steps < b.evaluation.mean_steps;
  });
  return out;
}

}  // namespace cmdp
