// Decision latency of a plan in a control loop (issues 15, 34): PlanRuntime::act on the default
// peg_in_hole composite plan (planned once when the benchmark starts, written to a temporary plan
// file and loaded as a robot would), at every state of the plan and at the poses of evaluation
// rollouts (10000 of them), each asked after reset(): a decision from scratch, the feedback-target
// search included where the pose is in free space; and along those rollouts as a control loop asks
// (reset at each trial's start only: a flight in progress is continued, not searched again).
// Counters: p50, p99 and max in microseconds, over one pass of all poses per iteration.
// Localizing: the same plan with a localize block (shift_x +-0.05, 21 candidates; issue 19) along
// rollouts in a world whose hole is 0.05 off, as a loop asks: every decision after the first
// scores the measurement against the last step simulated in each candidate's world. The runtime
// simulates on its own thread while the robot moves (Controller::run_ahead): each decision is timed
// after settle(), as a robot's dt of motion would leave it; "Inline" is the executor simulating in
// act() (as evaluate() runs it), the cost a loop would otherwise pay.
// SE3 ("3d"): peg_in_hole_3d's default composite plan (about 45 s on 2 cores), or the plan file
// CMDP_BENCH_PLAN_3D names; localizing with shift_x +-0.02 in a world 0.02 off.
// Run: build/bench/cmdp_bench --benchmark_filter='Runtime|Localizing'
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/parameters.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/runtime.hpp"

namespace {

using namespace cmdp;

struct LoadedPlan {
  std::unique_ptr<PlanRuntime> runtime;
  std::unique_ptr<Controller> inline_executor;  // the runtime's executor without run_ahead (planner units)
  std::vector<Pose> state_poses, rollout_poses;
  std::vector<std::vector<Pose>> rollouts;  // the trials the rollout poses come from, in order
  // `shift`: the localize block's half-range and the world's offset (0: no localize block).
  LoadedPlan(const std::string& scene_name, double shift, std::size_t poses) {
    Scene scene = load_scene(scene_name);
    const auto engine = make_engine(scene);
    const bool se3 = scene.space->dim() == 6;
    const char* given = se3 ? std::getenv("CMDP_BENCH_PLAN_3D") : nullptr;
    std::unique_ptr<Plan> plan;
    PlanOptions po = default_options(Method::Composite, scene);  // the space's sizes, as cmdp plan
    if (given) {
      PlanArtifact art = read_complete_plan(given);
      scene = art.scene;
      po = art.options;
      plan = std::move(art.plan);
    } else {
      RunSettings run;
      run.threads = 2;
      plan = make_plan(scene, *engine, po, Method::Composite, run);
    }
    const std::string by = std::to_string(shift);
    const Scene world = shift > 0 ? perturbed(scene, parse_perturbation({"shift=" + by + ",0"})) : scene;
    if (shift > 0) scene.localize = parse_localization({"shift_x=-" + by + "," + by});
    const std::string file = (std::filesystem::temp_directory_path() / "cmdp_bench_runtime.h5").string();
    write_plan_file(file, scene, engine->info(), po, *plan, {});
    runtime = std::make_unique<PlanRuntime>(file);
    std::filesystem::remove(file);
    state_poses = runtime->plan().mdp.states;
    const auto sim = make_engine(world)->make_simulator();
    const auto noise = make_noise_model(world);
    std::vector<Pose> path;
    const auto executor = make_executor(scene, *engine, *plan, false);  // the plain one, for the rollouts
    inline_executor = make_executor(runtime->scene(), *engine, runtime->plan());
    for (std::uint64_t trial = 0; rollout_poses.size() < poses; ++trial) {
      executor->reset();
      rollout(world, *noise, *executor, *sim, 0, trial, &path);
      rollout_poses.insert(rollout_poses.end(), path.begin(), path.end());
      rollouts.push_back(path);
    }
    rollout_poses.resize(poses);
  }
};

LoadedPlan& loaded() {
  static LoadedPlan p("peg_in_hole", 0.0, 10000);
  return p;
}

LoadedPlan& localizing() {
  static LoadedPlan p("peg_in_hole", 0.05, 10000);
  return p;
}

LoadedPlan& loaded_3d() {
  static LoadedPlan p("peg_in_hole_3d", 0.0, 4000);
  return p;
}

LoadedPlan& localizing_3d() {
  static LoadedPlan p("peg_in_hole_3d", 0.02, 400);
  return p;
}

double timed_act(PlanRuntime& runtime, const Pose& pose) {
  const auto t0 = std::chrono::steady_clock::now();
  const Twist u = runtime.act(pose);
  const auto t1 = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(u);
  return std::chrono::duration<double, std::micro>(t1 - t0).count();
}

void report(benchmark::State& state, std::vector<double> us) {
  std::sort(us.begin(), us.end());
  state.counters["p50_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[us.size() * 99 / 100];
  state.counters["max_us"] = us.back();
  state.counters["poses"] = static_cast<double>(us.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(us.size()));
}

void run_from_scratch(benchmark::State& state, const std::vector<Pose>& poses) {
  PlanRuntime& runtime = *loaded().runtime;
  std::vector<double> us(poses.size());
  for (auto _ : state)
    for (std::size_t i = 0; i < poses.size(); ++i) {
      runtime.reset();
      us[i] = timed_act(runtime, poses[i]);
    }
  report(state, us);
}

void BM_RuntimeActAtStates(benchmark::State& state) { run_from_scratch(state, loaded().state_poses); }
void BM_RuntimeActAtRolloutPoses(benchmark::State& state) { run_from_scratch(state, loaded().rollout_poses); }

// The rollouts' poses in order, reset() at each trial's start; `act(pose)` (planner units) timed.
template <class Reset, class Act>
void time_along_rollouts(benchmark::State& state, const LoadedPlan& loaded, Reset reset, Act act) {
  std::vector<double> us;
  for (auto _ : state) {
    us.clear();
    for (const std::vector<Pose>& path : loaded.rollouts) {
      reset();
      for (std::size_t k = 0; k + 1 < path.size(); ++k) us.push_back(act(path[k]));
    }
  }
  report(state, us);
}

// As a loop asks, in the scene's units; settle() between decisions (the robot's motion) untimed.
void along_rollouts(benchmark::State& state, LoadedPlan& loaded) {
  PlanRuntime& runtime = *loaded.runtime;
  time_along_rollouts(state, loaded, [&] { runtime.reset(); }, [&](const Pose& p) {
    const double us = timed_act(runtime, pose_to_scene(runtime.scene(), p));
    runtime.settle();
    return us;
  });
}

// The localizing executor simulating in act(), as evaluate() runs it.
void inline_along_rollouts(benchmark::State& state, LoadedPlan& loaded) {
  Controller& executor = *loaded.inline_executor;
  time_along_rollouts(state, loaded, [&] { executor.reset(); }, [&](const Pose& p) {
    const auto t0 = std::chrono::steady_clock::now();
    const Twist u = executor.act(p);
    benchmark::DoNotOptimize(u);
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  });
}

void BM_RuntimeActAlongRollouts(benchmark::State& state) { along_rollouts(state, loaded()); }
void BM_LocalizingActAlongRollouts(benchmark::State& state) { along_rollouts(state, localizing()); }
void BM_LocalizingInlineAlongRollouts(benchmark::State& state) { inline_along_rollouts(state, localizing()); }
void BM_Runtime3dActAlongRollouts(benchmark::State& state) { along_rollouts(state, loaded_3d()); }
void BM_Localizing3dActAlongRollouts(benchmark::State& state) { along_rollouts(state, localizing_3d()); }
void BM_Localizing3dInlineAlongRollouts(benchmark::State& state) { inline_along_rollouts(state, localizing_3d()); }

}  // namespace

BENCHMARK(BM_RuntimeActAtStates)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_RuntimeActAtRolloutPoses)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_RuntimeActAlongRollouts)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_LocalizingActAlongRollouts)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_LocalizingInlineAlongRollouts)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Runtime3dActAlongRollouts)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Localizing3dActAlongRollouts)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Localizing3dInlineAlongRollouts)->Unit(benchmark::kMillisecond)->Iterations(1);
