#pragma once
// A sampled MDP in compressed sparse rows. State s owns the action rows
// [state_rows[s], state_rows[s+1]); row r has outcomes [row_outcomes[r], row_outcomes[r+1]), each a
// next state, a probability and a duration tau in steps (discount gamma^tau). Goal states are
// absorbing (their rows, if any, are ignored by the solver), and entering one earns reward 1; they
// have rows only when built with TransitionOptions::goal_rows (to solve for another goal later).
#include <cstdint>
#include <string>
#include <vector>

#include "cmdp/pose.hpp"

namespace cmdp {

struct Mdp {
  std::vector<Pose> states;
  int state_dim = 0;               // coordinates of a state (its space's dimension)
  int action_dim = 0;              // components of an action
  std::vector<std::int32_t> goal;  // goal region index per state, -1 for none
  std::vector<Twist> actions;      // primitive commands
  std::vector<std::uint32_t> option_target;  // feedback option k flies towards state option_target[k]

  std::vector<std::uint64_t> state_rows;    // size S + 1
  std::vector<std::int32_t> row_action;     // primitive index >= 0, or -(k + 1) for option k
  std::vector<std::uint64_t> row_outcomes;  // size R + 1
  std::vector<std::uint32_t> next;
  std::vector<float> prob;
  std::vector<float> tau;

  std::size_t num_states() const { return states.size(); }
  std::size_t num_rows() const { return row_action.size(); }
  std::size_t num_outcomes() const { return next.size(); }
  bool is_goal(std::size_t s) const { return goal[s] >= 0; }
  std::size_t num_goal_states() const;
  // Memory held by the arrays.
  std::size_t bytes() const;

  // Empty if consistent, else what is wrong (offsets, indices, probabilities summing to 1, or at
  // most 1 with `partial_rows`: a robust plan's trapped rows lose mass, mdp/persistence.hpp).
  std::string check(bool partial_rows = false) const;
};

// fn(state, target) for one feedback-option row in `every`, in state and row order: `state` has an
// option towards state `target` (pictures and cmdp view draw them so).
template <class Fn>
void for_each_option(const Mdp& mdp, std::size_t every, Fn&& fn) {
  std::size_t k = 0;
  for (std::size_t s = 0; s < mdp.num_states(); ++s)
    for (std::uint64_t r = mdp.state_rows[s]; r < mdp.state_rows[s + 1]; ++r) {
      if (mdp.row_action[r] >= 0 || k++ % every != 0) continue;
      fn(s, mdp.option_target[static_cast<std::size_t>(-mdp.row_action[r] - 1)]);
    }
}

// Accumulates one state's rows while building; append() moves them into the CSR arrays in order.
struct StateRows {
  std::vector<std::int32_t> action;
  std::vector<std::uint32_t> count;  // outcomes per row
  std::vector<std::uint32_t> next;
  std::vector<float> prob;
  std::vector<float> tau;
  std::vector<std::uint32_t> option_targets;  // rows with action -(k + 1) use local option k
  std::uint32_t dropped = 0;                  // composite: primitive rows left out (too far from the cloud)
  // Composite only: every row's unassigned outcomes in row order, dim + 1 floats each (the pose's
  // coordinates, then the steps taken), so that a refined cloud can assign them again (see
  // mdp/refinement.hpp).
  std::vector<float> raw;

  // Histogram of outcome states (any order, repeats allowed) -> one row, sorted by next state.
  // Each entry carries mass weights[i] (default 1), normalised over the row; a merged entry's
  // duration is the mass-weighted mean.
  void add_row(std::int32_t action_id, std::vector<std::uint32_t>& outcomes, const std::vector<float>* durations,
               const std::vector<float>* weights = nullptr);
};

// Local options become global ones: option k of `rows` gets index mdp.option_target.size() + k.
void append(Mdp& mdp, const StateRows& rows);

// Replaces the rows of `mdp` by rows[0], rows[1], ... in state order (releasing `rows` as it goes,
// unless keep).
void assemble(Mdp& mdp, std::vector<StateRows>& rows, bool keep = false);

}  // namespace cmdp
