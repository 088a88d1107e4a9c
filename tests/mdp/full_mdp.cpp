// The full MDP pipeline on real scenes: sampling, transitions, determinism, end to end.
#include <gtest/gtest.h>

#include "cmdp/engines/engines.hpp"

#include <cstring>

#include "cmdp/baselines/waypoint.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/mdp/sampler.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/policy/mdp_policy.hpp"
#include "cmdp/error.hpp"
#include "test_support.hpp"

using namespace cmdp;
using namespace cmdp::se2;  // kX, kY, kTheta: these tests are about SE2 scenes

namespace {

PlanOptions small_plan() {
  PlanOptions o;
  o.samples = 1500;
  o.goal_samples = 20;
  o.samples_per_action = 6;
  o.seed = 3;
  return o;
}

}  // namespace

TEST(Sampler, StatesAreValidInTheWorkspaceAndGoalStatesAreTagged) {
  const Scene scene = load_scene("peg_in_hole");
  SimPool sims(*make_engine(scene), 2);
  SamplerOptions opt;
  opt.samples = 2000;
  opt.goal_samples = 30;
  opt.threads = 2;
  const SampledStates s = sample_uniform(scene, opt, sims, nullptr);
  ASSERT_EQ(s.states.size(), 2030u);
  int touching = 0, goals = 0;
  for (std::size_t i = 0; i < s.states.size(); ++i) {
    const Pose& p = s.states[i];
    EXPECT_TRUE(sims[0].is_valid(p));
    EXPECT_TRUE(scene.workspace.contains(p));
    EXPECT_EQ(s.goal[i], scene.goal_index(p));
    touching += sims[0].in_contact(p, 0.001) ? 1 : 0;
    goals += s.goal[i] >= 0 ? 1 : 0;
  }
  EXPECT_GE(goals, 30);
  // Coerced samples rest on the contact manifold: far more than uniform sampling would put there.
  EXPECT_GT(touching, 200);
  EXPECT_GT(s.candidates, 2000u);
}

TEST(FullMdp, RowsAreDistributionsAndFreeSpaceMovesLikeTheCommand) {
  const Scene scene = load_scene("peg_in_hole");
  const auto plan = plan_full(scene, *cmdp::make_engine(scene), small_plan(), cmdp_test::threads(2));
  const Mdp& m = plan->mdp;
  EXPECT_EQ(m.check(), "");
  EXPECT_EQ(m.actions.size(), 26u);
  for (std::size_t s = 0; s < m.num_states(); ++s)
    EXPECT_EQ(m.state_rows[s + 1] - m.state_rows[s], m.is_goal(s) ? 0u : 26u);
  EXPECT_GT(plan->stats.engine_calls, 0u);
  EXPECT_LT(plan->stats.engine_calls, plan->stats.calls);
  // A state high in free space: the expected outcome of each action is about s + u dt (within
  // the spacing of the states, since outcomes snap to their nearest state).
  std::size_t high = 0;
  for (std::size_t s = 0; s < m.num_states(); ++s)
    if (m.states[s][kY] > 2.0 && std::abs(m.states[s][kX]) < 1.0 && std::abs(m.states[s][kTheta]) < 0.3) high = s;
  for (std::uint64_t r = m.state_rows[high]; r < m.state_rows[high + 1]; ++r) {
    Pose mean{};
    for (std::uint64_t k = m.row_outcomes[r]; k < m.row_outcomes[r + 1]; ++k) {
      mean[kX] += m.prob[k] * m.states[m.next[k]][kX];
      mean[kY] += m.prob[k] * m.states[m.next[k]][kY];
    }
    const Twist& u = m.actions[m.row_action[r]];
    EXPECT_NEAR(mean[kX], m.states[high][kX] + u[kX] * scene.physics.dt, 0.2);
    EXPECT_NEAR(mean[kY], m.states[high][kY] + u[kY] * scene.physics.dt, 0.2);
  }
  EXPECT_EQ(plan->solution.status, SolveStatus::Converged);
}

TEST(FullMdp, IdenticalForOneAndTwoThreads) {
  const Scene scene = load_scene("peg_in_hole");
  const auto a = plan_full(scene, *cmdp::make_engine(scene), small_plan(), cmdp_test::threads(1));
  const auto b = plan_full(scene, *cmdp::make_engine(scene), small_plan(), cmdp_test::threads(2));
  auto same = [](const auto& x, const auto& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0;
  };
  EXPECT_TRUE(same(a->mdp.states, b->mdp.states));
  EXPECT_TRUE(same(a->mdp.state_rows, b->mdp.state_rows));
  EXPECT_TRUE(same(a->mdp.row_outcomes, b->mdp.row_outcomes));
  EXPECT_TRUE(same(a->mdp.next, b->mdp.next));
  EXPECT_TRUE(same(a->mdp.prob, b->mdp.prob));
  EXPECT_TRUE(same(a->solution.value, b->solution.value));
  EXPECT_TRUE(same(a->solution.policy, b->solution.policy));
  EXPECT_EQ(a->stats.calls, b->stats.calls);
  EXPECT_EQ(a->stats.engine_calls, b->stats.engine_calls);
}

TEST(Evaluation, WilsonIntervalAndDeterministicTrials) {
  double lo, hi;
  wilson95(50, 100, lo, hi);
  EXPECT_NEAR(lo, 0.4038, 1e-3);
  EXPECT_NEAR(hi, 0.5962, 1e-3);
  wilson95(0, 20, lo, hi);
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 0.1611, 1e-3);
  for (int n : {300, 500, 1000}) {  // the bounds at 0 and n are exact, not a rounding residue
    wilson95(0, n, lo, hi);
    EXPECT_EQ(lo, 0.0) << n;
    wilson95(n, n, lo, hi);
    EXPECT_EQ(hi, 1.0) << n;
  }

  const Scene scene = load_scene("peg_in_hole");
  const auto engine = make_engine(scene);
  const WaypointPlan wp = make_waypoint_plan(scene, *engine->make_checker());
  EvalOptions eo;
  eo.trials = 40;
  eo.seed = 9;
  auto run = [&](int threads) {
    eo.threads = threads;
    return evaluate(scene, *engine, [&] { return std::make_unique<WaypointController>(wp); }, eo, nullptr);
  };
  const Evaluation one = run(1), two = run(2);
  for (int t = 0; t < eo.trials; ++t) {
    EXPECT_EQ(one.results[t].success, two.results[t].success);
    EXPECT_EQ(one.results[t].steps, two.results[t].steps);
  }
  EXPECT_GT(one.successes, 0);
}

TEST(FullMdp, EndToEndBeatsTheWaypointControllerOnTheSameTrials) {
  const Scene scene = load_scene("peg_in_hole");
  const auto engine = make_engine(scene);
  const auto plan = plan_full(scene, *engine, cmdp_test::plan_options(8000, 5));
  const EvalOptions eo = cmdp_test::trials(200, 5);
  const Evaluation mdp = evaluate(
      scene, *engine, [&] { return std::make_unique<MdpPolicy>(plan->mdp, plan->solution, *plan->tree); }, eo, nullptr);
  const Evaluation base = cmdp_test::waypoint_baseline(scene, eo);
  EXPECT_GE(mdp.success_rate, 0.85);
  EXPECT_GT(mdp.ci_lo, base.ci_hi) << "the MDP policy " << mdp.success_rate << " vs waypoint " << base.success_rate;
}

// A request that could not fit this machine is refused before any work, not killed by the kernel.
TEST(FullMdp, PlansTooLargeForMemoryAreRefusedUpFront) {
  const Scene scene = load_scene("peg_in_hole");
  PlanOptions po = default_options(Method::Full);
  po.samples = 100000000;  // the registry's largest: about 800 GB of transitions
  EXPECT_THROW(check_memory(scene, po, Method::Full), InputError);
  EXPECT_THROW(plan_full(scene, *make_engine(scene), po), InputError);
  EXPECT_NO_THROW(check_memory(scene, default_options(Method::Full), Method::Full));
  EXPECT_NO_THROW(check_memory(scene, default_options(Method::Composite), Method::Composite));
}
