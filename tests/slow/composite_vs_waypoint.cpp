// The composite MDP at full size on the SE2 scenes (paper V-A to V-C): better than the waypoint
// controller on the same noisy trials, and the corridor entered the paper's way.
#include <gtest/gtest.h>

#include "cmdp/engines/engines.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/planner.hpp"
#include "test_support.hpp"

using namespace cmdp;

TEST(CompositeMdp, EndToEndBeatsTheWaypointControllerOnTheSameTrials) {
  const Scene scene = load_scene("peg_in_hole");
  const auto plan = plan_composite(scene, *cmdp::make_engine(scene), cmdp_test::plan_options(3000, 6));
  const EvalOptions eo = cmdp_test::trials(200, 6);
  const Evaluation composite = cmdp_test::evaluate_plan(scene, *plan, eo);
  const Evaluation base = cmdp_test::waypoint_baseline(scene, eo);
  EXPECT_GE(composite.success_rate, 0.85);
  EXPECT_GT(composite.ci_lo, base.ci_hi) << composite.success_rate << " vs " << base.success_rate;
  EXPECT_GT(composite.searches, 0u);
}

TEST(CompositeMdp, BlockIntoOpeningBeatsTheWaypointController) {
  const Scene scene = load_scene("block_opening");
  const auto plan = plan_composite(scene, *cmdp::make_engine(scene), cmdp_test::plan_options(3000, 7));
  const EvalOptions eo = cmdp_test::trials(150, 7);
  const Evaluation composite = cmdp_test::evaluate_plan(scene, *plan, eo);
  const Evaluation base = cmdp_test::waypoint_baseline(scene, eo);
  EXPECT_GE(composite.success_rate, 0.8);
  EXPECT_GT(composite.ci_lo, base.ci_hi) << composite.success_rate << " vs " << base.success_rate;
}

// The narrow corridor (paper V-B) from its neutral start: the composite policy enters angled side
// first (the paper: always; measured 500 of 500 at seed 0, docs/reproducing-the-paper.md). A seed
// other than the documented one, so that the test is not tuned to it.
TEST(CompositeMdp, NarrowCorridorPrefersTheAngledSide) {
  const Scene scene = load_scene("narrow_corridor");
  ASSERT_EQ(scene.goals.size(), 2u);
  ASSERT_EQ(scene.goals[0].name, "angled_first");
  const auto plan = plan_composite(scene, *cmdp::make_engine(scene), cmdp_test::plan_options(5000, 3));
  const Evaluation ev = cmdp_test::evaluate_plan(scene, *plan, cmdp_test::trials(100, 3));
  EXPECT_GE(ev.success_rate, 0.95);
  EXPECT_GE(ev.goal_counts[0], 0.9 * ev.successes) << "angled " << ev.goal_counts[0] << ", blunt " << ev.goal_counts[1];
}
