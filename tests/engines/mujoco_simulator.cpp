// The MuJoCo engine beyond the engine-generic suite: the scene's solids become geoms where their
// vertices say (boxes as MuJoCo boxes, other solids as meshes, which MuJoCo re-centres); a robust
// plan's world is tested for every SE3 engine in tests/engines/se3_worlds.cpp.
#include "cmdp/engines/mujoco.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cmdp/engine/world.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/scene.hpp"

using namespace cmdp;

namespace {

std::unique_ptr<Engine> mujoco(const std::string& scene_name) {
  const Scene scene = load_scene(scene_name);
  return make_mujoco_engine(scene, mujoco_def_for(scene));
}

}  // namespace

// Pressed down beside the hole, each built-in peg (1.0 long, grasped at its top) comes to rest on
// the plate's top (z = 0): its pivot at 1.0, level, to within MuJoCo's soft penetration -- the
// square peg a box, the round one a mesh whose vertices MuJoCo moved to their centroid.
TEST(MujocoSimulator, PartsRestOnThePlateWhereTheirVerticesSay) {
  for (const char* name : {"peg_in_hole_3d", "round_peg_3d"}) {
    const auto engine = mujoco(name);
    const auto sim = engine->make_simulator();
    Pose p{0.8, -0.7, 1.3, 0.0, 0.0, 0.0};
    for (int k = 0; k < 8; ++k) p = sim->propagate(p, Twist{0, 0, -1, 0, 0, 0}, Twist{}, 0.1);
    EXPECT_NEAR(p[2], 1.0, 0.006) << name;
    EXPECT_NEAR(p[0], 0.8, 5e-3) << name;  // a mesh pair has few contact points: it drifts a little
    EXPECT_NEAR(p[1], -0.7, 5e-3) << name;
    EXPECT_LT(std::hypot(p[3], p[4]), 0.01) << name << ": pressed flat, it stays level";
    EXPECT_LT(sim->clearance(p), 1e-3) << name << ": touching";
    EXPECT_GT(sim->clearance(p), -0.006) << name;
  }
}

// Over the hole the square peg goes in, and its walls stop it: pushed sideways inside the hole it
// stays within the hole's play (0.025 per side, the walls at 0.277).
TEST(MujocoSimulator, TheHolesWallsHoldThePeg) {
  const auto engine = mujoco("peg_in_hole_3d");
  const auto sim = engine->make_simulator();
  Pose p{0.0, 0.0, 1.2, 0.0, 0.0, 0.0};
  for (int k = 0; k < 10; ++k) p = sim->propagate(p, Twist{0, 0, -1, 0, 0, 0}, Twist{}, 0.1);
  EXPECT_LT(p[2], 0.3) << "straight down it enters the hole";
  for (int k = 0; k < 10; ++k) p = sim->propagate(p, Twist{1, 0, 0, 0, 0, 0}, Twist{}, 0.1);
  EXPECT_GT(p[0], 0.015);
  EXPECT_LT(p[0] + 0.25 * std::cos(p[4]), 0.277 + 0.006) << "the wall at 0.277 stops the peg's side";
}

// What a plan file recorded must be MuJoCo's: another engine's name or an unknown parameter is an
// InputError naming the file.
TEST(MujocoSimulator, RefusesAnotherEnginesRecord) {
  const Scene scene = load_scene("peg_in_hole_3d");
  EXPECT_THROW(make_mujoco_engine(scene, EngineInfo{"bullet", {}}, "plan.h5"), InputError);
  try {
    make_mujoco_engine(scene, EngineInfo{"mujoco", {{"impedance", 2.0}}}, "plan.h5");
    FAIL() << "an impedance of 2 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plan.h5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("impedance"), std::string::npos) << e.what();
  }
}
