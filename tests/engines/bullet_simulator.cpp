// The SE3 engine (Bullet, engines/bullet.hpp) as the SE2 engine is tested: stick inside the friction
// cone, slide outside it at Coulomb's speed, no penetration beyond a stated bound, coercion, the
// analytic free-space step against the engine, a call independent of the calls before it (bit
// identity across calls, simulators and threads: the engine-generic suite, tests/engines).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "cmdp/engines/box2d.hpp"
#include "cmdp/engines/bullet.hpp"
#include "cmdp/engine/world.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/space/se3.hpp"

using namespace cmdp;
using namespace cmdp::se3;

namespace {

constexpr double kPi = 3.14159265358979323846;

Solid box(double hx, double hy, double hz, Vec3 c = {}) {
  Solid s;
  for (int k = 0; k < 8; ++k)
    s.push_back({c.x + (k & 1 ? hx : -hx), c.y + (k & 2 ? hy : -hy), c.z + (k & 4 ? hz : -hz)});
  return s;
}

// A cube of side 0.2 grasped at its top face's centre, above a plane whose top is z = 0.
Scene plane_scene(double mu = 0.5) {
  Scene s;
  s.name = "plane";
  s.space = std::make_shared<Se3Space>(0.2);
  s.parts = SolidParts{{box(0.1, 0.1, 0.1, {0, 0, -0.1})}, {box(5, 5, 0.5, {0, 0, -0.5})}};
  s.physics = {mu, 0.1, 10};
  return s;
}

Pose resting() { return {0, 0, 0.2}; }  // the pivot 0.2 above the plane: the cube touches it

Twist pressing(double phi_deg) {
  const double phi = phi_deg * kPi / 180;
  return {std::sin(phi), 0, -std::cos(phi)};
}

}  // namespace

TEST(BulletSimulator, SticksInsideTheFrictionConeAndSlidesOutsideIt) {
  const auto engine = make_bullet_engine(plane_scene());
  const auto sim = engine->make_simulator();
  for (double phi : {0.0, 10.0, 20.0, 25.0}) {  // inside: atan 0.5 = 26.6 degrees
    Pose p = resting();
    for (int k = 0; k < 3; ++k) p = sim->propagate(p, pressing(phi), {}, 0.1);
    EXPECT_NEAR(p[kX], 0.0, 1e-6) << phi;
  }
  for (double phi : {35.0, 45.0, 60.0, 80.0}) {
    Pose p = resting();
    p = sim->propagate(p, pressing(phi), {}, 0.1);
    const Pose q = sim->propagate(p, pressing(phi), {}, 0.1);
    const double r = phi * kPi / 180, coulomb = std::sin(r) - 0.5 * std::cos(r);
    EXPECT_NEAR((q[kX] - p[kX]) / 0.1, coulomb, 0.002) << phi;  // measured: within 5e-5 (docs/engines-3d.md)
    EXPECT_NEAR(q[kY], 0.0, 1e-6);
  }
}

TEST(BulletSimulator, PressingDoesNotPenetrateBeyondTheBound) {
  const auto engine = make_bullet_engine(plane_scene());
  const auto sim = engine->make_simulator();
  for (double phi : {0.0, 30.0, 60.0}) {
    Pose p = resting();
    for (int k = 0; k < 10; ++k) {
      p = sim->propagate(p, pressing(phi), {}, 0.1);
      EXPECT_GT(sim->clearance(p), -0.003) << phi;  // the bound: 0.001 of penetration plus both skins
    }
    // The cube stays level: pressing on a face turns nothing.
    EXPECT_LT(std::sqrt(p[kRx] * p[kRx] + p[kRy] * p[kRy] + p[kRz] * p[kRz]), 0.05) << phi;
  }
}

TEST(BulletSimulator, ClearanceAndValidityAgreeWithTheGeometry) {
  const auto engine = make_bullet_engine(plane_scene());
  const auto checker = engine->make_checker();
  EXPECT_NEAR(checker->clearance({0, 0, 0.7}), 0.5 - 0.002, 1e-6);  // 0.5 of gap less both skins
  EXPECT_TRUE(checker->is_valid({0, 0, 0.7}));
  EXPECT_NEAR(checker->clearance({0, 0, 0.15}), -0.05 - 0.002, 1e-4);  // 0.05 into the plane
  EXPECT_FALSE(checker->is_valid({0, 0, 0.15}));
  // Tilted by 45 degrees about x: the lowest edge is 0.1 sqrt(2) below the centre.
  const Pose tilted{0, 0, 0.5, kPi / 4, 0, 0};
  const double centre_z = 0.5 - 0.1 * std::cos(kPi / 4);  // the centre is 0.1 below the pivot, turned
  EXPECT_NEAR(checker->clearance(tilted), centre_z - 0.1 * std::sqrt(2.0) - 0.002, 1e-5);
}

TEST(BulletSimulator, CoercionPushesAPenetratingPoseOut) {
  const auto engine = make_bullet_engine(plane_scene());
  const auto sim = engine->make_simulator();
  const CoerceResult r = sim->coerce({0.3, 0.2, 0.18, 0, 0, 0.3}, 50);
  EXPECT_TRUE(r.ok);
  EXPECT_GT(r.iterations, 0);
  EXPECT_TRUE(sim->is_valid(r.pose));
  EXPECT_NEAR(r.pose[kX], 0.3, 0.02);
  const CoerceResult already = sim->coerce({0, 0, 1.0}, 50);
  EXPECT_TRUE(already.ok);
  EXPECT_EQ(already.iterations, 0);
}

TEST(BulletSimulator, TheAnalyticFreeStepIsTheEnginesFreeMotion) {
  const Scene scene = plane_scene();
  BulletDef engine_only;
  engine_only.analytic_free_space = false;
  const auto analytic = make_bullet_engine(scene)->make_simulator();
  const auto engine = make_bullet_engine(scene, engine_only)->make_simulator();
  const Pose p{0.1, -0.2, 1.5, 0.2, -0.1, 0.3};
  for (const Twist& u : {Twist{1, 0, 0}, Twist{0.3, -0.4, 0.5, 0.4, 0.2, -0.3}, Twist{0, 0, 0, 0, 0, 1}}) {
    const Pose a = analytic->propagate(p, u, {}, 0.1), b = engine->propagate(p, u, {}, 0.1);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(a[i], b[i], 1e-3) << i;  // the engine's substeps: O(h^2)
  }
  EXPECT_EQ(analytic->stats().engine_calls, 0u);
  EXPECT_EQ(engine->stats().engine_calls, 3u);
}

TEST(BulletSimulator, ACallDoesNotDependOnTheCallsBeforeIt) {
  // The plate-with-a-hole scene's many obstacles: the broadphase's pairs, whose order the solver
  // follows, must not remember earlier calls.
  Scene s = plane_scene();
  s.solids().obstacles = {box(1, 2, 0.5, {1.277, 0, -0.5}), box(1, 2, 0.5, {-1.277, 0, -0.5}),
                       box(0.277, 0.8, 0.5, {0, 1.077, -0.5}), box(0.277, 0.8, 0.5, {0, -1.077, -0.5})};
  s.solids().body = {box(0.25, 0.25, 0.5, {0, 0, -0.5})};
  const auto engine = make_bullet_engine(s);
  const Pose at_edge{0.2, 0.03, 0.02, 0.02, -0.03, 0.01};
  const Twist u{-0.5, 0.1, -0.8, 0.2, 0.1, 0.0};
  const auto fresh = engine->make_simulator();
  const Pose expected = fresh->propagate(at_edge, u, {}, 0.1);
  const auto busy = engine->make_simulator();
  for (int k = 0; k < 30; ++k)  // other calls first, in contact at other places
    busy->propagate({0.3 - 0.02 * k, -0.1 + 0.01 * k, 0.01, 0.01 * k, 0.0, -0.02}, {0.3, -0.2, -0.9, 0, 0.1, 0.2}, {}, 0.1);
  const Pose got = busy->propagate(at_edge, u, {}, 0.1);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(got[i], expected[i]) << i;
}

TEST(BulletSimulator, RefusesWhatItCannotSimulate) {
  Scene se2;
  EXPECT_THROW(make_bullet_engine(se2), std::invalid_argument);
  EXPECT_THROW(make_box2d_engine(plane_scene()), std::invalid_argument);  // nor Box2D an SE3 scene
  const auto sim = make_bullet_engine(plane_scene())->make_simulator();
  EXPECT_THROW(sim->propagate({0, 0, std::nan("")}, {1, 0, 0}, {}, 0.1), std::invalid_argument);
  EXPECT_THROW(make_bullet_engine(plane_scene(), EngineInfo{"box2d", {}}, "f.h5"), InputError);
  const EngineInfo info = make_bullet_engine(plane_scene())->info();
  EXPECT_EQ(info.name, "bullet");
  EXPECT_NO_THROW(make_bullet_engine(plane_scene(), info, "f.h5"));
}

// The scene's own collision test (GJK on the solids, no skin) against Bullet's clearance on the
// built-in SE3 scenes, at poses around the hole's mouth: they agree wherever the engine's answer is
// clear of its skins (0.001 per shape) and its penetration tolerance.
TEST(BulletSimulator, SceneCollisionTestAgreesWithTheEngine) {
  for (const char* name : {"peg_in_hole_3d", "round_peg_3d"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_scene(name);
    const auto engine = make_bullet_engine(scene);
    const auto checker = engine->make_checker();
    Region around;
    around.dim = 6;
    around.axis[kX] = {-0.15, 0.15};
    around.axis[kY] = {-0.15, 0.15};
    around.axis[kZ] = {0.7, 1.3};
    for (int a = kRx; a <= kRz; ++a) around.axis[a] = {-0.3, 0.3};
    CounterRng rng(11, Stream::Validation);
    int free = 0, colliding = 0;
    for (int i = 0; i < 3000; ++i) {
      const Pose p = scene.space->sample(around, rng);
      const double c = checker->clearance(p);
      if (std::abs(c) < 0.005) continue;
      EXPECT_EQ(collides(scene, p), c < 0) << c << " at " << p[0] << " " << p[1] << " " << p[2] << " " << p[3] << " "
                                           << p[4] << " " << p[5];
      (c < 0 ? colliding : free)++;
    }
    EXPECT_GT(free, 300);
    EXPECT_GT(colliding, 300);
  }
}

// The clearance asks only the (body part, obstacle) pairs whose lower bound could be the least gap:
// the answer is, bit for bit, the least of each obstacle's alone (a one-obstacle scene asks its one
// pair always), at poses from far above the plate to deep in the hole and through its walls.
TEST(BulletSimulator, ClearanceIsTheLeastOfEveryObstaclesGap) {
  for (const char* name : {"peg_in_hole_3d", "round_peg_3d"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_scene(name);
    const auto checker = make_bullet_engine(scene)->make_checker();
    std::vector<std::unique_ptr<GeometryChecker>> alone;
    for (const Solid& o : scene.solids().obstacles) {
      Scene one = scene;
      one.solids().obstacles = {o};
      alone.push_back(make_bullet_engine(one)->make_checker());
    }
    Region around;
    around.dim = 6;
    around.axis[kX] = {-1.0, 1.0};
    around.axis[kY] = {-1.0, 1.0};
    around.axis[kZ] = {-0.2, 2.5};
    for (int a = kRx; a <= kRz; ++a) around.axis[a] = {-0.4, 0.4};
    CounterRng rng(12, Stream::Validation);
    int touching = 0;
    for (int i = 0; i < 1500; ++i) {
      const Pose p = scene.space->sample(around, rng);
      double least = std::numeric_limits<double>::infinity();
      for (const auto& c : alone) least = std::min(least, c->clearance(p));
      ASSERT_EQ(checker->clearance(p), least) << "at " << p[0] << " " << p[1] << " " << p[2];
      touching += least < 0.05;
    }
    EXPECT_GT(touching, 100);  // the near pairs were asked, not only the far ones culled
  }
}

// A robust plan's world on Bullet: the fixture shifted by (dx, dy) is the scene whose solids were
// moved there (to rounding: the body is moved back instead), and another friction is the scene with
// that friction, bit for bit.
TEST(BulletSimulator, AWorldIsTheSceneMovedOrWithItsFriction) {
  const Scene scene = load_scene("peg_in_hole_3d");
  Perturbation moved_by;
  moved_by.shift = {0.03, -0.02};
  const Scene moved = perturbed(scene, moved_by);
  Scene sticky = scene;
  sticky.physics.friction = 1.3;
  const auto sim = make_bullet_engine(scene)->make_simulator();
  const auto moved_sim = make_bullet_engine(moved)->make_simulator();
  const auto sticky_sim = make_bullet_engine(sticky)->make_simulator();
  World shifted;
  shifted.fixture = Pose{0.03, -0.02, 0, 0, 0, 0};
  World rough;
  rough.friction = 1.3;
  // Pressing down and sideways with the tip on the hole's edge, and free above it.
  for (const Pose& p : {Pose{0.06, 0.01, 1.0, 0.1, 0.05, 0.02}, Pose{-0.04, 0.03, 0.99, -0.2, 0.0, 0.0},
                        Pose{0.2, 0.2, 1.8, 0, 0, 0}}) {
    const Twist u{0.5, -0.3, -0.8, 0.1, 0.0, 0.2};
    Pose in_world, in_moved, in_rough, in_sticky;
    {
      const WorldScope w(*sim, shifted);
      in_world = sim->propagate(p, u, Twist{}, 0.1);
      EXPECT_NEAR(sim->clearance(p), moved_sim->clearance(p), 1e-6);
    }
    in_moved = moved_sim->propagate(p, u, Twist{}, 0.1);
    // The solver's 50 iterations are not translation-invariant to rounding: at a pivoting contact
    // the two differ by up to 0.004 (of a 0.1 step); the nominal world's step is farther off.
    const Pose nominal = sim->propagate(p, u, Twist{}, 0.1);
    double apart = 0.0, off = 0.0;
    for (int i = 0; i < 6; ++i) {
      apart = std::max(apart, std::abs(in_world[i] - in_moved[i]));
      off = std::max(off, std::abs(nominal[i] - in_moved[i]));
    }
    EXPECT_LT(apart, 0.01);
    if (p[2] < 1.5) EXPECT_GT(off, 2 * apart);  // in contact the shift matters
    {
      const WorldScope w(*sim, rough);
      in_rough = sim->propagate(p, u, Twist{}, 0.1);
    }
    in_sticky = sticky_sim->propagate(p, u, Twist{}, 0.1);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(in_rough[i], in_sticky[i]) << i;
  }
  World turned;
  turned.fixture = Pose{0, 0, 0, 0, 0, 0.1};
  EXPECT_THROW(sim->set_world(turned), std::invalid_argument);
}
