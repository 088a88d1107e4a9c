// A robot's loop closed against the simulator, in C++ and linking cmdp::cmdp_runtime only:
// `cmdp_closed_loop PLAN.h5 [--rate HZ] [--trials N] [--seed S]` runs N executions of the plan
// (SE2 or SE3) with the plan's own engine standing in for the robot. Each measurement -- the body's
// pose with its time, at HZ per second (default 100) -- goes to PlanRuntime::decide(pose, seconds)
// in the scene's units; the decision's command is held until the next measurement and the noise is
// drawn once per plan step (the trial's own stream, as `cmdp evaluate` draws it). Safety limits: the
// plan's own speeds with a margin and a watchdog of three periods. Prints each execution's end
// (status, reason, measurements, plan steps) and the share that reached the goal.
//   build/cmdp_closed_loop plan.h5 --rate 100 --trials 20
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/runtime.hpp"

namespace {

double positive(const char* flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (*text == '\0' || *end != '\0' || !(v > 0) || !std::isfinite(v))
    throw cmdp::InputError("cmdp_closed_loop", 0, std::string(flag) + " takes a positive number, got '" + text + "'");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc % 2 != 0) {
    std::fprintf(stderr, "usage: %s PLAN.h5 [--rate HZ] [--trials N] [--seed S]\n", argv[0]);
    return 2;
  }
  try {
    double rate = 100.0;
    int trials = 10;
    std::uint64_t seed = 0;
    for (int i = 2; i + 1 < argc; i += 2) {
      const std::string flag = argv[i];
      if (flag == "--rate") rate = positive("--rate", argv[i + 1]);
      else if (flag == "--trials") trials = static_cast<int>(positive("--trials", argv[i + 1]));
      else if (flag == "--seed") seed = static_cast<std::uint64_t>(positive("--seed", argv[i + 1]));
      else throw cmdp::InputError("cmdp_closed_loop", 0, "unknown option '" + flag + "'");
    }
    cmdp::PlanRuntime runtime(argv[1]);
    const cmdp::Scene& scene = runtime.scene();
    const double dt_s = scene.units.seconds(scene.physics.dt), period = 1.0 / rate;
    cmdp::SafetyLimits limits;
    limits.max_speed = 1.5 * scene.units.speed;  // a unit command moves the pivot at physics.speed
    limits.max_angular_speed = 1.5 * std::sqrt(3.0) * scene.units.angular_speed();
    limits.watchdog = 3 * period;
    runtime.set_limits(limits);
    // The robot: the plan's engine and noise, in planner units (the runtime speaks the scene's).
    const auto engine = cmdp::make_engine(scene, runtime.artifact().engine, argv[1]);
    const auto robot = engine->make_simulator();
    const auto noise = cmdp::make_noise_model(scene);
    std::printf("%s: %s plan, dt %g s, measured at %g Hz (%g per plan step)\n", argv[1], scene.space->name().c_str(), dt_s,
                rate, rate * dt_s);
    int reached = 0;
    for (int trial = 0; trial < trials; ++trial) {
      runtime.reset();
      cmdp::Pose pose = cmdp::start_pose(scene, *robot, seed, static_cast<std::uint64_t>(trial));
      const cmdp::TrialNoise trial_noise(*noise, seed, static_cast<std::uint64_t>(trial));
      cmdp::Decision d;
      cmdp::Twist u, w;
      int step = 0;
      long k = 0;
      for (; k * period <= (scene.step_budget + 1) * dt_s; ++k) {
        d = runtime.decide(cmdp::pose_to_scene(scene, pose), static_cast<double>(k) * period);
        if (d.status != cmdp::DecisionStatus::Acting) break;
        if (d.step != step) {  // a new plan step: its command and its noise
          step = d.step;
          u = cmdp::twist_to_planner(scene, d.command);
          w = trial_noise.sample(step, pose, u);
        }
        pose = robot->propagate(pose, u, w, scene.physics.dt * period / dt_s);
      }
      reached += d.status == cmdp::DecisionStatus::Reached;
      std::printf("trial %3d: %-12s after %5ld measurements, %3d plan steps%s%s\n", trial, cmdp::to_string(d.status), k + 1,
                  step, d.reason.empty() ? "" : ": ", d.reason.c_str());
    }
    std::printf("reached the goal in %d of %d\n", reached, trials);
  } catch (const cmdp::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
