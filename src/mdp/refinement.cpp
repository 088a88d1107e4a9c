#include "cmdp/mdp/refinement.hpp"

#include <cmath>
#include <cstdint>
#include <memory>
#include <unordered_map>

#include "cmdp/eval/evaluate.hpp"
#include "cmdp/parallel.hpp"

namespace cmdp {

RefinementRound refinement_poses(const Scene& scene, const NoiseModel& noise, const ControllerFactory& make_controller,
                                 const KdTree& tree, SimPool& sims, const RefinementOptions& opt) {
  const std::size_t trials = static_cast<std::size_t>(std::max(0, opt.trials));
  const int dim = scene.space->dim();
  std::vector<std::unique_ptr<Controller>> controllers;
  for (int w = 0; w < sims.size(); ++w) controllers.push_back(make_controller());
  // Per trial, its simulator calls, then the visited poses no state stands for (against the cloud
  // only: fixed, so parallel).
  const std::vector<std::vector<double>> found =
      share_items(opt.cluster, trials, sims.size(), [&](std::size_t i, int worker, std::vector<double>& out) {
        Simulator& sim = sims[worker];
        const SimStats before = sim.stats();
        std::vector<Pose> path;
        const TrialResult result = rollout(scene, noise, *controllers[worker], sim, opt.seed, (opt.round << 32) | (opt.first_trial + i),
                                           &path, Stream::Refinement, /*robust=*/true);
        std::vector<Pose> unseen;
        for (const Pose& p : path) {
          if (scene.goal_index(p) >= 0 || sim.clearance(p) > opt.contact_depth) continue;
          double d = 0.0;
          tree.nearest(p, &d);
          if (d > opt.radius) unseen.push_back(p);
        }
        put_calls(out, sim, before);
        out.push_back(result.success ? 1.0 : 0.0);
        put_poses(out, unseen, dim);
      });
  RefinementRound round;
  round.trials = trials;
  for (std::size_t i = 0; i < trials; ++i) {  // in trial and step order
    add_calls(found[i], round.stats);
    round.successes += found[i][kCallValues] > 0.5 ? 1 : 0;
    take_poses(found[i], kCallValues + 1, dim, round.unseen);
  }
  // Then, in order, keep those farther than radius from the ones kept before them.
  round.added = kept_apart(*scene.space, round.unseen, opt.radius);
  return round;
}

void extend_round(RefinementRound& round, const RefinementRound& more, const StateSpace& space, double radius) {
  round.trials += more.trials;
  round.successes += more.successes;
  round.stats.calls += more.stats.calls;
  round.stats.engine_calls += more.stats.engine_calls;
  round.unseen.insert(round.unseen.end(), more.unseen.begin(), more.unseen.end());
  round.added = kept_apart(space, round.unseen, radius);
}

std::vector<Pose> kept_apart(const StateSpace& space, const std::vector<Pose>& poses, double radius) {
  // Every space's metric is at least |dx| and |dy| (SE2's and SE3's poses begin with x, y), so a
  // kept pose within radius of p lies in p's cell of a grid over (x, y) or in one of the eight
  // around it; the cells are a little wider than radius so that rounding cannot put it two away.
  const double cell = std::max(radius, 1e-9) * (1.0 + 1e-6);
  const auto key = [](std::int64_t i, std::int64_t j) { return (static_cast<std::uint64_t>(i) << 32) ^ static_cast<std::uint32_t>(j); };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
  std::vector<Pose> kept;
  for (const Pose& p : poses) {
    const auto i = static_cast<std::int64_t>(std::floor(p[0] / cell)), j = static_cast<std::int64_t>(std::floor(p[1] / cell));
    bool covered = false;
    for (std::int64_t di = -1; di <= 1 && !covered; ++di)
      for (std::int64_t dj = -1; dj <= 1 && !covered; ++dj) {
        const auto it = grid.find(key(i + di, j + dj));
        if (it == grid.end()) continue;
        for (std::size_t q : it->second)
          if (space.distance(p, kept[q]) <= radius) {
            covered = true;
            break;
          }
      }
    if (covered) continue;
    grid[key(i, j)].push_back(kept.size());
    kept.push_back(p);
  }
  return kept;
}

}  // namespace cmdp
