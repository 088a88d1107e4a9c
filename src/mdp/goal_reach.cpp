#include "cmdp/mdp/goal_reach.hpp"

namespace cmdp {

GoalReach goal_reach(const Mdp& mdp, const Solution& solution, const Region& start) {
  GoalReach r;
  const std::size_t S = mdp.num_states();
  const auto reaches = [&](std::size_t s) { return s < solution.value.size() && solution.value[s] > 0.0; };
  for (std::size_t s = 0; s < S; ++s) {
    const bool goal = mdp.is_goal(s);
    r.goal_states += goal;
    if (!goal) {
      ++r.other_states;
      r.reaching += reaches(s);
    }
    if (start.dim > 0 && start.contains(mdp.states[s])) {
      ++r.start_states;
      r.start_reaching += goal || reaches(s);
    }
  }
  for (std::uint32_t t : mdp.option_target) {
    ++r.targets;
    r.targets_reaching += t < S && (mdp.is_goal(t) || reaches(t));
  }
  return r;
}

std::vector<std::string> reach_warnings(const GoalReach& r) {
  std::vector<std::string> out;
  if (r.goal_states == 0) {
    out.push_back("no state of the plan lies in a goal region: every trial will fail (is the goal region "
                  "reachable by the body, and wide enough for its states?)");
    return out;
  }
  if (r.other_states > 0 && r.reaching == 0) {
    out.push_back("no state outside the goal has a way into it (all " + std::to_string(r.other_states) +
                  " values are 0, whatever value iteration's status says): every trial will fail. The states "
                  "near the goal are missing or cut off from it: more contact samples, a start region over "
                  "the goal, or a wider goal region");
    return out;
  }
  if (r.start_states > 0 && r.start_reaching == 0)
    out.push_back("none of the " + std::to_string(r.start_states) +
                  " states in the start region has a way into the goal (" + std::to_string(r.reaching) + " of " +
                  std::to_string(r.other_states) + " states elsewhere have): trials from the start will fail");
  if (r.targets > 0 && r.targets_reaching == 0)
    out.push_back("none of the " + std::to_string(r.targets) +
                  " feedback options' targets has a way into the goal: trials from free space will fail");
  return out;
}

}  // namespace cmdp
