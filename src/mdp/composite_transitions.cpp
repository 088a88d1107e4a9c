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

namespace {
void keep_raw(StateRows& rows, int dim, const Pose& p, double steps) {
  for (int i = 0; i < dim; ++i) rows.raw.push_back(static_cast<float>(p[i]));
  rows.raw.push_back(static_cast<float>(steps));
}

// An option's duration: the paper's DIST(s, s') / dt to the state it ended at, or the steps flown.
float option_tau(const StateSpace& space, const CompositeTransitionOptions& opt, double dt, const Pose& origin,
                 const Pose& end, double steps) {
  if (opt.tau == TauMode::Measured) return static_cast<float>(steps);
  const double d = space.command_distance(end, origin);
  return static_cast<float>(std::max(1.0, d / dt));
}
}  // namespace

RowBuildResult build_composite_rows(const Scene& scene, const NoiseModel& noise, const Mdp& mdp, const KdTree& tree,
                                    const CompositeTransitionOptions& opt, SimPool& sims, const RowBuildOptions& build) {
  const double dt = scene.physics.dt;
  const StateSpace& space = *scene.space;
  const int dim = space.dim();
  const auto fill = [&](std::size_t s, int worker, StateRows& rows) {
    if (mdp.is_goal(s) && !opt.primitive.goal_rows) return;
    Simulator& sim = sims[worker];
    std::vector<std::uint32_t> outcomes;
    std::vector<float> masses;
    std::vector<Pose> poses;
    for (std::uint32_t a = 0; a < mdp.actions.size(); ++a) {
      simulate_action(scene, noise, sim, mdp, static_cast<std::uint32_t>(s), a, opt.primitive, poses);
      outcomes.clear();
      masses.clear();
      std::size_t too_far = 0;
      for (const Pose& p : poses) too_far += assign_outcome(tree, p, opt.assign_k, outcomes, masses) > opt.far_radius;
      if (static_cast<double>(too_far) < opt.too_far_share * static_cast<double>(poses.size())) {
        add_assigned_row(rows, static_cast<std::int32_t>(a), opt.assign_k, outcomes, masses);
        for (const Pose& p : poses) keep_raw(rows, dim, p, 1.0);
      } else {
        ++rows.dropped;  // this state is a surface point
      }
    }
    if (rows.dropped == 0) return;
    const Pose& origin = mdp.states[s];
    for (std::uint32_t t : reachable_states(mdp.states, tree, origin, opt.reach)) {
      std::vector<float> taus;
      outcomes.clear();
      for (int m = 0; m < opt.option_samples; ++m) {
        CounterRng rng(opt.primitive.seed, Stream::Options, s, t, static_cast<std::uint64_t>(m));
        CounterRng world_rng(opt.primitive.seed, Stream::OptionWorlds, s, t, static_cast<std::uint64_t>(m));
        const World world = draw_world_at(scene, scene.robust, sim, origin, world_rng);  // for the whole flight
        const WorldScope in(sim, world);
        const Flight f = fly_feedback(scene, noise, sim, tree, mdp.states, origin, mdp.states[t], opt.flight, rng,
                                      nullptr, world.noise_scale);
        outcomes.push_back(f.state);
        taus.push_back(option_tau(space, opt, dt, origin, mdp.states[f.state], f.steps));
        keep_raw(rows, dim, f.pose, f.steps);
      }
      rows.option_targets.push_back(t);
      rows.add_row(-static_cast<std::int32_t>(rows.option_targets.size()), outcomes, &taus);
    }
  };
  return build_rows(mdp.num_states(), sims, build, fill);
}

void reassign_outcomes(const Mdp& mdp, const KdTree& tree, const CompositeTransitionOptions& opt, double dt,
                       std::size_t s, StateRows& rows) {
  StateRows fresh;
  fresh.dropped = rows.dropped;
  fresh.option_targets = rows.option_targets;
  fresh.raw = std::move(rows.raw);
  const Pose& origin = mdp.states[s];
  const StateSpace& space = *tree.space();
  const std::size_t stride = static_cast<std::size_t>(space.dim()) + 1;  // coordinates, then steps
  std::vector<std::uint32_t> outcomes;
  std::vector<float> taus, masses;
  std::size_t k = 0;  // next raw outcome
  for (std::int32_t a : rows.action) {
    const std::size_t n = static_cast<std::size_t>(a >= 0 ? opt.primitive.samples_per_action : opt.option_samples);
    if ((k + n) * stride > fresh.raw.size()) throw std::logic_error("reassign_outcomes: fewer stored outcomes than rows");
    const auto raw_pose = [&](std::size_t j) {  // stored outcome j of this state
      const float* r = &fresh.raw[stride * j];
      Pose p;
      for (int i = 0; i < space.dim(); ++i) p[i] = r[i];
      return p;
    };
    outcomes.clear();
    masses.clear();
    taus.clear();
    if (a >= 0) {
      for (std::size_t m = 0; m < n; ++m, ++k) assign_outcome(tree, raw_pose(k), opt.assign_k, outcomes, masses);
      add_assigned_row(fresh, a, opt.assign_k, outcomes, masses);
      continue;
    }
    for (std::size_t m = 0; m < n; ++m, ++k) {  // an option ends at its nearest state (its duration depends on it)
      const std::uint32_t e = tree.nearest(raw_pose(k));
      outcomes.push_back(e);
      taus.push_back(option_tau(space, opt, dt, origin, mdp.states[e], fresh.raw[stride * k + stride - 1]));
    }
    fresh.add_row(a, outcomes, &taus);
  }
  rows = std::move(fresh);
}

CompositeStats composite_stats(const std::vector<StateRows>& rows) {
  CompositeStats stats;
  for (const StateRows& r : rows) {
    stats.surface_points += r.dropped > 0;
    stats.dropped_rows += r.dropped;
  }
  return stats;
}

}  // namespace cmdp
