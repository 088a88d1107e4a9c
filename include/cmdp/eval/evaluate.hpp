#pragma once
// Rolls controllers out in the continuous simulator (not in the MDP) and summarises the trials.
// Start poses and noise come from the Evaluation stream, disjoint from every planning stream, so
// two methods evaluated with the same seed face the same starts and the same noise.
#include <cstdint>
#include <vector>

#include "cmdp/noise.hpp"
#include "cmdp/policy/controller.hpp"
#include "cmdp/progress.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/engine/simulator.hpp"

namespace cmdp {

struct EvalOptions {
  int trials = 500;
  std::uint64_t seed = 0;
  int threads = 1;
  std::vector<std::vector<Pose>>* paths = nullptr;  // if set: every trial's poses, by trial (cmdp view)
  // A trial that fails goes on this many steps past the budget, uncounted, to tell failures the
  // budget cut short from those that were going nowhere (-1: half the budget; 0: not at all).
  int late_steps = -1;
};

struct TrialResult {
  bool success = false;
  int steps = 0;   // steps taken (to success, or the budget)
  int goal = -1;   // goal region entered
  int late = 0;    // a failed trial that reaches a goal past the budget: the steps past it (0: none)
};

struct Evaluation {
  int trials = 0;
  int successes = 0;
  double success_rate = 0.0;
  double ci_lo = 0.0, ci_hi = 0.0;  // Wilson 95% interval of the success rate
  double mean_steps = 0.0, median_steps = 0.0;  // over successful trials (NaN if none)
  std::vector<int> goal_counts;  // successes per goal region
  std::uint64_t searches = 0;    // feedback-target searches, summed over the controllers
  int late_steps = 0;            // how far past the budget failed trials went on (EvalOptions::late_steps)
  int late_successes = 0;        // failed trials that reached a goal within late_steps past the budget
  std::vector<TrialResult> results;
};

// Wilson score interval (95%) for k successes in n trials.
void wilson95(int k, int n, double& lo, double& hi);

// The start pose of a trial: uniform in the start region, redrawn until collision-free.
// `stream` keeps the draws of other users of rollouts (refinement) apart from the evaluation's.
Pose start_pose(const Scene& scene, const GeometryChecker& sim, std::uint64_t seed, std::uint64_t trial,
                Stream stream = Stream::Evaluation);

// One trial's noise as rollout draws it: the model's draw for each step, keyed by (seed, stream,
// trial, step), plus the episode's bias, scaled by a robust world's noise scale. What a loop outside
// cmdp (the Python module's) needs, with start_pose, to run trial `trial` exactly as evaluate() does.
class TrialNoise {
 public:
  TrialNoise(const NoiseModel& model, std::uint64_t seed, std::uint64_t trial, Stream stream = Stream::Evaluation,
             double scale = 1.0);
  // The noise of step `step` (1-based: the first command is step 1) for `command` at `pose`.
  Twist sample(int step, const Pose& pose, const Twist& command) const;

 private:
  std::uint64_t seed_, trial_;
  Stream stream_;
  CounterRng bias_rng_;
  EpisodeNoise noise_;
};

// One trial; `path` (optional) receives every pose from the start to the end. `robust`: the trial
// runs in a world drawn from the scene's robust spread (refinement's rollouts for a robust plan).
// `late_steps`: a trial that has not reached a goal within the budget goes on up to this many steps
// more (the same noise stream, the path not extended) and sets `late` if it gets there.
TrialResult rollout(const Scene& scene, const NoiseModel& noise, Controller& controller, Simulator& sim,
                    std::uint64_t seed, std::uint64_t trial, std::vector<Pose>* path = nullptr,
                    Stream stream = Stream::Evaluation, bool robust = false, int late_steps = 0);

// The trials run in simulators made from `engine` (one per thread).
Evaluation evaluate(const Scene& scene, const Engine& engine, const ControllerFactory& make_controller,
                    const EvalOptions& opt, Progress* progress);

}  // namespace cmdp
