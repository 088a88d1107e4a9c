#pragma once
// GETREACHABLE (paper III-B, Alg. 2, Fig. 3): the states that, used as a feedback target from s0,
// would be the neighbour reached first. Candidates are visited nearest first in the metric space
// (x, y, w theta); each accepted state hides a cone behind it whose half-angle is that of a ball of
// `occlusion_radius` at its distance (cosine d / sqrt(d^2 + r^2)), so near states hide wide cones.
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "cmdp/nn/kdtree.hpp"
#include "cmdp/plan_options.hpp"
#include "cmdp/pose.hpp"

namespace cmdp {

struct ReachableOptions {
  double occlusion_radius = CompositeParams{}.occlusion_radius;  // r in the cone cosine d / sqrt(d^2 + r^2)
  double min_distance = 0.0;       // closer states occlude but are not returned (the paper: sigma dt)
  double max_distance = std::numeric_limits<double>::infinity();  // candidates beyond are not visited
  std::size_t max_targets = std::numeric_limits<std::size_t>::max();  // keep the nearest this many
};

// Unoccluded states among `candidates` (index, distance to s0; any order), visited by distance
// (equal distances: lower index first). s0 itself and states at distance 0 are skipped.
std::vector<std::uint32_t> reachable_from(const StateSpace& space, const std::vector<Pose>& states, const Pose& s0,
                                          std::vector<std::pair<std::uint32_t, double>> candidates,
                                          const ReachableOptions& opt);

// The same over every state (within opt.max_distance), using the tree (made from `states`, with its
// space) for the candidates.
std::vector<std::uint32_t> reachable_states(const std::vector<Pose>& states, const KdTree& tree, const Pose& s0,
                                            const ReachableOptions& opt);

}  // namespace cmdp
