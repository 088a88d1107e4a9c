// SE3 through the whole pipeline (issue 14): the scene format's solids, and a composite plan of
// peg_in_hole_3d on Bullet -- deterministic across threads, written and read back whole.
#include <gtest/gtest.h>

#include <filesystem>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/engine/world.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"

using namespace cmdp;

namespace {
const char* kSolids = R"(name: solids
space: se3
body:
  - prism: {sides: 16, radius: 0.2, z: [-0.8, 0.0]}
  - hull: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]
obstacles:
  - box: {min: [-2, -2, -1], max: [2, 2, -0.9]}
workspace: {x: [-1, 1], y: [-1, 1], z: [0, 2], rx: [-0.5, 0.5], ry: [-0.5, 0.5], rz: [-0.5, 0.5]}
goals:
  low: {x: [-0.2, 0.2], y: [-0.2, 0.2], z: [0.0, 0.3], rx: [-0.1, 0.1], ry: [-0.1, 0.1], rz: [-0.1, 0.1]}
start: {x: [-0.5, 0.5], y: [-0.5, 0.5], z: [1.0, 1.5], rx: [-0.2, 0.2], ry: [-0.2, 0.2], rz: [-0.2, 0.2]}
physics: {friction: 0.5, dt: 0.1}
noise: {model: gaussian, sigma: [0.1, 0.1, 0.1, 0.05, 0.05, 0.05]}
)";
}  // namespace

TEST(Se3Pipeline, SceneFormatReadsSolids) {
  const Scene s = parse_scene(kSolids, "solids.yaml");
  EXPECT_EQ(s.space->name(), "se3");
  ASSERT_EQ(s.solids().body.size(), 2u);
  EXPECT_EQ(s.solids().body[0].size(), 32u);  // 16 sides, two ends
  // No scale said: the body's largest side (0.9 in z: the prism's 0.8 and the hull's 0.1) is the
  // scale, and the scene is held in lengths over it.
  EXPECT_DOUBLE_EQ(s.units.scale, 0.9);
  EXPECT_NEAR(s.solids().body[0][0].x, 0.2 / 0.9, 1e-15);
  EXPECT_EQ(s.solids().obstacles.at(0).size(), 8u);
  EXPECT_TRUE(std::holds_alternative<SolidParts>(s.parts));
  EXPECT_EQ(s.noise.sigma.size(), 6u);
  EXPECT_DOUBLE_EQ(s.noise.sigma[3], 0.05);
  EXPECT_NEAR(s.body_radius(), std::hypot(0.2, 0.8) / 0.9, 1e-12);
  const Scene peg = load_scene("peg_in_hole_3d");
  EXPECT_EQ(peg.solids().obstacles.size(), 5u);
  EXPECT_EQ(peg.space->dim(), 6);
  EXPECT_EQ(make_engine(peg)->info().name, "bullet");
  EXPECT_THROW(make_engine(peg, make_engine(load_scene("peg_in_hole"))->info(), "p.h5"), InputError);
}

// A robust SE3 plan (issue 19's spreads on Bullet: the fixture shifted in x and y, friction, sigma):
// its outcomes' worlds drawn deterministically across threads, and not the nominal plan's. (The
// full MDP: the same world draws as the composite's rows, without the persistence rounds' rollouts,
// which at a test's size take minutes in SE3.)
TEST(Se3Pipeline, RobustPlansDrawTheirWorldsDeterministically) {
  Scene scene = load_scene("peg_in_hole_3d");
  const auto engine = make_engine(scene);
  PlanOptions o = default_options(Method::Full);
  o.samples = 1500;
  o.samples_per_action = 2;
  RunSettings one, two;
  one.threads = 1;
  two.threads = 2;
  const auto nominal = make_plan(scene, *engine, o, Method::Full, one);
  scene.robust = parse_world_spread({"shift_x=-0.03,0.03", "shift_y=-0.03,0.03", "friction=0.2,1.0", "sigma=0.1,0.3"});
  const auto a = make_plan(scene, *engine, o, Method::Full, one);
  const auto b = make_plan(scene, *engine, o, Method::Full, two);
  EXPECT_EQ(a->mdp.check(), "");
  EXPECT_EQ(transitions_digest(a->mdp), transitions_digest(b->mdp));
  EXPECT_NE(transitions_digest(a->mdp), transitions_digest(nominal->mdp));
  scene.robust = parse_world_spread({"rotate=-0.1,0.1"});
  EXPECT_THROW(check_spread(scene, scene.robust, "--robust"), InputError);
}
