#pragma once
// The composite MDP's transition function (paper III-C, Alg. 3): a primitive action keeps its row
// only where its outcomes stay near the cloud; a state some action pushes into free space is a
// surface point and gains one feedback option per reachable state (Alg. 2), simulated by FBSIM.
#include <cstdint>
#include <string>

#include "cmdp/mdp/feedback_option.hpp"
#include "cmdp/mdp/reachable.hpp"
#include "cmdp/mdp/transitions.hpp"

namespace cmdp {

enum class TauMode {
  Distance,  // the paper: tau = DIST(s, s') / dt (unit-speed commands)
  Measured,  // the mean number of steps the option actually took to reach s'
};
TauMode parse_tau_mode(const std::string& name);  // "distance" | "measured"
const char* to_string(TauMode mode);

struct CompositeTransitionOptions {
  TransitionOptions primitive;      // M, seed
  double far_radius = 0.06;         // an outcome farther than this from every state is "too far"
  double too_far_share = 0.5;       // mu: a row with at least this share too far is dropped
  ReachableOptions reach;           // targets of the options from a surface point
  FlightRule flight;                // when an option ends
  int option_samples = 8;           // FBSIM runs per option
  TauMode tau = TauMode::Distance;
  int assign_k = 3;                 // a primitive outcome goes to its k nearest states (assign_outcome)
};

struct CompositeStats {
  std::size_t surface_points = 0;
  std::size_t dropped_rows = 0;     // primitive rows that pushed into free space
};

// The rows of states [build.first_state, S) (goal states as build_full_transitions says), chunked
// as `build` says, each row keeping its unassigned outcomes (StateRows::raw).
RowBuildResult build_composite_rows(const Scene& scene, const NoiseModel& noise, const Mdp& mdp, const KdTree& tree,
                                    const CompositeTransitionOptions& opt, SimPool& sims, const RowBuildOptions& build);

// Assigns state s's stored outcomes again, to their nearest states in `tree` (over mdp.states):
// after refinement added states. Which rows exist (and so which states are surface points and what
// their options aim at) stays as built.
void reassign_outcomes(const Mdp& mdp, const KdTree& tree, const CompositeTransitionOptions& opt, double dt,
                       std::size_t s, StateRows& rows);

CompositeStats composite_stats(const std::vector<StateRows>& rows);

}  // namespace cmdp
