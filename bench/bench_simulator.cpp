// Simulator costs: the numbers behind docs/benchmarks.md. Run: build/bench/cmdp_bench
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "cmdp/engines/engines.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/scene.hpp"
#include "engines/box2d/box2d_simulator.hpp"

namespace {

using namespace cmdp;

const Scene& peg() {
  static const Scene s = load_scene("peg_in_hole");
  return s;
}

// Free space, well above the surface, with analytic free-space steps on or off. A new pose each
// call, so the simulator's clearance memo does not help.
void propagate_free(benchmark::State& state, bool analytic) {
  Box2DDef opt;
  opt.analytic_free_space = analytic;
  Box2DSimulator sim(peg(), opt);
  CounterRng rng(2, Stream::Validation);
  std::vector<Pose> poses(1024);
  for (auto& p : poses) p = {rng.uniform(-1.5, 1.5), rng.uniform(1.8, 2.6), rng.uniform(-0.4, 0.4)};
  const Twist u{0.6, -0.64, 0.48};
  size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(sim.propagate(poses[i++ & 1023], u, Twist{0.01, -0.02, 0.01}, peg().physics.dt));
}
void BM_PropagateFreeAnalytic(benchmark::State& s) { propagate_free(s, true); }
void BM_PropagateFreeEngine(benchmark::State& s) { propagate_free(s, false); }

// The planner's pattern: the same state under many actions; the clearance is computed once.
void BM_PropagateFreeAnalyticSamePose(benchmark::State& state) {
  Box2DSimulator sim(peg());
  const Pose p{0.5, 2.2, 0.1};
  const Twist u{0.6, -0.64, 0.48};
  for (auto _ : state) benchmark::DoNotOptimize(sim.propagate(p, u, Twist{0.01, -0.02, 0.01}, peg().physics.dt));
}

// Pressing the peg against the left wall of the hole while sliding down: two-point contact.
void BM_PropagateContact(benchmark::State& state) {
  Box2DSimulator sim(peg());
  const Pose p{-0.0105, 0.2, 0.0};
  const Twist u{-0.6, -0.8, 0.0};
  for (auto _ : state) benchmark::DoNotOptimize(sim.propagate(p, u, Twist{}, peg().physics.dt));
}

// Tip of a tilted peg catching the hole's edge.
void BM_PropagateCornerContact(benchmark::State& state) {
  Box2DSimulator sim(peg());
  const Pose p{0.27, 1.03, 0.15};
  const Twist u{-0.3, -0.9, -0.3};
  for (auto _ : state) benchmark::DoNotOptimize(sim.propagate(p, u, Twist{}, peg().physics.dt));
}

// A peg resting on the surface lifts off: in contact, but Box2D would apply no impulse, so the
// simulator proves the step free (manifolds checked per substep) instead of running the engine.
void lift_off(benchmark::State& state, bool analytic) {
  Box2DDef opt;
  opt.analytic_free_space = analytic;
  Box2DSimulator sim(peg(), opt);
  Pose rest{1.0, 1.2, 0.0};
  for (int k = 0; k < 5; ++k) rest = sim.propagate(rest, Twist{0, -1, 0}, Twist{}, peg().physics.dt);
  const Twist u{0.4, 0.8, 0.2};
  sim.reset_stats();
  for (auto _ : state) benchmark::DoNotOptimize(sim.propagate(rest, u, Twist{}, peg().physics.dt));
  state.counters["engine_share"] =
      static_cast<double>(sim.stats().engine_calls) / static_cast<double>(std::max<std::uint64_t>(1, sim.stats().calls));
}
void BM_PropagateLiftOff(benchmark::State& s) { lift_off(s, true); }
void BM_PropagateLiftOffEngine(benchmark::State& s) { lift_off(s, false); }

void BM_IsValid(benchmark::State& state) {
  Box2DSimulator sim(peg());
  CounterRng rng(1, Stream::Validation);
  std::vector<Pose> poses(1024);
  for (auto& p : poses) p = {rng.uniform(-2, 2), rng.uniform(-0.1, 3), rng.uniform(-0.8, 0.8)};
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sim.is_valid(poses[i++ & 1023]));
}

void BM_Clearance(benchmark::State& state) {
  Box2DSimulator sim(peg());
  CounterRng rng(1, Stream::Validation);
  std::vector<Pose> poses(1024);
  for (auto& p : poses) p = {rng.uniform(-2, 2), rng.uniform(-0.1, 3), rng.uniform(-0.8, 0.8)};
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sim.clearance(poses[i++ & 1023]));
}

void BM_Coerce(benchmark::State& state) {
  Box2DSimulator sim(peg());
  const Pose p{1.0, 0.95, 0.0};  // peg bottom 0.05 into the surface
  for (auto _ : state) benchmark::DoNotOptimize(sim.coerce(p, 5));
}

// SE3 steps in contact, as the planner takes them: poses coerced onto the plate's top, the hole's
// mouth and walls (kept where the clearance is under 0.01), each under the 32 unit actions with
// the scene's noise. The cost per call of Bullet's contact step (SAT, clipping, the solver).
void propagate_3d_contact(benchmark::State& state, const char* name, const char* engine_name) {
  const Scene scene = load_scene(name);
  EngineOptions options;
  options.name = engine_name;
  const auto engine = make_engine(scene, options);
  auto sim = engine->make_simulator();
  CounterRng rng(3, Stream::Validation);
  std::vector<Pose> poses;
  while (poses.size() < 256) {
    Pose p{rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(0.2, 1.1),
           rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15)};
    const CoerceResult c = sim->coerce(p, 20);
    if (c.ok && sim->clearance(c.pose) < 0.01) poses.push_back(c.pose);
  }
  const std::vector<Twist> actions = scene.space->actions(1);  // the planner's 32
  std::vector<Twist> noise(1024);
  for (auto& w : noise)
    for (int k = 0; k < 6; ++k) w[k] = scene.noise.sigma[k] * rng.normal();  // the scenes are Gaussian
  sim->reset_stats();
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim->propagate(poses[i % poses.size()], actions[i / poses.size() % actions.size()],
                                            noise[i & 1023], scene.physics.dt));
    ++i;
  }
  state.counters["engine_share"] = static_cast<double>(sim->stats().engine_calls) /
                                   static_cast<double>(std::max<std::uint64_t>(1, sim->stats().calls));
}
void BM_Propagate3dContactSquareBullet(benchmark::State& s) { propagate_3d_contact(s, "peg_in_hole_3d", "bullet"); }
void BM_Propagate3dContactRoundBullet(benchmark::State& s) { propagate_3d_contact(s, "round_peg_3d", "bullet"); }
void BM_Propagate3dContactSquareMujoco(benchmark::State& s) { propagate_3d_contact(s, "peg_in_hole_3d", "mujoco"); }
void BM_Propagate3dContactRoundMujoco(benchmark::State& s) { propagate_3d_contact(s, "round_peg_3d", "mujoco"); }
void BM_Propagate3dContactSquareDart(benchmark::State& s) { propagate_3d_contact(s, "peg_in_hole_3d", "dart"); }

}  // namespace

BENCHMARK(BM_PropagateFreeAnalytic);
BENCHMARK(BM_PropagateFreeEngine);
BENCHMARK(BM_PropagateFreeAnalyticSamePose);
BENCHMARK(BM_PropagateContact);
BENCHMARK(BM_PropagateCornerContact);
BENCHMARK(BM_PropagateLiftOff);
BENCHMARK(BM_PropagateLiftOffEngine);
BENCHMARK(BM_IsValid);
BENCHMARK(BM_Clearance);
BENCHMARK(BM_Coerce);
BENCHMARK(BM_Propagate3dContactSquareBullet)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Propagate3dContactRoundBullet)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Propagate3dContactSquareMujoco)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Propagate3dContactRoundMujoco)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Propagate3dContactSquareDart)->Unit(benchmark::kMicrosecond);  // DART: boxes only
