#include "cmdp/mdp/transitions.hpp"

#include <algorithm>

#include "cmdp/rng.hpp"

namespace cmdp {

Twist transition_noise(const NoiseModel& noise, const Pose& s, const Twist& u, std::uint64_t seed, std::uint32_t state,
                       std::uint32_t action, std::uint32_t sample, double scale) {
  // One outcome is one episode: a biased model draws its bias first (other models draw nothing).
  CounterRng rng(seed, Stream::Transitions, state, action, sample);
  const EpisodeNoise outcome(noise, rng, scale);
  return outcome.sample(s, u, rng);
}

void simulate_action(const Scene& scene, const NoiseModel& noise, Simulator& sim, const Mdp& mdp,
                     std::uint32_t state, std::uint32_t action, const TransitionOptions& opt, std::vector<Pose>& poses) {
  const Pose& s = mdp.states[state];
  const Twist& u = mdp.actions[action];
  poses.clear();
  for (int m = 0; m < opt.samples_per_action; ++m) {
    const auto sample = static_cast<std::uint32_t>(m);
    CounterRng world_rng(opt.seed, Stream::Worlds, state, action, sample);
    const World world = draw_world_at(scene, scene.robust, sim, s, world_rng);
    const WorldScope in(sim, world);
    const Twist w = transition_noise(noise, s, u, opt.seed, state, action, sample, world.noise_scale);
    poses.push_back(sim.propagate(s, u, w, scene.physics.dt));
  }
}

double assign_outcome(const KdTree& tree, const Pose& pose, int k, std::vector<std::uint32_t>& states,
                      std::vector<float>& masses) {
  double nearest = 0.0;
  if (k <= 1) {
    states.push_back(tree.nearest(pose, &nearest));
    masses.push_back(1.0f);
    return nearest;
  }
  std::uint32_t index[kMaxAssignK];
  double dist[kMaxAssignK];
  double point[kMaxCoords];  // the space's embedding: 3 for SE2, 7 for SE3
  tree.embed(pose, point);
  const std::size_t n = tree.knn(point, static_cast<std::size_t>(std::min(k, kMaxAssignK)), index, dist);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) total += 1.0 / (dist[i] + kAssignSoftening);
  for (std::size_t i = 0; i < n; ++i) {
    states.push_back(index[i]);
    masses.push_back(static_cast<float>(1.0 / (dist[i] + kAssignSoftening) / total));
  }
  return dist[0];
}

void add_assigned_row(StateRows& rows, std::int32_t action, int k, std::vector<std::uint32_t>& states,
                      const std::vector<float>& masses) {
  rows.add_row(action, states, nullptr, k > 1 ? &masses : nullptr);
}

BuildCost build_full_transitions(const Scene& scene, const NoiseModel& noise, Mdp& mdp, const KdTree& tree,
                                const TransitionOptions& opt, SimPool& sims, const RowBuildOptions& build) {
  RowBuildResult built = build_rows(mdp.num_states(), sims, build, [&](std::size_t s, int worker, StateRows& rows) {
    if (mdp.is_goal(s) && !opt.goal_rows) return;
    std::vector<Pose> poses;
    std::vector<std::uint32_t> outcomes;
    std::vector<float> masses;
    for (std::uint32_t a = 0; a < mdp.actions.size(); ++a) {
      simulate_action(scene, noise, sims[worker], mdp, static_cast<std::uint32_t>(s), a, opt, poses);
      outcomes.clear();
      masses.clear();
      for (const Pose& p : poses) assign_outcome(tree, p, 1, outcomes, masses);
      add_assigned_row(rows, static_cast<std::int32_t>(a), 1, outcomes, masses);
    }
  });
  assemble(mdp, built.rows);
  return {built.stats, built.compute_s};
}

}  // namespace cmdp
