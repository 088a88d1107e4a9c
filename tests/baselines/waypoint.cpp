#include "cmdp/baselines/waypoint.hpp"

#include <gtest/gtest.h>

#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "test_support.hpp"

using namespace cmdp;

namespace {

Scene rotated_peg_in_hole() { return load_scene(std::string(CMDP_TEST_DATA_DIR) + "/peg_in_hole_rotated.yaml"); }

}  // namespace

// The paper's tasks: the way out of the goal is straight up, to the tuned waypoint y = 1.05.
TEST(Waypoint, ApproachesThePaperTasksFromAbove) {
  for (const char* name : {"peg_in_hole", "block_opening", "narrow_corridor"}) {
    const Scene scene = load_scene(name);
    const WaypointPlan wp = make_waypoint_plan(scene, *make_engine(scene)->make_checker());
    EXPECT_EQ(wp.approach[0], 0.0) << name;
    EXPECT_EQ(wp.approach[1], 1.0) << name;
    EXPECT_EQ(wp.approach[2], 0.0) << name;
    EXPECT_EQ(wp.waypoint[0], wp.goal[0]) << name;
    EXPECT_GT(wp.waypoint[1], wp.goal[1]) << name;
  }
  const Scene peg = load_scene("peg_in_hole");
  EXPECT_NEAR(make_waypoint_plan(peg, *make_engine(peg)->make_checker()).waypoint[1], 1.05, 1e-9);
}

// peg_in_hole turned by 90 degrees: the hole opens towards -x, so the waypoint lies along -x, as far
// from the goal as upright, and the controller succeeds as often as upright (same seed and trials,
// each rate inside the other's 95% interval). Raising the goal along +y, as the controller did
// before, gave 0 of 500 here.
TEST(Waypoint, WorksForATaskTurnedByNinetyDegrees) {
  const Scene upright = load_scene("peg_in_hole"), turned = rotated_peg_in_hole();
  const WaypointPlan a = make_waypoint_plan(upright, *make_engine(upright)->make_checker());
  const WaypointPlan b = make_waypoint_plan(turned, *make_engine(turned)->make_checker());
  EXPECT_EQ(b.approach[0], -1.0);
  EXPECT_EQ(b.approach[1], 0.0);
  EXPECT_NEAR(b.goal[0] - b.waypoint[0], a.waypoint[1] - a.goal[1], 1e-9) << "the same distance out of the hole";
  const EvalOptions opt = cmdp_test::trials(500, 0);
  const Evaluation up = cmdp_test::waypoint_baseline(upright, opt), side = cmdp_test::waypoint_baseline(turned, opt);
  EXPECT_GT(up.success_rate, 0.3);
  EXPECT_GE(side.success_rate, up.ci_lo) << side.successes << " vs " << up.successes;
  EXPECT_LE(side.success_rate, up.ci_hi) << side.successes << " vs " << up.successes;
  EXPECT_GE(up.success_rate, side.ci_lo);
  EXPECT_LE(up.success_rate, side.ci_hi);
}

// A goal with no straight way out inside the workspace (a sealed pocket) is a scene error.
TEST(Waypoint, RefusesAGoalWithNoWayOut) {
  Scene scene = load_scene("peg_in_hole");
  // Close the hole with a lid just above the peg's top in the goal.
  scene.polygons().obstacles.push_back({{-0.3, 0.81}, {0.3, 0.81}, {0.3, 0.9}, {-0.3, 0.9}});
  const auto engine = make_engine(scene);
  try {
    make_waypoint_plan(scene, *engine->make_checker());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no straight way out of goal region 'inserted'"), std::string::npos) << e.what();
  }
}
