#pragma once
// Runs one method on a scene (plan where it plans, then evaluate) and reports it; shared by run,
// plan, evaluate and the experiments.
#include <string>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"
#include "parameter_flags.hpp"
#include "report.hpp"

namespace cmdp_app {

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

// scene.localize from --localize's items ("none": no localization); InputError naming `source` for a
// bad item or grid.
void set_localization(cmdp::Scene& scene, const std::vector<std::string>& items,
                      const std::string& source = "--localize");

// Resolves the run-time settings of `args` (threads, progress, engine) and checks trials.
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

// The world the trials run in: `scene` changed by `perturbation`, or `scene` itself without one.
cmdp::Scene evaluation_world(const cmdp::Scene& scene, const std::optional<cmdp::Perturbation>& perturbation);
// The --perturb items parsed (InputError for a bad one), or nothing when there are none.
std::optional<cmdp::Perturbation> parse_perturb(const std::vector<std::string>& items);

// Evaluates the controllers `factory` makes into report.evaluation, and draws the pictures asked for.
void add_evaluation(RunReport& report, const cmdp::Scene& scene, const cmdp::Engine& engine,
                    const cmdp::ControllerFactory& factory, const cmdp::Plan* plan, const EvalArgs& args);

// An InputError (before any work) if the directory `path` would be written to does not exist.
void check_output_directory(const std::string& path);

// This build's version and revision, for plan files.
cmdp::Provenance provenance(int threads);

RunReport run_method(const cmdp::Scene& scene, RunArgs args);

}  // namespace cmdp_app
