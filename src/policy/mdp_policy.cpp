#include "cmdp/policy/mdp_policy.hpp"

namespace cmdp {

Twist MdpPolicy::act(const Pose& pose) {
  const std::uint32_t s = tree_.nearest(pose);
  const std::int64_t row = solution_.policy[s];
  // Nearest to a goal state but not yet in the goal region: fly the feedback law onto that state.
  if (row < 0) return tree_.space()->feedback(pose, mdp_.states[s]);
  const std::int32_t a = mdp_.row_action[row];
  if (a >= 0) return mdp_.actions[a];
  return tree_.space()->feedback(pose, mdp_.states[mdp_.option_target[-a - 1]]);
}

}  // namespace cmdp
