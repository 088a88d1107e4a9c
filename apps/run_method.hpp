#pragma once
// Runs one method on a scene (plan where it plans, then evaluate) and reports it; shared by run,
// plan, evaluate and the experiments.
#include <string>

#include "cmdp/api/evaluation.hpp"
#include "cmdp/api/plan_files.hpp"
#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"
#include "parameter_flags.hpp"
#include "summary.hpp"

namespace cmdp_app {

// The library's verbs the commands share (cmdp/api/).
using cmdp::add_evaluation;
using cmdp::check_output_directory;
using cmdp::evaluation_world;
using cmdp::parse_perturb;
using cmdp::provenance;
using cmdp::set_localization;

struct RunArgs {
  std::string scene = "peg_in_hole";
  cmdp::Method method = cmdp::Method::Full;
  cmdp::PlanOptions plan = cmdp::default_options(cmdp::Method::Full);  // resolved for `method`
  ParameterFlags flags;        // the planning flags given (resolved again with the scene's plan block)
  cmdp::RunSettings settings;  // threads (0: all cores), progress
  cmdp::EngineOptions engine;  // engine_only turns the analytic free-space steps off
  int trials = 500;
  bool json = false, engine_only = false, quiet = false;
  double waypoint_margin = 0.03, waypoint_arrive = 0.03;
  int waypoint_retry = 0;
  std::string plot;          // PNG/SVG of the value function with one executed path (planning methods)
  std::string output;        // plan file (-o) for full and composite
  std::string rollout_plot;  // PNG/SVG of the scene with the body along one executed path
  std::string learning_plot;  // PNG/SVG of SARSA's learning curve
  std::vector<std::string> perturb;  // KEY=VALUE: evaluate in a changed world (cmdp/eval/perturbation.hpp)
  std::vector<std::string> robust;   // KEY=LO,HI: plan over a spread of worlds (replaces the scene's robust block)
  std::vector<std::string> localize;  // KEY=LO,HI, step=S: find the fixture by touch (replaces the scene's localize block)
};

// The scene `args` plans in: loaded, with --robust's spread and --localize's ranges in place of the
// scene's own; args.plan resolved again with the scene's plan block under the flags. InputError for a
// bad item, --robust with a method that builds no transitions, or --localize with one that makes no plan.
cmdp::Scene planning_scene(RunArgs& args);

// Resolves the run-time settings of `args` (threads, progress, engine) and checks trials.
void prepare(RunArgs& args);

// The evaluation settings of a run: its trials, seed, threads, progress and pictures.
cmdp::EvaluationSettings eval_args(const RunArgs& args);

RunReport run_method(const cmdp::Scene& scene, RunArgs args);

}  // namespace cmdp_app
