#include "cmdp/eval/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "cmdp/parallel.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/engine/sim_pool.hpp"

namespace cmdp {
namespace {
constexpr std::uint64_t kStartDraws = 0;
constexpr std::uint64_t kStepNoise = 1;
constexpr std::uint64_t kBiasDraw = 2;
constexpr std::uint64_t kWorldDraw = 3;
}  // namespace

void wilson95(int k, int n, double& lo, double& hi) {
  if (n <= 0) {
    lo = 0.0;
    hi = 1.0;
    return;
  }
  const double z = 1.959963984540054, p = double(k) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1 + z2 / n);
  // At k = 0 (k = n) the bound is 0 (1) exactly; rounding would leave 4e-19 in the reports.
  lo = k == 0 ? 0.0 : std::max(0.0, centre - half);
  hi = k == n ? 1.0 : std::min(1.0, centre + half);
}

Pose start_pose(const Scene& scene, const GeometryChecker& sim, std::uint64_t seed, std::uint64_t trial,
                Stream stream) {
  const Region& r = scene.start;
  for (std::uint64_t attempt = 0; attempt < 100000; ++attempt) {
    CounterRng rng(seed, stream, trial, kStartDraws, attempt);
    const Pose p = scene.space->sample(r, rng);
    if (sim.is_valid(p)) return p;
  }
  throw std::runtime_error("no collision-free start pose found in the start region");
}

TrialNoise::TrialNoise(const NoiseModel& model, std::uint64_t seed, std::uint64_t trial, Stream stream, double scale)
    : seed_(seed), trial_(trial), stream_(stream), bias_rng_(seed, stream, trial, kBiasDraw),
      noise_(model, bias_rng_, scale) {}

Twist TrialNoise::sample(int step, const Pose& pose, const Twist& command) const {
  CounterRng rng(seed_, stream_, trial_, kStepNoise, static_cast<std::uint64_t>(step));
  return noise_.sample(pose, command, rng);
}

TrialResult rollout(const Scene& scene, const NoiseModel& noise, Controller& controller, Simulator& sim,
                    std::uint64_t seed, std::uint64_t trial, std::vector<Pose>* path, Stream stream, bool robust,
                    int late_steps) {
  controller.reset();
  Pose pose = start_pose(scene, sim, seed, trial, stream);
  if (path) path->assign(1, pose);
  CounterRng world_rng(seed, stream, trial, kWorldDraw);
  const World world = robust ? draw_world_at(scene, scene.robust, sim, pose, world_rng) : World{};
  const WorldScope in(sim, world);
  const TrialNoise trial_noise(noise, seed, trial, stream, world.noise_scale);
  TrialResult result;
  for (int step = 1; step <= scene.step_budget + late_steps; ++step) {
    const Twist u = controller.act(pose);
    pose = sim.propagate(pose, u, trial_noise.sample(step, pose, u), scene.physics.dt);
    const bool late = step > scene.step_budget;  // past the budget: only whether it would have arrived
    if (path && !late) path->push_back(pose);
    if (!late) result.steps = step;
    const int g = scene.goal_index(pose);
    if (g >= 0) {
      if (late) {
        result.late = step - scene.step_budget;
      } else {
        result.success = true;
        result.goal = g;
      }
      break;
    }
  }
  return result;
}

Evaluation evaluate(const Scene& scene, const Engine& engine, const ControllerFactory& make_controller,
                    const EvalOptions& opt, Progress* progress) {
  const int threads = std::max(1, std::min(opt.threads, opt.trials));
  SimPool sims(engine, threads);
  std::vector<std::unique_ptr<Controller>> controllers;
  for (int t = 0; t < threads; ++t) controllers.push_back(make_controller());
  const auto noise = make_noise_model(scene);

  Evaluation ev;
  ev.trials = opt.trials;
  ev.late_steps = opt.late_steps >= 0 ? opt.late_steps : scene.step_budget / 2;
  ev.results.resize(opt.trials);
  if (opt.paths) opt.paths->assign(static_cast<std::size_t>(opt.trials), {});
  parallel_for(
      static_cast<std::size_t>(opt.trials), threads,
      [&](std::size_t i, int worker) {
        ev.results[i] = rollout(scene, *noise, *controllers[worker], sims[worker], opt.seed, static_cast<int>(i),
                                opt.paths ? &(*opt.paths)[i] : nullptr, Stream::Evaluation, false, ev.late_steps);
        if (progress) progress->tick();
      },
      1);

  for (const auto& c : controllers) ev.searches += c->searches();
  ev.goal_counts.assign(scene.goals.size(), 0);
  std::vector<int> steps;
  for (const auto& r : ev.results) {
    if (r.late > 0) ++ev.late_successes;
    if (!r.success) continue;
    ++ev.successes;
    ++ev.goal_counts[r.goal];
    steps.push_back(r.steps);
  }
  ev.success_rate = ev.trials ? double(ev.successes) / ev.trials : 0.0;
  wilson95(ev.successes, ev.trials, ev.ci_lo, ev.ci_hi);
  if (steps.empty()) {
    ev.mean_steps = ev.median_steps = std::numeric_limits<double>::quiet_NaN();
  } else {
    double sum = 0;
    for (int s : steps) sum += s;
    ev.mean_steps = sum / steps.size();
    std::sort(steps.begin(), steps.end());
    const std::size_t n = steps.size();
    ev.median_steps = n % 2 ? steps[n / 2] : 0.5 * (steps[n / 2 - 1] + steps[n / 2]);
  }
  return ev;
}

}  // namespace cmdp
