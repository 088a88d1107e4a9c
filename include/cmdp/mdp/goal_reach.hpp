#pragma once
// Whether a solved plan has a way into the goal at all. Value iteration "converges" at residual 0
// when no row leads towards a goal state, and such a plan fails every trial: read off its values
// (a state's value is positive exactly when some policy reaches the goal from it with positive
// probability), so that a plan without a way in says so instead of reporting convergence.
#include <cstddef>
#include <string>
#include <vector>

#include "cmdp/mdp/mdp.hpp"
#include "cmdp/mdp/value_iteration.hpp"
#include "cmdp/space/region.hpp"

namespace cmdp {

struct GoalReach {
  std::size_t goal_states = 0;     // states inside a goal region
  std::size_t other_states = 0;    // the rest
  std::size_t reaching = 0;        // of the rest, those with a positive value
  std::size_t start_states = 0;    // states inside the start region
  std::size_t start_reaching = 0;  // of those, the ones with a positive value
  std::size_t targets = 0;         // feedback options' target states (composite MDP)
  std::size_t targets_reaching = 0;
};

GoalReach goal_reach(const Mdp& mdp, const Solution& solution, const Region& start);

// What the user must be told (empty when the plan has a way in): each a sentence naming what has
// no way into the goal, and what to try.
std::vector<std::string> reach_warnings(const GoalReach& reach);

}  // namespace cmdp
