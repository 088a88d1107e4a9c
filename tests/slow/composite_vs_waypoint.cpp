// The composite MDP at full size on the SE2 scenes (paper V-A to V-C): better than the waypoint
// controller on the same noisy trials, and the corridor entered the paper's way.
#include <gtest/gtest.h>

#include <string>

#include "cmdp/engines/engines.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/planner.hpp"
#include "test_support.hpp"

using namespace cmdp;

namespace {

// A composite plan of `samples` states evaluated with the waypoint controller on the same `trials`
// trials (seed `seed` for both): at least `least` success, and better beyond both intervals.
Evaluation beats_the_waypoint_controller(const std::string& name, std::size_t samples, int trials,
                                          std::uint64_t seed, double least) {
  const Scene scene = load_scene(name);
  const auto plan = plan_composite(scene, *cmdp::make_engine(scene), cmdp_test::plan_options(samples, seed));
  const EvalOptions eo = cmdp_test::trials(trials, seed);
  const Evaluation composite = cmdp_test::evaluate_plan(scene, *plan, eo);
  const Evaluation base = cmdp_test::waypoint_baseline(scene, eo);
  EXPECT_GE(composite.success_rate, least) << name;
  EXPECT_GT(composite.ci_lo, base.ci_hi) << name << ": " << composite.success_rate << " vs " << base.success_rate;
  return composite;
}

}  // namespace

TEST(CompositeMdp, EndToEndBeatsTheWaypointControllerOnTheSameTrials) {
  EXPECT_GT(beats_the_waypoint_controller("peg_in_hole", 3000, 200, 6, 0.85).searches, 0u);
}

TEST(CompositeMdp, BlockIntoOpeningBeatsTheWaypointController) {
  beats_the_waypoint_controller("block_opening", 3000, 150, 7, 0.8);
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
