#include "cmdp/policy/composite_executor.hpp"

#include <cmath>

namespace cmdp {

void CompositeExecutor::reset() {
  flying_ = false;
  flight_steps_ = 0;
}

std::uint32_t CompositeExecutor::search(const Pose& pose) const {
  const auto candidates = reachable_states(mdp_.states, tree_, pose, options_.search);
  std::uint32_t best = tree_.nearest(pose);
  double best_value = -1.0;
  for (std::uint32_t t : candidates) {
    const Pose& s = mdp_.states[t];
    const double d = std::sqrt((s.x - pose.x) * (s.x - pose.x) + (s.y - pose.y) * (s.y - pose.y) +
                               (s.theta - pose.theta) * (s.theta - pose.theta));
    const double worth = std::pow(scene_.gamma, d / scene_.physics.dt) * (mdp_.is_goal(t) ? 1.0 : solution_.value[t]);
    if (worth > best_value) {
      best_value = worth;
      best = t;
    }
  }
  return best;
}

void CompositeExecutor::fly(std::uint32_t target, const Pose& origin) {
  flying_ = true;
  target_ = target;
  origin_ = origin;
  flight_steps_ = 0;
}

Twist CompositeExecutor::act(const Pose& pose) {
  double d = 0.0;
  const std::uint32_t s = tree_.nearest(pose, &d);
  const double clearance = geometry_.clearance(pose);
  if (flying_) {
    const bool over = flight_over(pose, origin_, mdp_.states[target_], mdp_.states[s], d, clearance, options_.flight,
                                  scene_.angular_weight) ||
                      flight_steps_ >= options_.flight.max_steps;
    if (!over) {
      ++flight_steps_;
      return feedback_command(pose, mdp_.states[target_]);
    }
    flying_ = false;
  }
  const std::int64_t row = solution_.policy[s];
  const bool dead_end = !mdp_.is_goal(s) && (row < 0 || solution_.value[s] <= 0.0);
  if ((clearance > options_.flight.contact_depth && d > options_.flight.close_radius) || dead_end) {
    // In free space, away from the cloud (or at a state that knows no way to the goal): find
    // where to (re)join the cloud.
    ++searches_;
    fly(search(pose), pose);
    ++flight_steps_;
    return feedback_command(pose, mdp_.states[target_]);
  }
  if (row < 0) return feedback_command(pose, mdp_.states[s]);  // near a goal state: fly into it
  const std::int32_t a = mdp_.row_action[row];
  if (a >= 0) return mdp_.actions[a];
  fly(mdp_.option_target[-a - 1], mdp_.states[s]);
  ++flight_steps_;
  return feedback_command(pose, mdp_.states[target_]);
}

}  // namespace cmdp
