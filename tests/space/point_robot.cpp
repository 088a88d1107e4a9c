// The seam between the pipeline and SE2/Box2D: a point robot in R^2 with an analytic half-plane
// engine (tests/point_robot.hpp) runs through the same sampling, transitions, value iteration,
// execution and evaluation code as the SE2 scenes, against a task whose optimum is known.
#include <gtest/gtest.h>

#include <cmath>

#include "cmdp/artifact.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/planner.hpp"
#include "point_robot.hpp"
#include "test_support.hpp"

using namespace cmdp;
using namespace cmdp_test;

namespace {
// Steps the optimal policy needs from x: straight east at 0.1 per step until x >= 0.9.
int optimal_steps(double x) { return std::max(0, static_cast<int>(std::ceil((0.9 - x) / 0.1 - 1e-9))); }

PlanOptions options(std::size_t samples) {
  PlanOptions po;
  po.samples = samples;
  po.goal_samples = 20;
  po.samples_per_action = 8;
  po.seed = 3;
  return po;
}
}  // namespace

TEST(PointRobot, EngineSlidesAlongWallsAndNeverLeavesTheRoom) {
  RoomSimulator sim(unit_room());
  const double dt = 0.1;
  // Into the floor at 45 degrees: the normal part is removed, the tangential part kept.
  const Pose p = sim.propagate(Pose{0.5, 0.02}, Twist{std::sqrt(0.5), -std::sqrt(0.5)}, Twist{}, dt);
  EXPECT_NEAR(p[0], 0.5 + std::sqrt(0.5) * dt, 1e-12);
  EXPECT_EQ(p[1], 0.0);
  EXPECT_TRUE(sim.in_contact(p));
  // Into a corner: it stops there.
  const Pose c = sim.propagate(Pose{0.99, 0.01}, Twist{1, -1}, Twist{}, dt);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_EQ(c[1], 0.0);
  CounterRng rng(1, Stream::Validation);
  for (int k = 0; k < 1000; ++k) {
    const Pose q{rng.uniform(0, 1), rng.uniform(0, 1)};
    const Twist u{rng.normal(), rng.normal()};
    EXPECT_GE(sim.clearance(sim.propagate(q, u, Twist{}, dt)), -1e-15) << "penetration";
  }
}

TEST(PointRobot, FullMdpFindsTheKnownOptimalPolicy) {
  const Scene scene = strip_scene(0.1);
  const RoomEngine engine(unit_room());
  const auto plan = plan_full(scene, engine, options(2000));
  const Mdp& m = plan->mdp;
  ASSERT_EQ(m.actions.size(), 8u);
  ASSERT_TRUE(m.check().empty()) << m.check();
  std::int32_t east = -1;
  for (std::size_t a = 0; a < m.actions.size(); ++a)
    if (m.actions[a][0] == 1.0 && m.actions[a][1] == 0.0) east = static_cast<std::int32_t>(a);
  ASSERT_GE(east, 0);
  // The sampled MDP approximates this to its resolution: the step count jumps at x = 0.9 - 0.1 k,
  // and a state's outcomes go to sampled states a spacing (~0.02 here) away, so near a jump a
  // sideways move can look as good. Hence shares and a step of slack, not exact equality.
  int checked = 0, eastward = 0, off_by_more = 0;
  double worst_gap = 0.0, worst_steps = 0.0;
  for (std::size_t s = 0; s < m.num_states(); ++s) {
    if (m.is_goal(s)) continue;
    const double x = m.states[s][0];
    // East is optimal everywhere (a diagonal ties where the step count leaves it room, never
    // more): its value is the state's, and the policy never moves away from the strip.
    std::uint64_t east_row = m.state_rows[s];
    while (m.row_action[east_row] != east) ++east_row;
    worst_gap = std::max(worst_gap, plan->solution.value[s] - row_value(m, east_row, plan->solution.value, scene.gamma));
    ASSERT_GE(plan->solution.policy[s], 0);
    const double vx = m.actions[m.row_action[plan->solution.policy[s]]][0];
    EXPECT_GE(vx, 0.0) << "state " << s << " at x = " << x << " moves away from the goal";
    eastward += vx > 0.7;
    ++checked;
    // The value is gamma^(steps to the goal): within a step of the true optimum, with rare
    // exceptions at the jumps, and never two steps off.
    const double steps = std::log(plan->solution.value[s]) / std::log(scene.gamma);
    off_by_more += std::abs(steps - optimal_steps(x)) > 1.0;
    worst_steps = std::max(worst_steps, std::abs(steps - optimal_steps(x)));
  }
  EXPECT_GT(checked, 1700);
  EXPECT_GE(eastward, 0.97 * checked);
  EXPECT_LT(worst_gap, 1 - scene.gamma) << "east is worse than the best action by over a step";
  EXPECT_LE(off_by_more, 0.005 * checked);
  EXPECT_LT(worst_steps, 2.0);

  EvalOptions eo;
  eo.trials = 200;
  eo.seed = 9;
  eo.threads = 2;
  const Evaluation e = evaluate(scene, engine, [&] { return make_executor(scene, engine, *plan); }, eo, nullptr);
  EXPECT_EQ(e.successes, e.trials);
  // Starts at x in [0.05, 0.15]: 8 or 9 steps straight east, 8.5 on average; the nearest-state
  // policy is within a step of that.
  EXPECT_GE(e.mean_steps, 8.5 - 0.2);
  EXPECT_LE(e.mean_steps, 8.5 + 1.0);
}

TEST(PointRobot, CompositeMdpRunsOnTheSameSeam) {
  const Scene scene = strip_scene(0.1);
  const RoomEngine engine(unit_room());
  PlanOptions po = options(400);
  po.composite.decimate_radius = 0.03;  // the room's contact band is small: keep the cloud dense
  po.composite.refine_rounds = 1;
  po.composite.refine_trials = 50;
  const auto plan = plan_composite(scene, engine, po);
  ASSERT_TRUE(plan->mdp.check().empty());
  // Contact-likely states: near a wall (the cloud's depth), or explicit goal states.
  const auto checker = engine.make_checker();
  const double depth = po.composite.depth;
  for (std::size_t s = 0; s < plan->mdp.num_states(); ++s) {
    if (plan->mdp.is_goal(s) || s >= po.samples) continue;
    EXPECT_LE(checker->clearance(plan->mdp.states[s]), (1 + depth * 0.1) * scene.physics.dt + 1e-9) << s;
  }
  EXPECT_GT(plan->mdp.option_target.size(), 0u) << "surface points fly through free space";
  EvalOptions eo;
  eo.trials = 200;
  eo.seed = 9;
  eo.threads = 2;
  const Evaluation e = evaluate(scene, engine, [&] { return make_executor(scene, engine, *plan); }, eo, nullptr);
  EXPECT_GE(e.success_rate, 0.95);
  EXPECT_LT(e.mean_steps, 8.5 + 3);
}

TEST(PointRobot, BuildIsTheSameForAnyThreadCount) {
  const Scene scene = strip_scene(0.1);
  const RoomEngine engine(unit_room());
  const auto one = plan_full(scene, engine, options(300), cmdp_test::threads(1));
  const auto two = plan_full(scene, engine, options(300), cmdp_test::threads(2));
  EXPECT_EQ(transitions_digest(one->mdp), transitions_digest(two->mdp));
  EXPECT_EQ(one->solution.value, two->solution.value);
}
