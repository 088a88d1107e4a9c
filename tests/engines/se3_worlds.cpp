// A robust plan's world on every SE3 engine (the registry's, on peg_in_hole_3d): a fixture moved by
// (dx, dy) steps the body as the scene would with the body moved back (the engines' shared
// quasi-static call moves the body, so the same numbers reach the engine), a turned fixture is
// refused, and the world's friction decides stick or slide at Coulomb's speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "cmdp/engine/world.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/scene.hpp"

using namespace cmdp;

namespace {

std::vector<std::string> se3_engines() {
  std::vector<std::string> out;
  for (const EngineEntry& e : engine_registry())
    if (std::string(e.space) == "se3") out.push_back(e.name);
  return out;
}

class Se3World : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(Se3World, MovesTheFixtureAndSetsTheFriction) {
  Scene scene = load_scene("peg_in_hole_3d");
  scene.engine = GetParam();
  const auto engine = make_engine(scene);
  const auto plain = engine->make_simulator(), moved = engine->make_simulator();
  World w;
  w.fixture = Pose{0.05, -0.03, 0.0, 0.0, 0.0, 0.0};
  moved->set_world(w);
  const Pose p{0.26, 0.1, 1.005, 0.02, -0.01, 0.0};
  Pose back = p;
  back[0] -= 0.05;
  back[1] += 0.03;
  const Twist u{0.6, 0.0, -0.8, 0.0, 0.0, 0.0};
  const Pose a = moved->propagate(p, u, Twist{}, 0.1), b = plain->propagate(back, u, Twist{}, 0.1);
  EXPECT_EQ(a[0] - 0.05, b[0]);
  EXPECT_EQ(a[1] + 0.03, b[1]);
  for (int i = 2; i < 6; ++i) EXPECT_EQ(a[i], b[i]) << i;
  EXPECT_EQ(moved->clearance(p), plain->clearance(back));

  // On the plate at 36.9 degrees from the normal: friction 0.5 slides at 0.6 - 0.5 x 0.8 = 0.2 of
  // the command, friction 0.1 at 0.6 - 0.1 x 0.8 = 0.52. At mu 0.5 the push is at the peg's tipping
  // limit (friction's moment about the centre of mass, 0.5 mu N, is the base's largest, 0.25 N):
  // measured, DART 0.19996, MuJoCo 0.211, Bullet 0.223 (it tips the peg 0.01 rad a step); at mu 0.1
  // all three within 0.004.
  const double tolerance = GetParam() == "dart" ? 0.002 : 0.03;
  const auto slippery = engine->make_simulator();
  World low;
  low.friction = 0.1;
  slippery->set_world(low);
  Pose rest{0.9, 0.9, 1.1, 0, 0, 0};
  for (int k = 0; k < 4; ++k) rest = plain->propagate(rest, Twist{0, 0, -1, 0, 0, 0}, Twist{}, 0.1);
  const Pose slid = plain->propagate(plain->propagate(rest, u, {}, 0.1), u, {}, 0.1);
  const Pose faster = slippery->propagate(slippery->propagate(rest, u, {}, 0.1), u, {}, 0.1);
  std::printf("%s: slides at %.5f (Coulomb 0.2) and %.5f (0.52)\n", GetParam().c_str(), (slid[0] - rest[0]) / 0.2,
              (faster[0] - rest[0]) / 0.2);
  EXPECT_NEAR((slid[0] - rest[0]) / 0.2, 0.2, tolerance);
  EXPECT_NEAR((faster[0] - rest[0]) / 0.2, 0.52, tolerance);

  World turned;
  turned.fixture = Pose{0.0, 0.0, 0.0, 0.0, 0.0, 0.1};
  EXPECT_THROW(plain->set_world(turned), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Registered, Se3World, ::testing::ValuesIn(se3_engines()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });
