#include "cmdp/mdp/reachable.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cmdp {
namespace {

// N: the embedding's dimension when fixed at compile time (the common case, unrolled), else -1.
template <int N>
std::vector<std::uint32_t> visit(const StateSpace& space, const std::vector<Pose>& states, const Pose& s0,
                                 const std::vector<std::pair<std::uint32_t, double>>& candidates,
                                 const ReachableOptions& opt) {
  const int n = N > 0 ? N : space.embedding_dim();
  struct Cone {
    double u[kMaxCoords];  // unit direction in the embedding
    double cosine;
  };
  std::vector<Cone> cones;
  std::vector<std::uint32_t> visible;
  const double r2 = opt.occlusion_radius * opt.occlusion_radius;
  for (const auto& [i, d] : candidates) {
    if (d <= 0.0) continue;
    if (d > opt.max_distance) break;
    Cone next;
    space.displacement(s0, states[i], next.u);
    for (int k = 0; k < n; ++k) next.u[k] /= d;
    bool hidden = false;
    for (const Cone& c : cones) {
      double dot = 0.0;
      for (int k = 0; k < n; ++k) dot += next.u[k] * c.u[k];
      if (dot > c.cosine) {
        hidden = true;
        break;
      }
    }
    if (hidden) continue;
    next.cosine = d / std::sqrt(d * d + r2);
    cones.push_back(next);
    if (d > opt.min_distance) {
      visible.push_back(i);
      if (visible.size() >= opt.max_targets) break;
    }
  }
  return visible;
}

}  // namespace

std::vector<std::uint32_t> reachable_from(const StateSpace& space, const std::vector<Pose>& states, const Pose& s0,
                                          std::vector<std::pair<std::uint32_t, double>> candidates,
                                          const ReachableOptions& opt) {
  // Nearest first, ties to the lower index. (Taking them from a heap instead, in the hope that the
  // visit ends early, cost more: most visits see most candidates.)
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second < b.second : a.first < b.first;
  });
  if (space.embedding_dim() == 3) return visit<3>(space, states, s0, candidates, opt);
  return visit<-1>(space, states, s0, candidates, opt);
}

std::vector<std::uint32_t> reachable_states(const std::vector<Pose>& states, const KdTree& tree, const Pose& s0,
                                            const ReachableOptions& opt) {
  const StateSpace* space = tree.space();
  if (!space) throw std::logic_error("reachable_states: the tree was not made from poses");
  std::vector<std::pair<std::uint32_t, double>> candidates;
  if (std::isfinite(opt.max_distance)) {
    double point[kMaxCoords];
    tree.embed(s0, point);
    tree.within(point, opt.max_distance, candidates);
  } else {
    candidates.reserve(states.size());
    for (std::uint32_t i = 0; i < states.size(); ++i) candidates.emplace_back(i, space->distance(s0, states[i]));
  }
  return reachable_from(*space, states, s0, std::move(candidates), opt);
}

}  // namespace cmdp
