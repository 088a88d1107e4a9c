#include "cmdp/mdp/entry_states.hpp"

#include "cmdp/mdp/refinement.hpp"
#include "cmdp/rng.hpp"

namespace cmdp {

EntryRound entry_poses(const Scene& scene, const NoiseModel& noise, const Mdp& mdp, const KdTree& tree, SimPool& sims,
                       const EntryOptions& opt) {
  std::vector<std::size_t> goals;
  for (std::size_t s = 0; s < mdp.num_states(); ++s)
    if (mdp.is_goal(s)) goals.push_back(s);
  const std::size_t A = mdp.actions.size();
  const int dim = scene.space->dim();
  EntryRound round;
  round.flights = goals.size() * A;
  const std::vector<std::vector<double>> found =
      share_items(opt.cluster, round.flights, sims.size(), [&](std::size_t i, int worker, std::vector<double>& out) {
        Simulator& sim = sims[worker];
        const SimStats before = sim.stats();
        const Twist& a = mdp.actions[i % A];
        CounterRng rng(opt.seed, Stream::Entry, opt.round, i), bias_rng(opt.seed, Stream::Entry, opt.round, i, 1);
        const EpisodeNoise episode(noise, bias_rng);
        Pose p = mdp.states[goals[i / A]];
        std::vector<Pose> passed;
        for (int step = 0; step < opt.max_steps; ++step) {
          p = sim.propagate(p, a, episode.sample(p, a, rng), scene.physics.dt);
          if (!scene.workspace.contains(p)) break;
          if (scene.goal_index(p) >= 0) continue;
          if (sim.clearance(p) > opt.contact_depth) break;  // free space: the options' part of the way
          double d = 0.0;
          tree.nearest(p, &d);
          if (d > opt.radius) passed.push_back(p);
        }
        put_calls(out, sim, before);
        put_poses(out, passed, dim);
      });
  std::vector<Pose> passed;  // in flight and step order
  for (const std::vector<double>& f : found) {
    add_calls(f, round.stats);
    take_poses(f, kCallValues, dim, passed);
  }
  round.added = kept_apart(*scene.space, passed, opt.radius);
  return round;
}

}  // namespace cmdp
