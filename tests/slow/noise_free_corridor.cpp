// The narrow corridor without noise, each way alone: the composite policy against the best
// noise-free paths (a beam search, eval/noise_free_search.hpp), and not jamming on the edge. The
// two plans are built once (shared_plans.hpp) by the fixture test NoiseFreeCorridorPlans.Build.
#include <gtest/gtest.h>

#include "cmdp/engine/sim_pool.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/eval/noise_free_search.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/planner.hpp"
#include "shared_plans.hpp"
#include "test_support.hpp"

using namespace cmdp;

// Builds the plans afresh (ctest runs it first: the fixture of NoiseFreeCorridor.*).
TEST(NoiseFreeCorridorPlans, Build) {
  for (std::size_t goal : {0, 1}) {
    const auto plan = cmdp_test::noise_free_corridor_plan(goal, true);
    EXPECT_TRUE(plan->mdp.check().empty());
    EXPECT_EQ(plan->solution.status, cmdp::SolveStatus::Converged);
    // What the readers get back is what was built.
    const auto again = cmdp_test::noise_free_corridor_plan(goal);
    EXPECT_EQ(cmdp::transitions_digest(again->mdp), cmdp::transitions_digest(plan->mdp));
    EXPECT_EQ(again->solution.value, plan->solution.value);
  }
}

// The corridor without noise, each way alone: the composite policy's steps stay within 2 of the
// best noise-free path (beam search) from the same starts. Measured (seed 1, these 6 starts): angled
// 26.8 against 26.7, blunt 28.8 against 28.0. With nearest-state outcomes (assign_k = 1) the angled
// policy already fails trial 0 here, and took 30.0 / 33.5 steps (angled / blunt, 100 trials).
TEST(NoiseFreeCorridor, PolicyIsNearTheBestNoiseFreePaths) {
  const std::size_t starts = 6;
  for (std::size_t g : {0, 1}) {
    const Scene only = cmdp_test::noise_free_corridor(g);
    const Region& goal = only.goals[0];
    const auto plan = cmdp_test::noise_free_corridor_plan(g);
    const Evaluation ev = cmdp_test::evaluate_plan(only, *plan, cmdp_test::trials(starts, 1));
    SimPool sims(*cmdp::make_engine(only), 2);
    std::vector<int> best(starts);
    parallel_for(starts, 2, [&](std::size_t t, int w) {
      best[t] = noise_free_shortest_path(only, sims[w], start_pose(only, sims[w], 1, t), plan->mdp.actions).steps;
    }, 1);
    double best_sum = 0.0, policy_sum = 0.0;
    for (std::size_t t = 0; t < starts; ++t) {
      ASSERT_GT(best[t], 0) << goal.name << " start " << t;
      ASSERT_TRUE(ev.results[t].success) << goal.name << " trial " << t;
      best_sum += best[t];
      policy_sum += ev.results[t].steps;
    }
    EXPECT_LE(policy_sum / starts, best_sum / starts + 2.0) << goal.name << ": policy " << policy_sum / starts
                                                            << ", best path " << best_sum / starts;
  }
}

// Without noise the nearest-state policy must not wedge or cycle on the corridor's edge (the
// executor's loop and jam breakers, and refinement): the blunt way, the harder one. Measured 100 of
// 100; with the cycle and jam breakers switched off, 80 of 100 (both with nearest-state outcomes,
// assign_k = 1, before k-nearest assignment became the default).
TEST(NoiseFreeCorridor, BluntFirstDoesNotJam) {
  const Scene scene = cmdp_test::noise_free_corridor(1);
  ASSERT_EQ(scene.goals[0].name, "blunt_first");
  const auto plan = cmdp_test::noise_free_corridor_plan(1);
  const Evaluation ev = cmdp_test::evaluate_plan(scene, *plan, cmdp_test::trials(100, 0));
  EXPECT_GE(ev.success_rate, 0.95);
}
