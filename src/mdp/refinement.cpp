#include "cmdp/mdp/refinement.hpp"

#include <memory>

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
        rollout(scene, noise, *controllers[worker], sim, opt.seed, (opt.round << 32) | i, &path, Stream::Refinement,
                /*robust=*/true);
        std::vector<Pose> unseen;
        for (const Pose& p : path) {
          if (scene.goal_index(p) >= 0 || sim.clearance(p) > opt.contact_depth) continue;
          double d = 0.0;
          tree.nearest(p, &d);
          if (d > opt.radius) unseen.push_back(p);
        }
        out.push_back(static_cast<double>(sim.stats().calls - before.calls));
        out.push_back(static_cast<double>(sim.stats().engine_calls - before.engine_calls));
        for (const Pose& p : unseen)
          for (int k = 0; k < dim; ++k) out.push_back(p[k]);
      });
  RefinementRound round;
  std::vector<std::vector<Pose>> unseen(trials);
  for (std::size_t i = 0; i < trials; ++i) {
    round.stats.calls += static_cast<std::uint64_t>(found[i][0]);
    round.stats.engine_calls += static_cast<std::uint64_t>(found[i][1]);
    for (std::size_t j = 2; j + static_cast<std::size_t>(dim) <= found[i].size(); j += static_cast<std::size_t>(dim)) {
      Pose p;
      for (int k = 0; k < dim; ++k) p[k] = found[i][j + static_cast<std::size_t>(k)];
      unseen[i].push_back(p);
    }
  }
  // Then, in order, keep those farther than radius from the ones kept before them.
  std::vector<Pose>& added = round.added;
  for (const auto& poses : unseen)
    for (const Pose& p : poses) {
      bool covered = false;
      for (const Pose& q : added)
        if (scene.space->distance(p, q) <= opt.radius) {
          covered = true;
          break;
        }
      if (!covered) added.push_back(p);
    }
  return round;
}

}  // namespace cmdp
