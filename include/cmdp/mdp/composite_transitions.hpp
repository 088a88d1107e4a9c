#pragma once
// The composite MDP's transition function (paper III-C, Alg. 3): a primitive action keeps its row
// only where its outcomes stay near the cloud; a state some action pushes into free space is a
// surface point and gains one feedback option per reachable state (Alg. 2), simulated by FBSIM.
#include <cstdint>
#include <string>

#include "cmdp/mdp/feedback_option.hpp"
#include "cmdp/mdp/reachable.hpp"
#include "cmdp/mdp/transitions.hpp"
#include "cmdp/plan_options.hpp"

namespace cmdp {

struct CompositeTransitionOptions {
  TransitionOptions primitive;      // M, seed
  double far_radius = CompositeParams{}.far_radius;  // an outcome farther than this from every state is "too far"
  double too_far_share = CompositeParams{}.too_far_share;  // mu: a row with at least this share too far is dropped
  ReachableOptions reach;           // targets of the options from a surface point
  FlightRule flight;                // when an option ends
  int option_samples = CompositeParams{}.option_samples;  // FBSIM runs per option
  TauMode tau = CompositeParams{}.tau;
  int assign_k = CompositeParams{}.assign_k;  // a primitive outcome goes to its k nearest states (assign_outcome)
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
