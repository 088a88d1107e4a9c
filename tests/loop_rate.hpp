#pragma once
// A robot's loop at `rate` measurements per plan step, with the simulator standing in for the
// robot (issue 34's rate test): each measurement goes to PlanRuntime::decide(pose, seconds) in the
// scene's units, the command it answers is held until the next measurement, and the noise is drawn
// once per plan step -- from the trial's own stream, as evaluate() draws it -- so that at rate 1 the
// trials are evaluate()'s.
#include <cstdint>

#include "cmdp/engine/simulator.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/runtime.hpp"

namespace cmdp_test {

struct LoopResult {
  int successes = 0;
  long measurements = 0;
  long plan_steps = 0;  // summed over the trials
};

inline LoopResult run_loop(cmdp::PlanRuntime& runtime, const cmdp::Engine& engine, int trials, int rate, std::uint64_t seed) {
  using namespace cmdp;
  const Scene& scene = runtime.scene();
  const auto sim = engine.make_simulator();
  const auto noise = make_noise_model(scene);
  const double dt = scene.physics.dt, tick = scene.units.seconds(dt) / rate;
  LoopResult out;
  for (int trial = 0; trial < trials; ++trial) {
    runtime.reset();
    Pose pose = start_pose(scene, *sim, seed, static_cast<std::uint64_t>(trial));
    const TrialNoise trial_noise(*noise, seed, static_cast<std::uint64_t>(trial));
    int step = 0;
    Twist u, w;
    for (long k = 0; k <= static_cast<long>(scene.step_budget + 1) * rate; ++k) {
      ++out.measurements;
      const Decision d = runtime.decide(pose_to_scene(scene, pose), static_cast<double>(k) * tick);
      if (d.status == DecisionStatus::Reached) {
        ++out.successes;
        break;
      }
      if (d.status != DecisionStatus::Acting) break;
      if (d.step != step) {  // a new plan step: its command and its noise
        step = d.step;
        u = twist_to_planner(scene, d.command);
        w = trial_noise.sample(step, pose, u);
      }
      pose = sim->propagate(pose, u, w, dt / rate);
    }
    out.plan_steps += step;
  }
  return out;
}

}  // namespace cmdp_test
