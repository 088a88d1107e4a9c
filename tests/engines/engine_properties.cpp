// The engine-generic physics suite: every engine in the registry (engines/engines.hpp) is held to
// the contact model's properties on a bench of its space -- a body above and on a floor -- so that a
// new engine meets these tests by being registered. What each property tolerates is the engine's
// own measured fidelity (EngineEntry::fidelity); each test prints what it measured.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/scene.hpp"

using namespace cmdp;

namespace {

// A body resting on a floor, in the engine's space: a scene, a pose above the floor, and the pose
// and twist components normal to the floor (up) and along it. One per space; a new space adds one.
struct Bench {
  const char* yaml;
  Pose above;     // 0.1 above the floor, level
  int up, along;  // components of the pose and of the twist
};

// SE2: a 0.4 x 0.2 box grasped at its centre over a floor whose top is y = 0.
constexpr const char* kPlanarBench = R"(
name: floor_se2
scale: 1   # the poses below are in these lengths (planner units)
body: [[[-0.2, -0.1], [0.2, -0.1], [0.2, 0.1], [-0.2, 0.1]]]
obstacles: [[[-5, -1], [5, -1], [5, 0], [-5, 0]]]
workspace: {x: [-3, 3], y: [-0.5, 3], theta: [-1, 1]}
goals: {g: {x: [1, 1.5], y: [1, 1.5], theta: [-0.1, 0.1]}}
start: {x: [-1, 1], y: [1, 2], theta: [-0.1, 0.1]}
physics: {friction: 0.5, dt: 0.1, substeps: 10}
)";

// SE3: a cube of side 0.2 grasped at its top face's centre over a floor whose top is z = 0.
constexpr const char* kSolidBench = R"(
name: floor_se3
space: se3
scale: 1
body: [{box: {min: [-0.1, -0.1, -0.2], max: [0.1, 0.1, 0.0]}}]
obstacles: [{box: {min: [-5, -5, -1], max: [5, 5, 0]}}]
workspace: {x: [-3, 3], y: [-3, 3], z: [-0.5, 3], rx: [-1, 1], ry: [-1, 1], rz: [-1, 1]}
goals: {g: {x: [1, 1.5], y: [1, 1.5], z: [1, 1.5], rx: [-0.1, 0.1], ry: [-0.1, 0.1], rz: [-0.1, 0.1]}}
start: {x: [-1, 1], y: [-1, 1], z: [1, 2], rx: [-0.1, 0.1], ry: [-0.1, 0.1], rz: [-0.1, 0.1]}
physics: {friction: 0.5, dt: 0.1, substeps: 10}
)";

Bench bench_for(const std::string& space) {
  if (space == "se2") return {kPlanarBench, {0.0, 0.2, 0.0}, 1, 0};
  if (space == "se3") return {kSolidBench, {0.0, 0.0, 0.3}, 2, 0};
  ADD_FAILURE() << "no bench for the " << space << " space: add one to tests/engines/engine_properties.cpp";
  return {kPlanarBench, {}, 0, 0};
}

class EngineProperties : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    entry_ = find_engine(GetParam());
    ASSERT_NE(entry_, nullptr);
    bench_ = bench_for(entry_->space);
    scene_ = parse_scene(bench_.yaml, std::string("bench for ") + entry_->name);
    scene_.engine = entry_->name;
    engine_ = make_engine(scene_);
  }

  EngineOptions engine_only() const {
    EngineOptions o;
    o.name = entry_->name;
    o.analytic_free_space = false;
    return o;
  }

  // A twist pressing on the floor at `deg` degrees from its normal, its tangential part along +along.
  Twist pressing(double deg) const {
    Twist u;
    u[bench_.up] = -std::cos(deg * M_PI / 180.0);
    u[bench_.along] = std::sin(deg * M_PI / 180.0);
    return u;
  }

  // The body brought down onto the floor by pressing straight down (three steps: 0.3 of travel).
  Pose resting(Simulator& sim) const {
    Pose p = bench_.above;
    for (int k = 0; k < 3; ++k) p = sim.propagate(p, pressing(0.0), {}, scene_.physics.dt);
    return p;
  }

  const EngineEntry* entry_ = nullptr;
  Bench bench_{};
  Scene scene_;
  std::unique_ptr<Engine> engine_;
};

std::vector<std::string> registered_engines() {
  std::vector<std::string> out;
  for (const EngineEntry& e : engine_registry()) out.push_back(e.name);
  return out;
}

}  // namespace

TEST_P(EngineProperties, FreeFlightIsTheSpacesOwnMotion) {
  // Far from the floor a step is the space's integration of command plus noise, in the engine's
  // substeps as in the analytic path (which never calls the engine).
  const auto stepped = make_engine(scene_, engine_only())->make_simulator();
  const auto analytic = engine_->make_simulator();
  const StateSpace& space = *scene_.space;
  CounterRng rng(3, Stream::Validation);
  double worst = 0.0;
  for (int k = 0; k < 20; ++k) {
    Pose p = bench_.above;
    p[bench_.up] = 1.5;
    const Twist u = random_direction(space, rng, 1.0), w = random_direction(space, rng, 0.2);
    Twist v = u;
    for (int i = 0; i < space.twist_dim(); ++i) v[i] += w[i];
    const Pose expected = space.integrate(p, v, scene_.physics.dt);
    const Pose a = analytic->propagate(p, u, w, scene_.physics.dt), b = stepped->propagate(p, u, w, scene_.physics.dt);
    worst = std::max(worst, space.distance(b, expected));
    EXPECT_LT(space.distance(a, expected), 1e-9) << "the analytic step is the space's integration";
  }
  std::printf("%s: free flight, engine step against the space's integration: worst %.2e\n", entry_->name, worst);
  EXPECT_LT(worst, 1e-3);
  EXPECT_EQ(analytic->stats().engine_calls, 0u);
  EXPECT_EQ(stepped->stats().engine_calls, 20u);
}

TEST_P(EngineProperties, SticksInsideTheFrictionConeAndSlidesAtCoulombsSpeedOutside) {
  const auto sim = engine_->make_simulator();
  const double mu = scene_.physics.friction, dt = scene_.physics.dt;
  const Pose rest = resting(*sim);
  ASSERT_TRUE(sim->in_contact(rest, 0.005)) << "pressing down brings the body onto the floor";
  double creep = 0.0, slide = 0.0;
  int sticks = 0, slides = 0;
  for (double deg : {0.0, 10.0, 20.0, 25.0, 35.0, 45.0, 60.0, 80.0}) {  // the cone: atan 0.5 = 26.6 degrees
    const Pose p = sim->propagate(rest, pressing(deg), {}, dt);  // contact established at this angle
    const Pose q = sim->propagate(p, pressing(deg), {}, dt);
    const double speed = (q[bench_.along] - p[bench_.along]) / dt;
    const double r = deg * M_PI / 180.0;
    if (std::tan(r) < mu) {
      creep = std::max(creep, std::abs(speed));
      ++sticks;
    } else {
      slide = std::max(slide, std::abs(speed - (std::sin(r) - mu * std::cos(r))));
      ++slides;
    }
    EXPECT_LT(std::abs(q[bench_.up] - p[bench_.up]), 5e-3) << deg << ": the floor stops the normal motion";
  }
  std::printf("%s: creep inside the cone %.2e, slide speed error outside %.2e (per unit command)\n", entry_->name,
              creep, slide);
  EXPECT_EQ(sticks, 4);
  EXPECT_EQ(slides, 4);
  EXPECT_LE(creep, entry_->fidelity.creep);
  EXPECT_LE(slide, entry_->fidelity.slide_error);
}

TEST_P(EngineProperties, PressingStaysWithinThePenetrationBound) {
  const auto sim = engine_->make_simulator();
  double worst = 0.0;
  for (double deg : {0.0, 30.0, 60.0}) {
    Pose p = bench_.above;
    for (int k = 0; k < 10; ++k) {
      p = sim->propagate(p, pressing(deg), {}, scene_.physics.dt);
      worst = std::min(worst, sim->clearance(p));
    }
    EXPECT_TRUE(sim->in_contact(p, 0.005)) << deg;
  }
  std::printf("%s: deepest clearance while pressing %.2e\n", entry_->name, worst);
  EXPECT_GE(worst, -entry_->fidelity.penetration);
}

TEST_P(EngineProperties, ValidityAndClearanceAgreeWithTheScenesGeometry) {
  // The engine's validity is the scene's own collision test of the true shapes; its clearance is
  // positive well clear of the floor and negative well inside it.
  const auto checker = engine_->make_checker();
  const StateSpace& space = *scene_.space;
  CounterRng rng(4, Stream::Validation);
  int checked = 0, colliding = 0;
  for (int k = 0; k < 2000; ++k) {
    Pose p = space.sample(scene_.workspace, rng);
    p[bench_.up] = rng.uniform(-0.2, 0.6);
    const double c = checker->clearance(p);
    if (std::abs(c) < 0.03) continue;  // within the engines' skins (Box2D: 0.01 per shape) either answer is honest
    ++checked;
    const bool collides_here = collides(scene_, p);
    colliding += collides_here ? 1 : 0;
    EXPECT_EQ(checker->is_valid(p), !collides_here) << k;
    EXPECT_EQ(c < 0.0, collides_here) << k << ": clearance " << c;
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(colliding, checked / 10) << "the test must see both sides";
}

TEST_P(EngineProperties, CoercesAShallowPenetrationOut) {
  const auto sim = engine_->make_simulator();
  Pose in = bench_.above;
  in[bench_.up] -= 0.12;  // 0.02 into the floor
  ASSERT_FALSE(sim->is_valid(in));
  const CoerceResult r = sim->coerce(in, 50);
  EXPECT_TRUE(r.ok);
  EXPECT_GT(r.iterations, 0);
  EXPECT_TRUE(sim->is_valid(r.pose));
  EXPECT_LT(scene_.space->distance(r.pose, in), 0.1) << "pushed out onto the floor, not thrown away";
  const CoerceResult free = sim->coerce(bench_.above, 50);
  EXPECT_TRUE(free.ok);
  EXPECT_EQ(free.iterations, 0);
}

TEST_P(EngineProperties, CallsAreBitIdenticalAcrossCallsSimulatorsAndThreads) {
  const StateSpace& space = *scene_.space;
  const auto run = [&](Simulator& sim) {
    std::vector<double> out;
    CounterRng rng(5, Stream::Validation);
    for (double deg : {10.0, 45.0, 70.0}) {
      Pose p = bench_.above;
      for (int k = 0; k < 4; ++k) {
        p = sim.propagate(p, pressing(deg), random_direction(space, rng, 0.1), scene_.physics.dt);
        out.insert(out.end(), p.q, p.q + space.dim());
      }
    }
    return out;
  };
  const auto a = engine_->make_simulator();
  const std::vector<double> first = run(*a), again = run(*a);
  EXPECT_EQ(first, again);
  std::vector<double> t1, t2;
  std::thread x([&] { t1 = run(*engine_->make_simulator()); }), y([&] { t2 = run(*engine_->make_simulator()); });
  x.join();
  y.join();
  EXPECT_EQ(t1, first);
  EXPECT_EQ(t2, first);
}

TEST_P(EngineProperties, RemadeFromWhatAPlanFileRecordsItSimulatesTheSame) {
  const EngineInfo info = engine_->info();
  EXPECT_EQ(info.name, entry_->name);
  const auto again = make_engine(scene_, info, "plan");
  EXPECT_EQ(again->info().parameters, info.parameters);
  const auto a = engine_->make_simulator(), b = again->make_simulator();
  const Pose p = resting(*a), q = resting(*b);
  EXPECT_EQ(std::memcmp(&p, &q, sizeof(Pose)), 0);
}

TEST_P(EngineProperties, RefusesAnotherSpacesScene) {
  for (const EngineEntry& other : engine_registry()) {
    if (std::string(other.space) == entry_->space) continue;
    const Scene foreign = parse_scene(bench_for(other.space).yaml, "other");
    EngineOptions o;
    o.name = entry_->name;
    EXPECT_THROW(make_engine(foreign, o), InputError) << other.space;
  }
}

INSTANTIATE_TEST_SUITE_P(Registered, EngineProperties, ::testing::ValuesIn(registered_engines()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });
