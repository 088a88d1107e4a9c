// The fixture of the slow tests that share plans (tests/shared_plans.hpp): builds them afresh.
#include <gtest/gtest.h>

#include "shared_plans.hpp"

TEST(SharedPlans, NoiseFreeCorridor) {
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
