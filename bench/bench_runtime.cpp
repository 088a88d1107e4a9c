// Decision latency of a plan in a control loop (issue 15): PlanRuntime::act on the default
// peg_in_hole composite plan (planned once when the benchmark starts, written to a temporary plan
// file and loaded as a robot would), at every state of the plan and at the poses of evaluation
// rollouts (10000 of them), each asked after reset(): a decision from scratch, the feedback-target
// search included where the pose is in free space; and along those rollouts as a control loop asks
// (reset at each trial's start only: a flight in progress is continued, not searched again).
// Counters: p50, p99 and max in microseconds, over one pass of all poses per iteration.
// Localizing: the same plan with a localize block (shift_x +-0.05, 21 candidates; issue 19) along
// rollouts in a world whose hole is 0.05 off, as a loop asks: every decision after the first
// simulates the last step in each candidate's world.
// Run: build/bench/cmdp_bench --benchmark_filter=Runtime
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/runtime.hpp"

namespace {

using namespace cmdp;

struct LoadedPlan {
  std::unique_ptr<PlanRuntime> runtime;
  std::vector<Pose> state_poses, rollout_poses;
  std::vector<std::vector<Pose>> rollouts;  // the trials the rollout poses come from, in order
  explicit LoadedPlan(bool localized) {
    Scene scene = load_scene("peg_in_hole");
    const auto engine = make_engine(scene);
    const PlanOptions po = default_options(Method::Composite);
    RunSettings run;
    run.threads = 2;
    const auto plan = make_plan(scene, *engine, po, Method::Composite, run);
    const Scene world = localized ? perturbed(scene, parse_perturbation({"shift=0.05,0"})) : scene;
    if (localized) scene.localize = parse_localization({"shift_x=-0.05,0.05"});
    const std::string file = (std::filesystem::temp_directory_path() / "cmdp_bench_runtime.h5").string();
    write_plan_file(file, scene, engine->info(), po, *plan, {});
    runtime = std::make_unique<PlanRuntime>(file);
    std::filesystem::remove(file);
    state_poses = runtime->plan().mdp.states;
    const auto sim = make_engine(world)->make_simulator();
    const auto noise = make_noise_model(world);
    std::vector<Pose> path;
    const auto executor = make_executor(scene, *engine, *plan);  // the runtime's, in planner units (scale 1 here)
    for (std::uint64_t trial = 0; rollout_poses.size() < 10000; ++trial) {
      executor->reset();
      rollout(world, *noise, *executor, *sim, 0, trial, &path);
      rollout_poses.insert(rollout_poses.end(), path.begin(), path.end());
      rollouts.push_back(path);
    }
    rollout_poses.resize(10000);
  }
};

LoadedPlan& loaded() {
  static LoadedPlan p(false);
  return p;
}

LoadedPlan& localizing() {
  static LoadedPlan p(true);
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

void along_rollouts(benchmark::State& state, LoadedPlan& loaded) {
  PlanRuntime& runtime = *loaded.runtime;
  std::vector<double> us;
  for (auto _ : state) {
    us.clear();
    for (const std::vector<Pose>& path : loaded.rollouts) {
      runtime.reset();
      for (std::size_t k = 0; k + 1 < path.size(); ++k) us.push_back(timed_act(runtime, path[k]));
    }
  }
  report(state, us);
}

void BM_RuntimeActAlongRollouts(benchmark::State& state) { along_rollouts(state, loaded()); }
void BM_LocalizingActAlongRollouts(benchmark::State& state) { along_rollouts(state, localizing()); }

}  // namespace

BENCHMARK(BM_RuntimeActAtStates)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_RuntimeActAtRolloutPoses)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_RuntimeActAlongRollouts)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_LocalizingActAlongRollouts)->Unit(benchmark::kMillisecond)->Iterations(3);
