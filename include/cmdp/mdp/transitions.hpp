#pragma once
// Monte Carlo transition function (paper II-E): for every (state, action), M noisy forward
// simulations of one dt, each outcome assigned to its nearest state; probability = share of outcomes.
#include <cstdint>
#include <vector>

#include "cmdp/mdp/mdp.hpp"
#include "cmdp/nn/kdtree.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/mdp/row_builder.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/sim/sim_pool.hpp"

namespace cmdp {

struct TransitionOptions {
  int samples_per_action = 16;  // M
  std::uint64_t seed = 0;
  // Simulate goal states too. They are absorbing for the goal solved for, so this costs calls
  // (12% of the full MDP's states on peg_in_hole are goal states) but lets the stored transitions
  // route through the old goal region when solved for another one (cmdp resolve).
  bool goal_rows = false;
};

// The noise of sample m of action a from state s: keyed by (seed, state, action, sample) only.
Twist transition_noise(const NoiseModel& noise, const Pose& s, const Twist& u, std::uint64_t seed, std::uint32_t state,
                       std::uint32_t action, std::uint32_t sample);

// Outcomes of M noisy steps of primitive `action` from state `state`, as nearest-state indices.
// nearest_distance (optional) receives each outcome's distance to its nearest state, poses
// (optional) the outcomes themselves.
void simulate_action(const Scene& scene, const NoiseModel& noise, Box2DSimulator& sim, const KdTree& tree,
                     const Mdp& mdp, std::uint32_t state, std::uint32_t action, const TransitionOptions& opt,
                     std::vector<std::uint32_t>& outcomes, std::vector<double>* nearest_distance,
                     std::vector<Pose>* poses = nullptr);

// Fills the rows of `mdp` (states, goal and actions set) with every primitive action at every
// state (goal states only if opt.goal_rows). Chunked as `build` says (resumable); identical for any thread count.
// Returns the calls and thread-seconds of all chunks, loaded ones included.
BuildCost build_full_transitions(const Scene& scene, const NoiseModel& noise, Mdp& mdp, const KdTree& tree,
                                const TransitionOptions& opt, SimPool& sims, const RowBuildOptions& build);

}  // namespace cmdp
