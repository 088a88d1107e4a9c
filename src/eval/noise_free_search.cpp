#include "cmdp/eval/noise_free_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace cmdp {

namespace {
using Cell = std::array<std::int64_t, kMaxCoords>;  // a pose's coordinates rounded to the cell size
struct CellHash {
  std::size_t operator()(const Cell& c) const {
    std::size_t h = 0;
    for (std::int64_t v : c) h = h * 1000003u ^ static_cast<std::size_t>(v);
    return h;
  }
};

struct Node {
  Pose pose;
  double f;             // depth + lower bound on the steps still needed
  Cell cell;
  std::size_t parent;   // index into the previous depth's beam
};
}  // namespace

BeamSearchResult noise_free_shortest_path(const Scene& scene, Simulator& sim, const Pose& start,
                                          const std::vector<Twist>& actions, const BeamSearchOptions& opt) {
  const StateSpace& space = *scene.space;
  double max_step = 0.0;  // the farthest one step can move, in command distance
  for (const Twist& u : actions) max_step = std::max(max_step, u.norm());
  max_step *= scene.physics.dt;
  const auto lower_bound = [&](const Pose& p) {
    double best = INFINITY;
    for (const Region& g : scene.goals) best = std::min(best, space.command_distance(g, p) / max_step);
    return best;
  };
  const auto cell_of = [&](const Pose& p) {
    Cell c{};
    for (int i = 0; i < space.dim(); ++i) c[i] = std::llround(p[i] / opt.cell);
    return c;
  };

  BeamSearchResult result;
  if (scene.goal_index(start) >= 0) {
    result.steps = 0;
    result.goal = scene.goal_index(start);
    result.path = {start};
    return result;
  }
  const int max_steps = opt.max_steps > 0 ? opt.max_steps : scene.step_budget;
  std::vector<std::vector<Node>> beams(1);  // beams[d]: the poses kept at depth d (for the path back)
  beams[0].push_back({start, lower_bound(start), cell_of(start), 0});
  for (int depth = 1; depth <= max_steps && !beams.back().empty(); ++depth) {
    const std::vector<Node>& beam = beams.back();
    std::vector<Node> next;
    std::unordered_map<Cell, std::size_t, CellHash> seen;  // cell -> index in next
    for (std::size_t i = 0; i < beam.size(); ++i) {
      for (const Twist& u : actions) {
        const Pose q = sim.propagate(beam[i].pose, u, Twist{}, scene.physics.dt);
        ++result.expansions;
        if (scene.goal_index(q) >= 0) {
          // The first goal pose at the smallest depth (beam and action order: deterministic).
          result.steps = depth;
          result.goal = scene.goal_index(q);
          result.path.assign(static_cast<std::size_t>(depth) + 1, Pose{});
          result.path[depth] = q;
          std::size_t k = i;
          for (int d = depth - 1; d >= 0; --d) {
            result.path[d] = beams[d][k].pose;
            k = beams[d][k].parent;
          }
          return result;
        }
        const Node n{q, depth + lower_bound(q), cell_of(q), i};
        const auto [it, fresh] = seen.emplace(n.cell, next.size());
        if (fresh) next.push_back(n);
        else if (n.f < next[it->second].f) next[it->second] = n;
      }
    }
    // Smallest f first; equal f by cell, so the kept set does not depend on hashing.
    std::sort(next.begin(), next.end(), [](const Node& a, const Node& b) {
      return a.f != b.f ? a.f < b.f : a.cell < b.cell;
    });
    if (next.size() > opt.beam) next.resize(opt.beam);
    beams.push_back(std::move(next));
  }
  return result;
}

}  // namespace cmdp
