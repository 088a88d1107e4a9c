#include "run_method.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "cmdp/artifact.hpp"
#include "cmdp/baselines/waypoint.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/progress.hpp"
#include "cmdp/viz/plots.hpp"

namespace cmdp_app {

void prepare(RunArgs& a) {
  a.settings.threads = cmdp::resolve_threads(a.settings.threads);
  a.engine.analytic_free_space = !a.engine_only;
  a.settings.progress = cmdp::Progress::wanted(a.quiet);
  if (a.trials < 1) throw cmdp::InputError("cmdp", 0, "--trials must be at least 1");
}

cmdp::Scene planning_scene(RunArgs& a) {
  cmdp::Scene scene = cmdp::load_scene(a.scene);
  a.plan = a.flags.resolve(a.method, true, &scene);
  if (!a.localize.empty()) {
    if (!cmdp::plans(a.method))
      throw cmdp::InputError("--localize", 0, "finds the fixture for a plan's executor: use it with full, composite or sarsa");
    set_localization(scene, a.localize);
  }
  if (a.robust.empty()) return scene;
  if (!cmdp::builds_transitions(a.method))
    throw cmdp::InputError("--robust", 0, "plans over a spread of worlds: use it with full or composite");
  scene.robust = cmdp::parse_world_spread(a.robust);
  cmdp::check_spread(scene, scene.robust, "--robust");
  return scene;
}

cmdp::EvaluationSettings eval_args(const RunArgs& a) {
  cmdp::EvaluationSettings e;
  e.trials = a.trials;
  e.seed = a.plan.seed;
  e.threads = a.settings.threads;
  e.progress = a.settings.progress;
  e.plot = a.plot;
  e.rollout_plot = a.rollout_plot;
  return e;
}

RunReport run_method(const cmdp::Scene& scene, RunArgs a) {
  prepare(a);
  for (const std::string* out : {&a.output, &a.plot, &a.rollout_plot, &a.learning_plot})
    if (!out->empty()) check_output_directory(*out);
  if (!a.plot.empty() && !cmdp::plans(a.method))
    throw cmdp::InputError("cmdp", 0, "--plot draws a plan's value function: use it with full, composite or sarsa");
  if (!a.learning_plot.empty() && a.method != cmdp::Method::Sarsa)
    throw cmdp::InputError("cmdp", 0, "--plot-learning draws SARSA's learning curve: use it with --method sarsa");
  if (!a.output.empty() && !cmdp::builds_transitions(a.method))
    throw cmdp::InputError("cmdp", 0, "-o writes a plan file: use it with full or composite");
  if (!a.output.empty()) cmdp::check_plan_output(a.output);
  const std::optional<cmdp::Perturbation> perturbation = parse_perturb(a.perturb);
  const cmdp::Scene world = evaluation_world(scene, perturbation);

  const auto engine = cmdp::make_engine(scene, a.engine);
  std::unique_ptr<cmdp::Plan> plan;
  std::optional<cmdp::WaypointPlan> waypoint;
  cmdp::ControllerFactory factory;
  if (cmdp::plans(a.method)) {
    plan = cmdp::make_plan(scene, *engine, a.plan, a.method, a.settings);
    factory = [&] { return cmdp::make_executor(scene, *engine, *plan); };
  } else {
    cmdp::WaypointPlan wp = cmdp::make_waypoint_plan(scene, *engine->make_checker(), -1, a.waypoint_margin);
    wp.arrive = a.waypoint_arrive;
    wp.retry_after = a.waypoint_retry;
    waypoint = wp;
    factory = [wp] { return std::make_unique<cmdp::WaypointController>(wp); };
  }
  if (!a.output.empty()) cmdp::write_plan_file(a.output, scene, engine->info(), a.plan, *plan, provenance(a.settings.threads));
  RunReport report = plan_report(scene, *engine, a.method, a.plan, plan.get());
  report.threads = a.settings.threads;
  print_warnings(report);
  if (!plan) report.waypoint = waypoint;
  report.perturbation = perturbation;
  // The controller believes `scene`; the trials run in `world` (the same scene unless perturbed), in
  // the plan's engine as it was set for the plan (as cmdp evaluate runs a plan file's).
  const auto world_engine = perturbation ? cmdp::make_engine(world, engine->info(), "cmdp run") : nullptr;
  add_evaluation(report, world, world_engine ? *world_engine : *engine, factory, plan.get(), eval_args(a));
  report.plan_file = a.output;
  if (!a.learning_plot.empty()) {
    cmdp::PlotOptions po;
    po.title = scene.name + ", SARSA: learning curve (" + std::to_string(plan->sarsa.episodes) + " episodes, " +
               std::to_string(plan->sarsa.steps) + " simulator steps)";
    cmdp::plot_learning(a.learning_plot, plan->sarsa.curve, po);
    report.learning_plot = a.learning_plot;
  }
  return report;
}

}  // namespace cmdp_app
