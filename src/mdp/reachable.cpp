#include "cmdp/mdp/reachable.hpp"

#include <algorithm>
#include <cmath>

namespace cmdp {

std::vector<std::uint32_t> reachable_from(const std::vector<Pose>& states, double w, const Pose& s0,
                                          std::vector<std::pair<std::uint32_t, double>> candidates,
                                          const ReachableOptions& opt) {
  struct Cone {
    double ux, uy, ut, cosine;
  };
  std::vector<Cone> cones;
  std::vector<std::uint32_t> visible;
  const double r2 = opt.occlusion_radius * opt.occlusion_radius;
  // Nearest first, ties to the lower index. (Taking them from a heap instead, in the hope that the
  // visit ends early, cost more: most visits see most candidates.)
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second < b.second : a.first < b.first;
  });
  for (const auto& [i, d] : candidates) {
    if (d <= 0.0) continue;
    if (d > opt.max_distance) break;
    const Pose& s = states[i];
    const double ux = (s.x - s0.x) / d, uy = (s.y - s0.y) / d, ut = w * (s.theta - s0.theta) / d;
    bool hidden = false;
    for (const Cone& c : cones)
      if (ux * c.ux + uy * c.uy + ut * c.ut > c.cosine) {
        hidden = true;
        break;
      }
    if (hidden) continue;
    cones.push_back({ux, uy, ut, d / std::sqrt(d * d + r2)});
    if (d > opt.min_distance) {
      visible.push_back(i);
      if (visible.size() >= opt.max_targets) break;
    }
  }
  return visible;
}

std::vector<std::uint32_t> reachable_states(const std::vector<Pose>& states, const KdTree& tree, const Pose& s0,
                                            const ReachableOptions& opt) {
  std::vector<std::pair<std::uint32_t, double>> candidates;
  if (std::isfinite(opt.max_distance)) {
    double point[3];
    tree.embed(s0, point);
    tree.within(point, opt.max_distance, candidates);
  } else {
    candidates.reserve(states.size());
    for (std::uint32_t i = 0; i < states.size(); ++i)
      candidates.emplace_back(i, distance(s0, states[i], tree.angular_weight()));
  }
  return reachable_from(states, tree.angular_weight(), s0, std::move(candidates), opt);
}

}  // namespace cmdp
