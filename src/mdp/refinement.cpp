#include "cmdp/mdp/refinement.hpp"

#include <memory>

#include "cmdp/eval/evaluate.hpp"
#include "cmdp/parallel.hpp"

namespace cmdp {

std::vector<Pose> refinement_poses(const Scene& scene, const NoiseModel& noise, const ControllerFactory& make_controller,
                                   const KdTree& tree, SimPool& sims, const RefinementOptions& opt) {
  const std::size_t trials = static_cast<std::size_t>(std::max(0, opt.trials));
  std::vector<std::unique_ptr<Controller>> controllers;
  for (int w = 0; w < sims.size(); ++w) controllers.push_back(make_controller());
  // Per trial, the visited poses no state stands for (against the cloud only: fixed, so parallel).
  std::vector<std::vector<Pose>> unseen(trials);
  parallel_for(trials, sims.size(), [&](std::size_t i, int worker) {
    std::vector<Pose> path;
    rollout(scene, noise, *controllers[worker], sims[worker], opt.seed, (opt.round << 32) | i, &path,
            Stream::Refinement, /*robust=*/true);
    for (const Pose& p : path) {
      if (scene.goal_index(p) >= 0 || sims[worker].clearance(p) > opt.contact_depth) continue;
      double d = 0.0;
      tree.nearest(p, &d);
      if (d > opt.radius) unseen[i].push_back(p);
    }
  }, 4);
  // Then, in order, keep those farther than radius from the ones kept before them.
  std::vector<Pose> added;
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
  return added;
}

}  // namespace cmdp
