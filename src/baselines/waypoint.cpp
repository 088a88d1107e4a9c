#include "cmdp/baselines/waypoint.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "cmdp/error.hpp"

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
  if (sim.clearance(plan.goal) >= margin) return plan;  // already clear: fly straight in
  // The way out of the goal: march from its centre along each of the space's translations in
  // steps of kStep until the body's clearance reaches the margin. A direction is blocked when it
  // meets an obstacle (once the body has been valid: a goal centre inside an obstacle may leave
  // it first) or leaves the workspace. The shortest way out wins; of equal ones, the one that
  // ends nearest the start region's centre.
  constexpr double kStep = 0.01;
  const StateSpace& space = *scene.space;
  const Pose start = scene.start.center();
  const bool goal_valid = sim.is_valid(plan.goal);
  int best_steps = -1;
  double best_to_start = 0.0;
  for (const Twist& d : space.translations()) {
    Pose q = plan.goal;
    bool seen_valid = goal_valid;
    for (int k = 1; scene.workspace.contains(q); ++k) {
      q = space.integrate(q, d, kStep);
      if (best_steps >= 0 && k > best_steps) break;
      const bool valid = sim.is_valid(q);
      if (!valid && seen_valid) break;
      seen_valid = seen_valid || valid;
      if (!valid || sim.clearance(q) < margin) continue;
      const double to_start = space.command_distance(q, start);
      if (best_steps < 0 || k < best_steps || to_start < best_to_start) {
        best_steps = k;
        best_to_start = to_start;
        plan.waypoint = q;
        plan.approach = d;
      }
      break;
    }
  }
  if (best_steps < 0)
    throw InputError(scene.source, 0,
                     "the waypoint controller finds no straight way out of goal region '" + scene.goals[goal_index].name +
                         "' to a clearance of " + std::to_string(margin) + " inside the workspace");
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
