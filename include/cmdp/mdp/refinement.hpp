#pragma once
// Policy-driven refinement of the composite cloud (ours; the paper samples its states once).
// Nearest-state aggregation is optimistic where the dynamics change faster than the cloud is
// dense: a body wedged on an edge moves a little, its outcome is snapped to a neighbouring state
// that lies further on, and the MDP believes in progress the real body never makes (the peg jammed
// tilted on the hole's edge, the corridor robot's blunt end caught on the corridor's corner).
// Refinement rolls the solved policy out from the task's start region, keeps the contact-likely
// poses it visits that no state represents (farther than `radius` from every state), and adds them
// to the cloud: their own rows are simulated, every stored outcome is assigned again, and the MDP is
// solved anew. A pose the robot really reaches then stands for itself.
#include <cstdint>
#include <vector>

#include "cmdp/plan_options.hpp"
#include "cmdp/nn/kdtree.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/policy/controller.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/cluster.hpp"
#include "cmdp/engine/sim_pool.hpp"

namespace cmdp {

struct RefinementOptions {
  int trials = CompositeParams{}.refine_trials;  // rollouts of the current policy per round
  double radius = CompositeParams{}.refine_radius;  // a visited pose farther than this from every state is added
  double contact_depth = 0.13;  // only poses with clearance at most this (the cloud's band)
  std::uint64_t seed = 0;
  std::size_t round = 1;        // keys the rollouts' randomness (Stream::Refinement)
  std::size_t first_trial = 0;  // the rollouts are the round's trials [first_trial, first_trial + trials)
  Cluster* cluster = nullptr;   // spreads the rollouts over its processes (cmdp/cluster.hpp)
};

struct RefinementRound {
  std::vector<Pose> added;  // the poses to add
  std::vector<Pose> unseen; // before keeping them apart: every visited pose no state stands for, in order
  std::size_t trials = 0, successes = 0;  // the rollouts, and those that reached the goal
  SimStats stats;           // simulator calls of the rollouts, on every process
};

// The poses to add, in trial and step order; each at least `radius` from every state and from the
// poses before it. Goal poses are left out. Identical for any number of workers in `sims`, and of
// processes in opt.cluster.
RefinementRound refinement_poses(const Scene& scene, const NoiseModel& noise, const ControllerFactory& make_controller,
                                 const KdTree& tree, SimPool& sims, const RefinementOptions& opt);

// More rollouts of the same round (`more`: its trials that followed `round`'s) joined to it: the
// counts summed and the poses kept apart in trial order, as if the round had run them all at once.
void extend_round(RefinementRound& round, const RefinementRound& more, const StateSpace& space, double radius);

// Of `poses`, in order, those farther than `radius` from every one kept before them. For spaces
// whose metric is at least |dx| and |dy| of the first two coordinates (SE2, SE3).
std::vector<Pose> kept_apart(const StateSpace& space, const std::vector<Pose>& poses, double radius);

}  // namespace cmdp
