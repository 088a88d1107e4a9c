#pragma once
// What a run reports (plan, evaluate, run and every experiment), as a typed value; to_json() is
// the one place it becomes the JSON that --json prints and the experiments' .json files hold.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "cmdp/baselines/waypoint.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/method.hpp"
#include "cmdp/planner.hpp"

namespace cmdp_app {

using json = nlohmann::ordered_json;

// A plan's figures, kept after the plan itself is gone.
struct PlanSummary {
  std::size_t states = 0, goal_states = 0, primitive_actions = 0, options = 0, transitions = 0, mdp_bytes = 0;
  cmdp::SimStats stats;
  cmdp::PlanTiming timing;
  cmdp::SolveStatus status = cmdp::SolveStatus::IterationLimit;  // value iteration's (not SARSA's)
  int iterations = 0;
  double residual = 0.0;
  // Composite:
  std::size_t surface_points = 0, dropped_rows = 0;
  std::uint64_t accepted_coerced = 0, accepted_probe = 0, decimated = 0;
  std::vector<std::uint64_t> refined;
  std::vector<std::uint64_t> persistence_failures, persistence_trapped;
  // SARSA:
  std::uint64_t episodes = 0, learning_successes = 0, start_episodes = 0, start_successes = 0;
  std::vector<cmdp::LearningBlock> learning_curve;
};
PlanSummary summarize(const cmdp::Plan& plan);

struct EvaluationReport {
  cmdp::Evaluation result;
  std::uint64_t seed = 0;
  double seconds = 0.0;
};

struct RunReport {
  std::string label;   // an experiment's name for the run ("" for plain runs)
  std::string scene;
  cmdp::Method method = cmdp::Method::Full;
  cmdp::PlanOptions options;
  bool engine_only = false;
  std::string engine;             // the plan's engine (registry name)
  std::string evaluation_engine;  // the trials' when another (cmdp evaluate --engine)
  int threads = 0;                          // the planning threads
  std::vector<std::string> goal_names;      // the scene's, for the evaluation's goal counts
  std::optional<PlanSummary> plan;          // none for the waypoint controller
  std::optional<cmdp::WaypointPlan> waypoint;  // the waypoint controller's
  std::optional<cmdp::Perturbation> perturbation;  // the evaluation's world, if changed
  cmdp::WorldSpread robust;                       // the worlds the plan was built over (none: the scene's)
  cmdp::Localization localize;                    // where its executor looks for the fixture (none: it does not)
  std::size_t localize_candidates = 0;            // the grid's size
  std::optional<EvaluationReport> evaluation;
  std::string plot, rollout_plot, learning_plot, plan_file;

  double plan_s() const { return plan ? plan->timing.plan_s : 0.0; }
  std::size_t states() const { return plan ? plan->states : 0; }
};

// Everything but the evaluation and the files, from the scene and the plan (null: no planning).
RunReport plan_report(const cmdp::Scene& scene, const cmdp::Engine& engine, cmdp::Method method,
                      const cmdp::PlanOptions& options, const cmdp::Plan* plan);

json to_json(const RunReport& report);
// {"shift_x": [lo, hi], ...} for what the spread sets.
json to_json(const cmdp::WorldSpread& spread);
// {"shift_x": [lo, hi], ..., "step": S, "candidates": N} (the step as the grid uses it).
json to_json(const cmdp::Localization& localization, std::size_t candidates);
// The lines saying what a robust plan was built over and what its persistence rounds found (none
// for other plans).
void print_robust(const RunReport& report);
// The human-readable summaries: of a run (plan and evaluation), of a plan file just written.
void print_summary(const RunReport& report);
void print_plan(const RunReport& report, const std::string& path);

}  // namespace cmdp_app
