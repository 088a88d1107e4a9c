// The scale property (issue 31): a scene and its copies scaled by k -- every length, dt and the
// angular weight -- are the same task. cmdp plans in lengths over the scene's scale (the body's
// largest side unless the scene says it), so each copy is planned in the same planner units up to
// rounding, and plans to the same success. The SE3 scenes' copies: tests/slow/scale_3d.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cmdp/engines/engines.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"
#include "scaled_scene.hpp"
#include "test_support.hpp"

using namespace cmdp;

namespace {

const std::string& builtin_text(const std::string& name) {
  for (const BuiltinScene& b : builtin_scenes())
    if (name == b.name) {
      static std::string text;
      return text = b.text;
    }
  throw std::runtime_error("no built-in scene " + name);
}

}  // namespace

TEST(Scale, ACopyScaledByKIsHeldInTheSamePlannerUnits) {
  const Scene original = load_scene("peg_in_hole");
  for (double k : {0.001, 0.02, 50.0}) {
    const Scene copy = parse_scene(cmdp_test::scaled_scene(builtin_text("peg_in_hole"), k), "copy.yaml");
    SCOPED_TRACE("k = " + std::to_string(k));
    EXPECT_NEAR(copy.units.scale, k * original.units.scale, 1e-12 * k);
    EXPECT_NEAR(copy.physics.dt, original.physics.dt, 1e-12);
    const auto& a = original.polygons().obstacles;
    const auto& b = copy.polygons().obstacles;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t v = 0; v < a[i].size(); ++v) {
        EXPECT_NEAR(a[i][v].x, b[i][v].x, 1e-12);
        EXPECT_NEAR(a[i][v].y, b[i][v].y, 1e-12);
      }
    for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(copy.goals[0].axis[axis].lo, original.goals[0].axis[axis].lo, 1e-12);
    // What goes out to a robot is in the copy's units: k times the lengths, k times the speed
    // (dt is k times as long for the same step), the same angles.
    const Pose at = pose_to_scene(copy, Pose{0.1, 2.0, 0.2});
    EXPECT_NEAR(at[0], 0.1 * k, 1e-12 * k);
    EXPECT_NEAR(at[2], 0.2, 1e-15);
    EXPECT_NEAR(copy.units.seconds(copy.physics.dt), 0.1 * k, 1e-12 * k);
  }
}

TEST(Scale, ACopyScaledByKPlansToTheSameSuccess) {
  const RunSettings run = cmdp_test::threads(2);
  const auto success = [&](const Scene& scene) {
    const auto engine = make_engine(scene);
    const auto plan = plan_composite(scene, *engine, cmdp_test::plan_options(600, 0), run);
    return cmdp_test::evaluate_plan(scene, *plan, cmdp_test::trials(100, 0));
  };
  const Evaluation base = success(load_scene("peg_in_hole"));
  ASSERT_GT(base.successes, 80);  // a task worth comparing
  for (double k : {0.001, 0.02, 50.0}) {
    const Evaluation ev = success(parse_scene(cmdp_test::scaled_scene(builtin_text("peg_in_hole"), k), "copy.yaml"));
    std::printf("peg_in_hole scaled by %g: %d of 100 (the original %d)\n", k, ev.successes, base.successes);
    EXPECT_GE((ev.successes / 100.0), base.ci_lo) << "k = " << k << ": " << ev.successes << " of 100, the original " << base.successes;
    EXPECT_LE((ev.successes / 100.0), base.ci_hi) << "k = " << k << ": " << ev.successes << " of 100, the original " << base.successes;
  }
}
