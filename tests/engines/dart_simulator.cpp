// The DART engine beyond the engine-generic suite: the scene's boxes become DART's where their
// vertices say (other solids are refused by name), the peg rests on the plate and the hole's walls
// hold it; a robust plan's world is tested for every SE3 engine in tests/engines/se3_worlds.cpp.
#include "cmdp/engines/dart.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cmdp/engine/world.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/scene.hpp"

using namespace cmdp;

namespace {

std::unique_ptr<Engine> dart(const std::string& scene_name) {
  const Scene scene = load_scene(scene_name);
  return make_dart_engine(scene, dart_def_for(scene));
}

}  // namespace

// A scene with a solid that is not an axis-aligned box (the round peg's prism) is refused, naming
// the solid and why.
TEST(DartSimulator, RefusesWhatIsNotABox) {
  try {
    make_dart_engine(load_scene("round_peg_3d"));
    FAIL() << "a prism was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("boxes only"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("solid 'body[0]' of round_peg_3d"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("round_peg_3d.yaml"), std::string::npos) << e.what();
  }
  EXPECT_EQ(make_dart_engine(load_scene("peg_in_hole_3d"))->info().name, "dart");
}

// Pressed down beside the hole, the square peg (1.0 long, grasped at its top) comes to rest on the
// plate's top (z = 0): its pivot at 1.0, level, where it was pressed.
TEST(DartSimulator, ThePegRestsOnThePlateWhereItsVerticesSay) {
  const auto engine = dart("peg_in_hole_3d");
  const auto sim = engine->make_simulator();
  Pose p{0.8, -0.7, 1.3, 0.0, 0.0, 0.0};
  for (int k = 0; k < 8; ++k) p = sim->propagate(p, Twist{0, 0, -1, 0, 0, 0}, Twist{}, 0.1);
  std::printf("rests at (%.5f, %.5f, %.5f), tilt %.2e, clearance %.2e\n", p[0], p[1], p[2], std::hypot(p[3], p[4]),
              sim->clearance(p));
  EXPECT_NEAR(p[2], 1.0, 0.002);
  EXPECT_NEAR(p[0], 0.8, 1e-3);
  EXPECT_NEAR(p[1], -0.7, 1e-3);
  EXPECT_LT(std::hypot(p[3], p[4]), 0.005) << "pressed flat, it stays level";
  EXPECT_LT(sim->clearance(p), 1e-3) << "touching";
  EXPECT_GT(sim->clearance(p), -0.002);
}

// Over the hole the peg goes in, and the walls stop it: pushed sideways inside the hole it stays
// within the hole's play (0.025 per side, the walls at 0.277).
TEST(DartSimulator, TheHolesWallsHoldThePeg) {
  const auto engine = dart("peg_in_hole_3d");
  const auto sim = engine->make_simulator();
  Pose p{0.0, 0.0, 1.2, 0.0, 0.0, 0.0};
  for (int k = 0; k < 10; ++k) p = sim->propagate(p, Twist{0, 0, -1, 0, 0, 0}, Twist{}, 0.1);
  EXPECT_LT(p[2], 0.3) << "straight down it enters the hole";
  for (int k = 0; k < 10; ++k) p = sim->propagate(p, Twist{1, 0, 0, 0, 0, 0}, Twist{}, 0.1);
  std::printf("pushed against the wall to x = %.5f, tilt %.2e\n", p[0], std::hypot(p[3], p[4]));
  EXPECT_GT(p[0], 0.015);
  EXPECT_LT(p[0] + 0.25 * std::cos(p[4]), 0.277 + 0.002) << "the wall at 0.277 stops the peg's side";
  EXPECT_GT(sim->clearance(p), -0.002);
}

// What a plan file recorded must be DART's: another engine's name or an unknown parameter is an
// InputError naming the file.
TEST(DartSimulator, RefusesAnotherEnginesRecord) {
  const Scene scene = load_scene("peg_in_hole_3d");
  EXPECT_THROW(make_dart_engine(scene, EngineInfo{"bullet", {}}, "plan.h5"), InputError);
  try {
    make_dart_engine(scene, EngineInfo{"dart", {{"max_substep_motion", 2.0}}}, "plan.h5");
    FAIL() << "a substep motion of 2 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plan.h5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("max_substep_motion"), std::string::npos) << e.what();
  }
}
