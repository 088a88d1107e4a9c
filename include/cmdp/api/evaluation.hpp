#pragma once
// Evaluating a plan: the verb `cmdp evaluate`, `cmdp run` and Python's Plan.evaluate() call, with
// its world (perturbed or not), the executor's localization and the engine the trials run in.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cmdp/api/report.hpp"
#include "cmdp/artifact.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/eval/perturbation.hpp"

namespace cmdp {

// Every trial of an evaluation, kept: its result and its poses from the start to the end.
struct Rollouts {
  std::vector<TrialResult> results;
  std::vector<std::vector<Pose>> paths;
};

// How the trials of a report's evaluation run, and the pictures drawn of trial 0.
struct EvaluationSettings {
  int trials = 500;
  std::uint64_t seed = 0;
  int threads = 1;
  bool progress = false;
  std::string plot;          // value picture (needs a plan)
  std::string rollout_plot;  // rollout picture
  Rollouts* rollouts = nullptr;  // if set: every trial's result and poses (cmdp view)
};
// Evaluates the controllers `factory` makes into report.evaluation, and draws the pictures asked for.
void add_evaluation(RunReport& report, const Scene& scene, const Engine& engine, const ControllerFactory& factory,
                    const Plan* plan, const EvaluationSettings& settings);

// KEY=VALUE items parsed (InputError for a bad one), or nothing when there are none.
std::optional<Perturbation> parse_perturb(const std::vector<std::string>& items);
// The world the trials run in: `scene` changed by `perturbation`, or `scene` itself without one.
Scene evaluation_world(const Scene& scene, const std::optional<Perturbation>& perturbation);
// The engine the trials of `art`'s plan run in, in `world`: the plan's own as its file recorded it
// when `name` is empty or the plan's engine, else the registered engine of that name (InputError
// naming `source` if it is none for the world's space), taking free steps as `plan_engine` (the
// plan's) does. `file` names the plan in messages.
std::unique_ptr<Engine> trials_engine(const Scene& world, const PlanArtifact& art, const Engine& plan_engine,
                                      const std::string& name, const std::string& source, const std::string& file);
// scene.localize from KEY=LO,HI, step=S items ("none": no localization); InputError naming
// `source` for a bad item or grid.
void set_localization(Scene& scene, const std::vector<std::string>& items, const std::string& source = "--localize");

struct EvaluateRequest {
  std::string file;  // names the plan in messages and the report (not read)
  int trials = 500;
  std::optional<std::uint64_t> seed;  // none: the plan's
  int threads = 0;                    // 0: all cores
  bool progress = false;
  std::string plot;
  std::vector<std::string> perturb;   // KEY=VALUE: evaluate in a changed world
  std::vector<std::string> localize;  // KEY=LO,HI, step=S or none: in place of the plan's localization
  std::string engine;                 // the trials' engine by registry name; empty or the plan's: as recorded
  std::string engine_source = "--engine";  // where it was given, for messages
  Rollouts* rollouts = nullptr;       // if set: every trial kept (cmdp view)
};
// What `cmdp evaluate --json` reports on a complete plan.
RunReport evaluate_plan(const PlanArtifact& plan, const EvaluateRequest& request);

}  // namespace cmdp
