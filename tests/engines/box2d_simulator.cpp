#include "engines/box2d/box2d_simulator.hpp"

#include <box2d/b2_body.h>
#include <box2d/b2_polygon_shape.h>
#include <box2d/b2_timer.h>
#include <box2d/b2_world.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "cmdp/error.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/scene.hpp"

using namespace cmdp;
using namespace cmdp::se2;  // kX, kY, kTheta: these tests are about SE2 scenes

namespace {

// Independent check: overlap depth of two convex polygons by projecting both on every edge normal
// (0 when some axis separates them). Written here, apart from the library's geometry.
double projected_overlap(const Polygon& a, const Polygon& b) {
  double depth = 1e300;
  for (const Polygon* poly : {&a, &b}) {
    const size_t n = poly->size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2 e{(*poly)[(i + 1) % n].x - (*poly)[i].x, (*poly)[(i + 1) % n].y - (*poly)[i].y};
      const double len = std::hypot(e.x, e.y);
      const Vec2 axis{-e.y / len, e.x / len};
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const Vec2& v : a) {
        const double d = v.x * axis.x + v.y * axis.y;
        amin = std::min(amin, d);
        amax = std::max(amax, d);
      }
      for (const Vec2& v : b) {
        const double d = v.x * axis.x + v.y * axis.y;
        bmin = std::min(bmin, d);
        bmax = std::max(bmax, d);
      }
      const double overlap = std::min(amax, bmax) - std::max(amin, bmin);
      if (overlap <= 0) return 0.0;
      depth = std::min(depth, overlap);
    }
  }
  return depth;
}

double worst_overlap(const Scene& s, const Pose& p) {
  double worst = 0.0;
  for (const auto& body : s.polygons().body)
    for (const auto& obstacle : s.polygons().obstacles) worst = std::max(worst, projected_overlap(place(body, p), obstacle));
  return worst;
}

// Exact distance of separated convex polygons: the closest pair involves a vertex of one.
double brute_distance(const Polygon& a, const Polygon& b) {
  auto point_segment = [](const Vec2& p, const Vec2& u, const Vec2& v) {
    const double ex = v.x - u.x, ey = v.y - u.y;
    const double t = std::clamp(((p.x - u.x) * ex + (p.y - u.y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    return std::hypot(p.x - u.x - t * ex, p.y - u.y - t * ey);
  };
  double best = 1e300;
  for (int k = 0; k < 2; ++k) {
    const Polygon& p = k == 0 ? a : b;
    const Polygon& q = k == 0 ? b : a;
    for (const Vec2& v : p)
      for (size_t i = 0; i < q.size(); ++i) best = std::min(best, point_segment(v, q[i], q[(i + 1) % q.size()]));
  }
  return best;
}

Pose random_pose(const Scene& s, CounterRng& rng) {
  return {rng.uniform(s.workspace.axis[kX].lo, s.workspace.axis[kX].hi), rng.uniform(s.workspace.axis[kY].lo, s.workspace.axis[kY].hi),
          rng.uniform(s.workspace.axis[kTheta].lo, s.workspace.axis[kTheta].hi)};
}

Twist random_unit_command(CounterRng& rng) {
  Twist u{rng.normal(), rng.normal(), rng.normal()};
  const double n = u.norm();
  return {u[kX] / n, u[kY] / n, u[kTheta] / n};
}

bool same_bits(const Pose& a, const Pose& b) { return std::memcmp(&a, &b, sizeof(Pose)) == 0; }

// The peg upright, deep in the hole, its left side resting against the hole's left wall (skins
// overlapping by less than Box2D's slop). The wall contact spans the peg's centre of mass, so
// pushing into the wall produces no torque that would tip the peg over the wall's edge.
Pose peg_against_left_wall() { return {-0.2775 + 0.25 + 0.017, 0.2, 0.0}; }

}  // namespace

TEST(Box2DSimulator, FrictionConeSticksInsideAndSlidesOutside) {
  const Scene scene = load_scene("peg_in_hole");
  Box2DSimulator sim(scene);
  const double mu = scene.physics.friction, dt = scene.physics.dt;
  const Pose start = peg_against_left_wall();
  ASSERT_TRUE(sim.in_contact(start));
  ASSERT_TRUE(sim.is_valid(start));
  int sticks = 0, slides = 0;
  for (double deg : {3.0, 10.0, 18.0, 24.0, 30.0, 40.0, 55.0, 70.0, 85.0}) {
    SCOPED_TRACE(deg);
    const double phi = deg * M_PI / 180.0;
    // Into the wall (-x) at angle phi from its normal, tangential part downwards (-y).
    const Pose end = sim.propagate(start, Twist{-std::cos(phi), -std::sin(phi), 0.0}, Twist{}, dt);
    const double speed = (start[kY] - end[kY]) / dt;
    EXPECT_NEAR(end[kX], start[kX], 2e-3) << "the wall stops the normal motion";
    EXPECT_NEAR(end[kTheta], 0.0, 5e-3);
    if (std::tan(phi) < mu) {
      EXPECT_LT(std::abs(speed), 0.01) << "inside the friction cone the peg sticks";
      ++sticks;
    } else {
      const double expected = std::sin(phi) - mu * std::cos(phi);
      EXPECT_NEAR(speed, expected, 0.05 * expected) << "outside the cone it slides at sin(phi) - mu cos(phi)";
      ++slides;
    }
  }
  EXPECT_EQ(sticks, 4);
  EXPECT_EQ(slides, 5);
}

TEST(Box2DSimulator, NoPenetrationUnderRandomNoisyPushes) {
  for (const auto& b : builtin_scenes()) {
    SCOPED_TRACE(b.name);
    const Scene scene = load_scene(b.name);
    if (scene.space->name() != "se2") continue;  // Box2D's scenes (SE3's engine: tests/engines/bullet_simulator.cpp)
    Box2DSimulator sim(scene);
    const auto noise = make_noise_model(scene);
    CounterRng rng(11, Stream::Validation);
    int pushes = 0, touching = 0;
    double worst = 0.0;
    while (pushes < 1500) {
      Pose p = random_pose(scene, rng);
      if (!sim.is_valid(p) || sim.clearance(p) > 0.15) continue;
      const Twist u = random_unit_command(rng);
      for (int k = 0; k < 4; ++k, ++pushes) {  // keep pushing the same way: sustained contact
        p = sim.propagate(p, u, noise->sample(p, u, rng), scene.physics.dt);
        worst = std::max(worst, worst_overlap(scene, p));
        touching += sim.in_contact(p) ? 1 : 0;
      }
    }
    EXPECT_LE(worst, 1e-3);
    EXPECT_GT(touching, pushes / 4) << "the test must exercise contact";
  }
}

TEST(Box2DSimulator, CoercesPenetratingPosesOut) {
  const Scene scene = load_scene("peg_in_hole");
  Box2DSimulator sim(scene);
  CounterRng rng(12, Stream::Validation);
  int tried = 0, coerced = 0;
  while (tried < 300) {
    const Pose p = random_pose(scene, rng);
    const double depth = -sim.signed_distance(p);
    if (depth <= 0.0 || depth > 0.08) continue;  // shallow penetrations only
    ++tried;
    ASSERT_FALSE(sim.is_valid(p));
    const CoerceResult r = sim.coerce(p, 5);
    if (!r.ok) continue;
    ++coerced;
    EXPECT_TRUE(sim.is_valid(r.pose));
    EXPECT_GE(r.iterations, 1);
    EXPECT_TRUE(sim.in_contact(r.pose, 0.01)) << "pushed out onto the surface, not thrown away";
    EXPECT_LT(std::hypot(r.pose[kX] - p[kX], r.pose[kY] - p[kY]), 0.3);
    EXPECT_LT(std::abs(r.pose[kTheta] - p[kTheta]), 0.5);
  }
  EXPECT_GE(coerced, 290) << "shallow penetrations are resolved";
  const Pose free_pose{0.0, 2.0, 0.0};
  const CoerceResult r = sim.coerce(free_pose, 5);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_TRUE(same_bits(r.pose, free_pose)) << "valid poses are left alone";
}

TEST(Box2DSimulator, AnalyticFreeSpaceStepMatchesTheEngine) {
  const Scene scene = load_scene("peg_in_hole");
  Box2DSimulator fast(scene);
  Box2DDef engine_only;
  engine_only.analytic_free_space = false;
  Box2DSimulator slow(scene, engine_only);
  const auto noise = make_noise_model(scene);
  CounterRng rng(13, Stream::Validation);
  int compared = 0;
  while (compared < 500) {
    const Pose p = random_pose(scene, rng);
    const Twist u = random_unit_command(rng);
    const Twist w = noise->sample(p, u, rng);
    if (fast.clearance(p) < fast.sweep(u + w, scene.physics.dt) + 0.01) continue;
    const Pose a = fast.propagate(p, u, w, scene.physics.dt);
    const Pose e = slow.propagate(p, u, w, scene.physics.dt);
    EXPECT_NEAR(a[kX], e[kX], 2e-5);
    EXPECT_NEAR(a[kY], e[kY], 2e-5);
    EXPECT_NEAR(a[kTheta], e[kTheta], 2e-5);
    ++compared;
  }
  EXPECT_EQ(fast.stats().engine_calls, 0u);
  EXPECT_EQ(slow.stats().engine_calls, 500u);
}

// In contact, a step the simulator declares free (no impulse, no correction in any substep) must
// be what the engine computes; and the declaration must not be vacuous: it covers lift-offs and
// slides from states in contact, on every built-in scene.
TEST(Box2DSimulator, SeparatingContactStepMatchesTheEngine) {
  for (const char* name : {"peg_in_hole", "block_opening", "narrow_corridor"}) {
    const Scene scene = load_scene(name);
    Box2DSimulator fast(scene);
    Box2DDef engine_only;
    engine_only.analytic_free_space = false;
    Box2DSimulator slow(scene, engine_only);
    const auto noise = make_noise_model(scene);
    CounterRng rng(21, Stream::Validation);
    int free_in_contact = 0, engine_in_contact = 0, tried = 0;
    while (free_in_contact < 300 && tried < 200000) {
      ++tried;
      // States in contact as the planner has them: random poses coerced out of the obstacles.
      const CoerceResult c = slow.coerce(random_pose(scene, rng), 50);
      if (!c.ok || fast.clearance(c.pose) > 0.0) continue;
      const Twist u = random_unit_command(rng);
      const Twist w = noise->sample(c.pose, u, rng);
      const auto before = fast.stats().engine_calls;
      const Pose a = fast.propagate(c.pose, u, w, scene.physics.dt);
      const Pose e = slow.propagate(c.pose, u, w, scene.physics.dt);
      if (fast.stats().engine_calls != before) {
        ++engine_in_contact;
        continue;
      }
      EXPECT_NEAR(a[kX], e[kX], 2e-5) << name;
      EXPECT_NEAR(a[kY], e[kY], 2e-5) << name;
      EXPECT_NEAR(a[kTheta], e[kTheta], 2e-5) << name;
      ++free_in_contact;
    }
    EXPECT_EQ(free_in_contact, 300) << name;
    EXPECT_GT(engine_in_contact, 100) << name;  // pressing steps still go to the engine
  }
}

TEST(Box2DSimulator, ClearanceAndContactMatchTheGeometry) {
  const Scene scene = load_scene("peg_in_hole");
  Box2DSimulator sim(scene);
  // Peg bottom 0.5 above the surface: the gap between skins is 0.5 - 2 x skin.
  EXPECT_NEAR(sim.clearance(Pose{1.0, 1.5, 0.0}), 0.5 - 2 * box2d_polygon_skin(), 1e-5);
  EXPECT_FALSE(sim.in_contact(Pose{1.0, 1.5, 0.0}));
  EXPECT_TRUE(sim.in_contact(Pose{1.0, 1.5, 0.0}, 0.5));
  // Pressed down onto the surface, it rests touching but valid.
  Pose p{1.0, 1.2, 0.0};
  for (int k = 0; k < 5; ++k) p = sim.propagate(p, Twist{0, -1, 0}, Twist{}, scene.physics.dt);
  EXPECT_TRUE(sim.is_valid(p));
  EXPECT_TRUE(sim.in_contact(p));
  EXPECT_NEAR(p[kY], 1.0 + 2 * box2d_polygon_skin(), 0.01);
  // Signed distance agrees with a brute-force distance for separated poses.
  CounterRng rng(14, Stream::Validation);
  for (int i = 0; i < 300; ++i) {
    const Pose q = random_pose(scene, rng);
    const double d = sim.signed_distance(q);
    if (d <= 0) continue;
    double brute = 1e300;
    for (const auto& o : scene.polygons().obstacles) brute = std::min(brute, brute_distance(place(scene.polygons().body[0], q), o));
    EXPECT_NEAR(d, brute, 1e-5);
  }
}

TEST(Box2DSimulator, ResultsDependOnArgumentsOnly) {
  const Scene scene = load_scene("peg_in_hole");
  const auto noise = make_noise_model(scene);
  // Inputs near the hole, where the engine runs.
  std::vector<Pose> poses;
  std::vector<Twist> twists;
  CounterRng rng(15, Stream::Validation);
  Box2DSimulator probe(scene);
  while (poses.size() < 2000) {
    const Pose p = random_pose(scene, rng);
    if (!probe.is_valid(p) || probe.clearance(p) > 0.2) continue;
    const Twist u = random_unit_command(rng);
    poses.push_back(p);
    twists.push_back(u + noise->sample(p, u, rng));
  }
  auto run = [&](int threads) {
    std::vector<Pose> out(poses.size());
    std::vector<std::unique_ptr<Box2DSimulator>> sims;
    for (int t = 0; t < threads; ++t) sims.push_back(std::make_unique<Box2DSimulator>(scene));
    parallel_for(poses.size(), threads, [&](size_t i, int worker) {
      out[i] = sims[worker]->propagate(poses[i], twists[i], Twist{}, scene.physics.dt);
    });
    return out;
  };
  const auto one = run(1), again = run(1), two = run(2);
  // A fresh simulator, in reverse order: no history carries over between calls.
  Box2DSimulator fresh(scene);
  for (size_t i = poses.size(); i-- > 0;) {
    const Pose r = fresh.propagate(poses[i], twists[i], Twist{}, scene.physics.dt);
    ASSERT_TRUE(same_bits(r, one[i])) << i;
  }
  for (size_t i = 0; i < poses.size(); ++i) {
    ASSERT_TRUE(same_bits(one[i], again[i])) << i;
    ASSERT_TRUE(same_bits(one[i], two[i])) << i;
  }
}

// cmdp's b2Timer (box2d_simulator.cpp) replaces libbox2d's: Box2D's step profile stays zero, so no
// gettimeofday is paid per step. If this fails, the interposition is lost (and plans are slower).
TEST(Box2DSimulator, StepProfilingIsSwitchedOff) {
  b2World world(b2Vec2(0.0f, 0.0f));
  b2BodyDef def;
  def.type = b2_dynamicBody;
  b2Body* body = world.CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(0.5f, 0.5f);
  body->CreateFixture(&box, 1.0f);
  body->SetLinearVelocity(b2Vec2(1.0f, 0.0f));
  for (int i = 0; i < 100; ++i) world.Step(0.01f, 8, 3);
  EXPECT_EQ(world.GetProfile().step, 0.0f);
  EXPECT_EQ(b2Timer().GetMilliseconds(), 0.0f);
  EXPECT_GT(body->GetPosition().x, 0.5f);  // the world did step
}

// A plan file names its engine: the same Box2D definition comes back from it, anything else is a
// located error.
TEST(Box2DEngine, RemadeFromWhatAPlanFileRecords) {
  const Scene scene = load_scene("peg_in_hole");
  Box2DDef def;
  def.analytic_free_space = false;
  def.velocity_iterations = 12;
  const EngineInfo info = make_box2d_engine(scene, def)->info();
  EXPECT_EQ(info.name, "box2d");
  const auto again = make_box2d_engine(scene, info, "plan.h5");
  EXPECT_FALSE(again->analytic_free_space());
  EXPECT_EQ(again->info().parameters, info.parameters);
  EXPECT_THROW(make_box2d_engine(scene, EngineInfo{"bullet", {}}, "plan.h5"), InputError);
  const auto refused = [&](EngineInfo bad, const std::string& why) {
    try {
      make_box2d_engine(scene, bad, "plan.h5");
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "plan.h5");
      EXPECT_NE(e.reason().find(why), std::string::npos) << e.reason();
      return;
    }
    ADD_FAILURE() << "accepted: " << why;
  };
  EngineInfo bad = info;
  bad.parameters[1].second = 0.5;
  refused(bad, "velocity_iterations = 0.5");
  const auto without = [&](const std::string& name) {
    EngineInfo out = info;
    out.parameters.erase(std::remove_if(out.parameters.begin(), out.parameters.end(),
                                        [&](const auto& p) { return p.first == name; }),
                         out.parameters.end());
    return out;
  };
  refused(without("position_iterations"), "position_iterations is missing");  // no silent default
  // Files from before length factors were planned at 1.
  EXPECT_EQ(make_box2d_engine(scene, without("length_factor"), "plan.h5")->info().parameters, info.parameters);
  bad = info;
  bad.parameters.emplace_back("gravity", 1.0);
  refused(bad, "unknown");
}

// A hole with 0.008 of play per side is narrower than Box2D's skins at the parts' size (0.01 per
// shape): the aligned peg stops on its mouth. At the length factor box2d_def_for chooses (0.08 / 0.008)
// the skins are a tenth as thick against the parts, and the peg goes in without penetrating.
TEST(Box2DEngine, ATightHoleIsSimulatedAtAFinerLength) {
  for (const char* name : {"peg_in_hole", "narrow_corridor", "block_opening"})
    EXPECT_EQ(box2d_def_for(load_scene(name)).length_factor, 1.0) << name;
  const Scene tight = load_scene(std::string(CMDP_TEST_DATA_DIR) + "/tight_hole.yaml");
  const Box2DDef fine = box2d_def_for(tight);
  EXPECT_NEAR(fine.length_factor, 10.0, 1e-3);  // the gap measured in floats
  const auto pushed_down = [&](const Box2DDef& def) {
    auto sim = make_box2d_engine(tight, def)->make_simulator();
    Pose p{0.0, 1.1, 0.0};
    for (int i = 0; i < 6; ++i) p = sim->propagate(p, Twist{0.0, -1.0, 0.0}, Twist{}, tight.physics.dt);
    return p;
  };
  EXPECT_GT(pushed_down(Box2DDef{})[kY], 1.0);           // on the mouth
  EXPECT_NEAR(pushed_down(fine)[kY], 0.5, 1e-6);          // 0.5 into the hole, free motion
  Box2DDef engine_only = fine;
  engine_only.analytic_free_space = false;
  EXPECT_NEAR(pushed_down(engine_only)[kY], 0.5, 1e-4);   // the engine agrees
  // Lengths come out in planner units whatever the factor: the true gap, and the skins' share.
  const Box2DSimulator coarse(tight), finer(tight, fine);
  const Pose centred{0.0, 0.5, 0.0};
  EXPECT_NEAR(finer.signed_distance(centred), coarse.signed_distance(centred), 1e-6);
  EXPECT_NEAR(finer.signed_distance(centred), 0.008, 1e-6);
  EXPECT_NEAR(finer.clearance(centred), 0.008 - 0.002, 1e-6);
  // Noisy pushes sideways and down inside the hole: contact, never deeper than a tenth of the play.
  auto sim = make_box2d_engine(tight, fine)->make_simulator();
  double deepest = 0.0;
  int touching = 0;
  for (int trial = 0; trial < 20; ++trial) {
    CounterRng rng(7, Stream::Simulate, static_cast<std::uint64_t>(trial));
    Pose p{0.0, 0.7, 0.0};
    for (int step = 0; step < 10; ++step) {
      const Twist u{rng.uniform() < 0.5 ? -1.0 : 1.0, -0.5, 0.3 * (2.0 * rng.uniform() - 1.0)};
      p = sim->propagate(p, u, Twist{0.1 * rng.normal(), 0.1 * rng.normal(), 0.1 * rng.normal()}, tight.physics.dt);
      deepest = std::min(deepest, finer.signed_distance(p));
      touching += finer.clearance(p) <= 0.0 ? 1 : 0;
    }
  }
  std::printf("tight hole, length factor 10: %d of 200 steps touching, deepest penetration %.2g (play 0.008)\n",
              touching, -deepest);
  EXPECT_GT(touching, 50);
  EXPECT_GT(deepest, -0.0008);
}

// Box2D aborts on values a float cannot hold; the engine refuses them with an exception instead.
TEST(Box2DSimulator, RefusesPosesThatAreNotFinite) {
  const Scene scene = load_scene("peg_in_hole");
  const auto sim = make_box2d_engine(scene)->make_simulator();
  const double nan = std::nan(""), inf = INFINITY;
  EXPECT_THROW(sim->propagate(Pose{0, 2, nan}, Twist{0, -1, 0}, Twist{}, 0.1), std::invalid_argument);
  EXPECT_THROW(sim->propagate(Pose{0, 2, 0}, Twist{inf, 0, 0}, Twist{}, 0.1), std::invalid_argument);
  EXPECT_THROW(sim->coerce(Pose{1e308 * 10, 0, 0}, 3), std::invalid_argument);
  EXPECT_NO_THROW(sim->propagate(Pose{0, 2, 0}, Twist{0, -1, 0}, Twist{}, 0.1));
}
