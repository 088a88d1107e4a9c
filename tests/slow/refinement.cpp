// Policy-driven refinement at full size (mdp/refinement.hpp): what it is for.
#include <gtest/gtest.h>

#include "cmdp/engines/engines.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/planner.hpp"
#include "test_support.hpp"

using namespace cmdp;

// What refinement is for: a cloud whose policy jams on the hole's edge (seed 104 gives 92% at
// 5000 states, measured over 300 trials) is repaired by the states its own rollouts visit.
TEST(Refinement, LiftsAWeakCloudOnPegInHole) {
  const Scene scene = load_scene("peg_in_hole");
  const auto base = plan_composite(scene, *cmdp::make_engine(scene), cmdp_test::plan_options(5000, 104, 0));
  const auto refined = plan_composite(scene, *cmdp::make_engine(scene), cmdp_test::plan_options(5000, 104, 2));
  const EvalOptions eo = cmdp_test::trials(200, 0);
  const Evaluation b = cmdp_test::evaluate_plan(scene, *base, eo);
  const Evaluation r = cmdp_test::evaluate_plan(scene, *refined, eo);
  EXPECT_GE(r.success_rate, 0.98);
  EXPECT_GT(r.successes, b.successes) << b.success_rate << " -> " << r.success_rate;
  EXPECT_LT(r.mean_steps, b.mean_steps);
}
