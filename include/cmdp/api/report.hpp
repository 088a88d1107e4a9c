#pragma once
// What a run reports (plan, evaluate, run and every experiment), as a typed value; to_json() is
// the one place it becomes the JSON that --json prints, the experiments' .json files hold and
// Python's dictionaries mirror.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "cmdp/baselines/waypoint.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/mdp/goal_reach.hpp"
#include "cmdp/method.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

using json = nlohmann::ordered_json;

// A plan's figures, kept after the plan itself is gone.
struct PlanSummary {
  std::size_t states = 0, goal_states = 0, primitive_actions = 0, options = 0, transitions = 0, mdp_bytes = 0;
  SimStats stats;
  PlanTiming timing;
  SolveStatus status = SolveStatus::IterationLimit;  // value iteration's (not SARSA's)
  int iterations = 0;
  double residual = 0.0;
  // Composite:
  std::size_t surface_points = 0, dropped_rows = 0;
  std::uint64_t accepted_coerced = 0, accepted_probe = 0, decimated = 0;
  std::vector<std::uint64_t> refined, entry;
  std::vector<std::uint64_t> persistence_failures, persistence_trapped;
  // SARSA:
  std::uint64_t episodes = 0, learning_successes = 0, start_episodes = 0, start_successes = 0;
  std::vector<LearningBlock> learning_curve;
  // MDP plans: whether their states have a way into the goal (none for SARSA).
  std::optional<GoalReach> reach;
  std::vector<std::string> warnings;  // plan_warnings: what to tell the user, [] when nothing
  std::vector<std::uint64_t> refine_successes;
  std::uint64_t refine_trials = 0;
  std::string sizing_stopped;  // adaptive sizing's reason to stop ("" for fixed rounds)
  std::vector<std::uint64_t> round_trials;
};
PlanSummary summarize(const Scene& scene, const Plan& plan);

struct EvaluationReport {
  Evaluation result;
  std::uint64_t seed = 0;
  double seconds = 0.0;
};

struct RunReport {
  std::string label;   // an experiment's name for the run ("" for plain runs)
  std::string scene;
  Method method = Method::Full;
  PlanOptions options;
  bool engine_only = false;
  std::string engine;             // the plan's engine (registry name)
  std::string evaluation_engine;  // the trials' when another (cmdp evaluate --engine)
  int threads = 0;                          // the planning threads
  std::vector<std::string> goal_names;      // the scene's, for the evaluation's goal counts
  std::optional<PlanSummary> plan;          // none for the waypoint controller
  std::optional<WaypointPlan> waypoint;  // the waypoint controller's
  std::optional<Perturbation> perturbation;  // the evaluation's world, if changed
  WorldSpread robust;                       // the worlds the plan was built over (none: the scene's)
  Localization localize;                    // where its executor looks for the fixture (none: it does not)
  std::size_t localize_candidates = 0;            // the grid's size
  std::optional<EvaluationReport> evaluation;
  std::string plot, rollout_plot, learning_plot, plan_file;

  double plan_s() const { return plan ? plan->timing.plan_s : 0.0; }
  std::size_t states() const { return plan ? plan->states : 0; }
};

// Everything but the evaluation and the files, from the scene and the plan (null: no planning).
RunReport plan_report(const Scene& scene, const Engine& engine, Method method,
                      const PlanOptions& options, const Plan* plan);

json to_json(const RunReport& report);
// {"shift_x": [lo, hi], ...} for what the spread sets.
json to_json(const WorldSpread& spread);
// {"goal_states": N, "other_states": N, "reaching": N, "start_states": ..., "targets": ...}.
json to_json(const GoalReach& reach);
// {"shift_x": [lo, hi], ..., "step": S, "candidates": N} (the step as the grid uses it).
json to_json(const Localization& localization, std::size_t candidates);
// {name: value} for every parameter of the method, as the reports print them.
json parameters_json(const PlanOptions& options, Method method);
// Adaptive sizing's outcome (null for fixed rounds): its rounds, why they ended, and the final plan's
// own estimate (its last round's rollouts, planning's seeds) with the Wilson 95% interval and the
// target -- what `cmdp plan`, `cmdp info`, the JSON and Python report.
json sizing_json(const std::string& stopped, const std::vector<std::uint64_t>& successes,
                 const std::vector<std::uint64_t>& round_trials, const PlanOptions& options);
// The planning lengths of parameters_json in the scene's own units (value x scale).
json parameter_lengths_json(const PlanOptions& options, Method method, const SceneUnits& units);
// The scene's units: length unit, scale, speed of a unit command (translation, rotation), dt in
// seconds, the clearance if said.
json units_json(const Scene& scene);
// {"name": ..., axis: [lo, hi], ...} over the space's axes.
json region_json(const StateSpace& space, const Region& region);
// {"model": ..., "sigma": [...]} and what the model takes besides (nu, contact_sigma and
// contact_distance, bias).
json noise_json(const NoiseSpec& noise);
// "shift_x -0.05 to 0.05, friction 0.1 to 2.5"
std::string ranges_text(const WorldSpread& spread);

}  // namespace cmdp
