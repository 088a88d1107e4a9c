#pragma once
// States where the goal is entered (ours; issue 32 item 2). Algorithm 1 finds contact-likely states
// under the start region's flights only, so a start that is not over the hole, or a long insertion,
// leaves the hole's mouth, walls and depth without states and the plan without a way in. Entry
// states are found backwards from the goal: from every goal state, every primitive action is held
// (with the task's noise) until the body leaves the contact band or the workspace; the contact
// poses it passes outside the goal, farther than `radius` from every state, are the ones to add --
// the poses a body on its way in passes through, the other way round.
#include <cstdint>
#include <vector>

#include "cmdp/cluster.hpp"
#include "cmdp/engine/sim_pool.hpp"
#include "cmdp/mdp/mdp.hpp"
#include "cmdp/nn/kdtree.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/plan_options.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

struct EntryOptions {
  int max_steps = 40;            // per flight (the task's step budget)
  double radius = CompositeParams{}.refine_radius;  // a pose farther than this from every state is added
  double contact_depth = 0.13;   // only poses with clearance at most this (the cloud's band)
  std::uint64_t seed = 0;
  std::size_t round = 1;         // keys the flights' noise (Stream::Entry)
  Cluster* cluster = nullptr;    // spreads the flights over its processes
};

struct EntryRound {
  std::vector<Pose> added;  // in flight and step order, kept apart by `radius`
  std::size_t flights = 0;  // goal states x actions
  SimStats stats;           // simulator calls of the flights, on every process
};

// The entry poses of `mdp`'s goal states under its actions. Identical for any number of workers in
// `sims`, and of processes in opt.cluster.
EntryRound entry_poses(const Scene& scene, const NoiseModel& noise, const Mdp& mdp, const KdTree& tree, SimPool& sims,
                       const EntryOptions& opt);

}  // namespace cmdp
