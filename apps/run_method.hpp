#pragma once
// Runs one method on a scene (plan where it plans, then evaluate) and reports it as the JSON that
// `cmdp run --json` prints; shared by run, table and sweep.
#include <nlohmann/json.hpp>

#include <string>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/box2d.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"

namespace cmdp_app {

using json = nlohmann::ordered_json;

struct RunArgs {
  std::string scene = "peg_in_hole";
  std::string method = "full";  // full | composite | waypoint
  cmdp::PlanOptions plan;
  cmdp::Box2DDef engine;  // engine_only turns its analytic free-space steps off
  int trials = 500;
  bool json = false, engine_only = false, quiet = false;
  double waypoint_margin = 0.03, waypoint_arrive = 0.03;
  int waypoint_retry = 0;
  std::string plot;    // PNG/SVG of the value function with one executed path (planning methods)
  std::string output;  // plan file (-o) for full and composite
  std::string rollout_plot;  // PNG/SVG of the scene with the body along one executed path
  RunArgs() {
    plan.threads = 0;
    plan.samples_per_action = 0;  // the method's default
    plan.samples = 0;
  }
};

// Monte Carlo outcomes per (state, action) when --sims is not given.
int default_sims(const std::string& method);
// States when --samples is not given: the paper's Table I counts.
std::size_t default_samples(const std::string& method);

// Resolves the defaults of `args` (threads, samples, sims, progress) and checks trials.
void prepare(RunArgs& args);

struct EvalArgs {
  int trials = 500;
  std::uint64_t seed = 0;
  int threads = 1;
  bool progress = false;
  std::string plot;          // value picture (needs a plan)
  std::string rollout_plot;  // rollout picture
};
EvalArgs eval_args(const RunArgs& args);

// The report's planning part (everything but "evaluation"); plan may be null (waypoint).
json plan_report(const cmdp::Scene& scene, const cmdp::Engine& engine, const std::string& method,
                 const cmdp::PlanOptions& opt, const cmdp::Plan* plan);
// Evaluates the controllers `factory` makes and adds "evaluation" (and "plot") to the report.
void add_evaluation(json& report, const cmdp::Scene& scene, const cmdp::Engine& engine,
                    const cmdp::ControllerFactory& factory, const cmdp::Plan* plan, const EvalArgs& args);

// An InputError (before any work) if the directory `path` would be written to does not exist.
void check_output_directory(const std::string& path);

// This build's version and revision, for plan files.
cmdp::Provenance provenance(int threads);

json run_method(const cmdp::Scene& scene, RunArgs args);
void print_summary(const json& report);

}  // namespace cmdp_app
