#include "cmdp/mdp/transitions.hpp"

#include "cmdp/rng.hpp"

namespace cmdp {

Twist transition_noise(const NoiseModel& noise, const Pose& s, const Twist& u, std::uint64_t seed, std::uint32_t state,
                       std::uint32_t action, std::uint32_t sample) {
  CounterRng rng(seed, Stream::Transitions, state, action, sample);
  return noise.sample(s, u, rng);
}

void simulate_action(const Scene& scene, const NoiseModel& noise, Box2DSimulator& sim, const KdTree& tree,
                     const Mdp& mdp, std::uint32_t state, std::uint32_t action, const TransitionOptions& opt,
                     std::vector<std::uint32_t>& outcomes, std::vector<double>* nearest_distance,
                     std::vector<Pose>* poses) {
  const Pose& s = mdp.states[state];
  const Twist& u = mdp.actions[action];
  outcomes.clear();
  if (nearest_distance) nearest_distance->clear();
  if (poses) poses->clear();
  for (int m = 0; m < opt.samples_per_action; ++m) {
    const Twist w = transition_noise(noise, s, u, opt.seed, state, action, static_cast<std::uint32_t>(m));
    const Pose next = sim.propagate(s, u, w, scene.physics.dt);
    double d = 0.0;
    outcomes.push_back(tree.nearest(next, &d));
    if (nearest_distance) nearest_distance->push_back(d);
    if (poses) poses->push_back(next);
  }
}

BuildCost build_full_transitions(const Scene& scene, const NoiseModel& noise, Mdp& mdp, const KdTree& tree,
                                const TransitionOptions& opt, SimPool& sims, const RowBuildOptions& build) {
  RowBuildResult built = build_rows(mdp.num_states(), sims, build, [&](std::size_t s, int worker, StateRows& rows) {
    if (mdp.is_goal(s) && !opt.goal_rows) return;
    std::vector<std::uint32_t> outcomes;
    for (std::uint32_t a = 0; a < mdp.actions.size(); ++a) {
      simulate_action(scene, noise, sims[worker], tree, mdp, static_cast<std::uint32_t>(s), a, opt, outcomes, nullptr);
      rows.add_row(static_cast<std::int32_t>(a), outcomes, nullptr);
    }
  });
  assemble(mdp, built.rows);
  return {built.stats, built.compute_s};
}

}  // namespace cmdp
