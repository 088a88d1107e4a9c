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
};

struct CompositeStats {
  std::size_t surface_points = 0;
  std::size_t dropped_rows = 0;     // primitive rows that pushed into free space
};

// Every state's rows (goal states as build_full_transitions says); chunked as `build` says.
// Returns the calls and thread-seconds of all chunks, loaded ones included.
BuildCost build_composite_transitions(const Scene& scene, const NoiseModel& noise, Mdp& mdp, const KdTree& tree,
                                     const CompositeTransitionOptions& opt, SimPool& sims, const RowBuildOptions& build,
                                     CompositeStats& stats);

}  // namespace cmdp
