#include "cmdp/mdp/composite_transitions.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cmdp/parallel.hpp"

namespace cmdp {

TauMode parse_tau_mode(const std::string& name) {
  if (name == "distance") return TauMode::Distance;
  if (name == "measured") return TauMode::Measured;
  throw std::invalid_argument("tau must be distance or measured, got '" + name + "'");
}

const char* to_string(TauMode mode) { return mode == TauMode::Distance ? "distance" : "measured"; }

void build_composite_transitions(const Scene& scene, const NoiseModel& noise, Mdp& mdp, const KdTree& tree,
                                 const CompositeTransitionOptions& opt, SimPool& sims, Progress* progress,
                                 CompositeStats& stats) {
  const std::size_t S = mdp.num_states();
  const double dt = scene.physics.dt;
  std::vector<StateRows> rows(S);
  std::vector<char> surface(S, 0);
  std::vector<std::uint32_t> dropped(S, 0);
  parallel_for(S, opt.primitive.threads, [&](std::size_t s, int worker) {
    if (mdp.is_goal(s)) {
      if (progress) progress->tick();
      return;
    }
    Box2DSimulator& sim = sims[worker];
    std::vector<std::uint32_t> outcomes;
    std::vector<double> nearest;
    for (std::uint32_t a = 0; a < mdp.actions.size(); ++a) {
      simulate_action(scene, noise, sim, tree, mdp, static_cast<std::uint32_t>(s), a, opt.primitive, outcomes, &nearest);
      const auto too_far = std::count_if(nearest.begin(), nearest.end(), [&](double d) { return d > opt.far_radius; });
      if (too_far < opt.too_far_share * static_cast<double>(outcomes.size())) {
        rows[s].add_row(static_cast<std::int32_t>(a), outcomes, nullptr);
      } else {
        surface[s] = 1;
        ++dropped[s];
      }
    }
    if (surface[s]) {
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
        rows[s].option_targets.push_back(t);
        rows[s].add_row(-static_cast<std::int32_t>(rows[s].option_targets.size()), outcomes, &taus);
      }
    }
    if (progress) progress->tick();
  });
  assemble(mdp, rows);
  stats = {};
  for (std::size_t s = 0; s < S; ++s) {
    stats.surface_points += surface[s];
    stats.dropped_rows += dropped[s];
  }
}

}  // namespace cmdp
