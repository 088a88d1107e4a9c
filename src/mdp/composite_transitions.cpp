#include "cmdp/mdp/composite_transitions.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>


namespace cmdp {

TauMode parse_tau_mode(const std::string& name) {
  if (name == "distance") return TauMode::Distance;
  if (name == "measured") return TauMode::Measured;
  throw std::invalid_argument("tau must be distance or measured, got '" + name + "'");
}

const char* to_string(TauMode mode) { return mode == TauMode::Distance ? "distance" : "measured"; }

BuildCost build_composite_transitions(const Scene& scene, const NoiseModel& noise, Mdp& mdp, const KdTree& tree,
                                     const CompositeTransitionOptions& opt, SimPool& sims, const RowBuildOptions& build,
                                     CompositeStats& stats) {
  const double dt = scene.physics.dt;
  const auto fill = [&](std::size_t s, int worker, StateRows& rows) {
    if (mdp.is_goal(s) && !opt.primitive.goal_rows) return;
    Box2DSimulator& sim = sims[worker];
    std::vector<std::uint32_t> outcomes;
    std::vector<double> nearest;
    for (std::uint32_t a = 0; a < mdp.actions.size(); ++a) {
      simulate_action(scene, noise, sim, tree, mdp, static_cast<std::uint32_t>(s), a, opt.primitive, outcomes, &nearest);
      const auto too_far = std::count_if(nearest.begin(), nearest.end(), [&](double d) { return d > opt.far_radius; });
      if (too_far < opt.too_far_share * static_cast<double>(outcomes.size()))
        rows.add_row(static_cast<std::int32_t>(a), outcomes, nullptr);
      else
        ++rows.dropped;  // this state is a surface point
    }
    if (rows.dropped == 0) return;
    const Pose& origin = mdp.states[s];
    for (std::uint32_t t : reachable_states(mdp.states, tree, origin, opt.reach)) {
      std::vector<float> taus;
      outcomes.clear();
      for (int m = 0; m < opt.option_samples; ++m) {
        CounterRng rng(opt.primitive.seed, Stream::Options, s, t, static_cast<std::uint64_t>(m));
        const Flight f = fly_feedback(scene, noise, sim, tree, mdp.states, origin, mdp.states[t], opt.flight, rng);
        outcomes.push_back(f.state);
        if (opt.tau == TauMode::Measured) {
          taus.push_back(static_cast<float>(f.steps));
        } else {
          const Pose& e = mdp.states[f.state];
          const double d = std::sqrt((e.x - origin.x) * (e.x - origin.x) + (e.y - origin.y) * (e.y - origin.y) +
                                     (e.theta - origin.theta) * (e.theta - origin.theta));
          taus.push_back(static_cast<float>(std::max(1.0, d / dt)));
        }
      }
      rows.option_targets.push_back(t);
      rows.add_row(-static_cast<std::int32_t>(rows.option_targets.size()), outcomes, &taus);
    }
  };
  RowBuildResult built = build_rows(mdp.num_states(), sims, build, fill);
  stats = {};
  for (const StateRows& r : built.rows) {
    stats.surface_points += r.dropped > 0;
    stats.dropped_rows += r.dropped;
  }
  assemble(mdp, built.rows);
  return {built.stats, built.compute_s};
}

}  // namespace cmdp
