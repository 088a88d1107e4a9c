#pragma once
// Monte Carlo transition function (paper II-E): for every (state, action), M noisy forward
// simulations of one dt, each outcome assigned to its nearest state; probability = share of outcomes.
// (The composite MDP spreads each outcome over its k nearest states: assign_outcome.)
#include <cstdint>
#include <vector>

#include "cmdp/plan_options.hpp"
#include "cmdp/mdp/mdp.hpp"
#include "cmdp/nn/kdtree.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/mdp/row_builder.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/engine/sim_pool.hpp"

namespace cmdp {

struct TransitionOptions {
  int samples_per_action = kFullOutcomes;  // M (the planner passes PlanOptions::samples_per_action)
  std::uint64_t seed = 0;
  // Simulate goal states too. They are absorbing for the goal solved for, so this costs calls
  // (12% of the full MDP's states on peg_in_hole are goal states) but lets the stored transitions
  // route through the old goal region when solved for another one (cmdp resolve).
  bool goal_rows = false;
};

// The noise of sample m of action a from state s: keyed by (seed, state, action, sample) only,
// its draws times `scale` (a robust outcome's world).
Twist transition_noise(const NoiseModel& noise, const Pose& s, const Twist& u, std::uint64_t seed, std::uint32_t state,
                       std::uint32_t action, std::uint32_t sample, double scale = 1.0);

// The poses of M noisy steps of primitive `action` from state `state` (replaces `poses`). With a
// robust spread in the scene, each sample runs in its own world (engine/world.hpp), keyed like its
// noise.
void simulate_action(const Scene& scene, const NoiseModel& noise, Simulator& sim, const Mdp& mdp,
                     std::uint32_t state, std::uint32_t action, const TransitionOptions& opt, std::vector<Pose>& poses);

// Where one simulated outcome pose goes: its k nearest states, with masses proportional to
// 1 / (d + kAssignSoftening), summing to 1 (k = 1: the nearest state, mass 1, as the paper).
// Snapping to the single nearest state lets value iteration pick the actions whose outcomes happen
// to snap onto better states (a pose 0.01 short of aligned counted as aligned); spreading the
// outcome over its neighbourhood averages that error out. Appends to `states` and `masses` and
// returns the distance to the nearest state.
constexpr double kAssignSoftening = 1e-3;
constexpr int kMaxAssignK = 32;  // k at most
double assign_outcome(const KdTree& tree, const Pose& pose, int k, std::vector<std::uint32_t>& states,
                      std::vector<float>& masses);

// A row from assigned outcomes: unit masses (k = 1) count each entry once, as before masses
// existed (the same probabilities, bit for bit).
void add_assigned_row(StateRows& rows, std::int32_t action, int k, std::vector<std::uint32_t>& states,
                      const std::vector<float>& masses);

// Fills the rows of `mdp` (states, goal and actions set) with every primitive action at every
// state (goal states only if opt.goal_rows). Chunked as `build` says (resumable); identical for any thread count.
// Returns the calls and thread-seconds of all chunks, loaded ones included.
BuildCost build_full_transitions(const Scene& scene, const NoiseModel& noise, Mdp& mdp, const KdTree& tree,
                                const TransitionOptions& opt, SimPool& sims, const RowBuildOptions& build);

}  // namespace cmdp
