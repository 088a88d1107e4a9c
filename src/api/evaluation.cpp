#include "cmdp/api/evaluation.hpp"

#include <chrono>
#include <memory>

#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/policy/mdp_policy.hpp"
#include "cmdp/progress.hpp"
#include "cmdp/viz/plots.hpp"

namespace cmdp {

void add_evaluation(RunReport& report, const Scene& scene, const Engine& engine,
                    const ControllerFactory& factory, const Plan* plan, const EvaluationSettings& a) {
  EvalOptions eo;
  eo.trials = a.trials;
  eo.seed = a.seed;
  eo.threads = a.threads;
  if (a.rollouts) eo.paths = &a.rollouts->paths;
  const auto t0 = std::chrono::steady_clock::now();
  Progress bar("evaluation", static_cast<std::uint64_t>(a.trials), a.progress);
  EvaluationReport e;
  e.result = evaluate(scene, engine, factory, eo, &bar);
  if (a.rollouts) a.rollouts->results = std::move(e.result.results);
  e.result.results.clear();
  bar.finish();
  e.seed = a.seed;
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report.evaluation = e;
  if (a.plot.empty() && a.rollout_plot.empty()) return;
  const auto simulator = engine.make_simulator();
  const auto noise = make_noise_model(scene);
  auto controller = factory();
  std::vector<Pose> path;
  const TrialResult trial = rollout(scene, *noise, *controller, *simulator, a.seed, 0, &path);
  std::string name = scene.name + ", " + to_string(report.method);
  if (plan) name += " (" + std::to_string(plan->mdp.num_states()) + " states)";
  PlotOptions po;
  if (!a.plot.empty()) {
    po.title = name + ": value, and evaluation trial 0";
    plot_value(a.plot, scene, plan->mdp, state_values(*plan), path, po);
    report.plot = a.plot;
  }
  if (!a.rollout_plot.empty()) {
    po.title = name + ": evaluation trial 0, " + (trial.success ? "reached the goal" : "failed");
    plot_rollout(a.rollout_plot, scene, path, po);
    report.rollout_plot = a.rollout_plot;
  }
}

std::optional<Perturbation> parse_perturb(const std::vector<std::string>& items) {
  if (items.empty()) return std::nullopt;
  const Perturbation p = parse_perturbation(items);  // checked even when it changes nothing
  if (p.empty()) return std::nullopt;
  return p;
}

void set_localization(Scene& scene, const std::vector<std::string>& items, const std::string& source) {
  if (items.size() == 1 && items[0] == "none") {
    scene.localize = {};
    return;
  }
  scene.localize = parse_localization(items, source);
  (void)localization_grid(scene, scene.localize, source);  // its size, and SE3's rule
}

Scene evaluation_world(const Scene& scene, const std::optional<Perturbation>& perturbation) {
  return perturbation ? perturbed(scene, *perturbation) : scene;
}

std::unique_ptr<Engine> trials_engine(const Scene& world, const PlanArtifact& art, const Engine& plan_engine,
                                      const std::string& name, const std::string& source, const std::string& file) {
  if (name.empty() || name == art.engine.name) return make_engine(world, art.engine, file);
  EngineOptions other;
  other.name = name;
  other.source = source;
  other.analytic_free_space = plan_engine.analytic_free_space();
  return make_engine(world, other);
}

RunReport evaluate_plan(const PlanArtifact& art, const EvaluateRequest& a) {
  if (a.trials < 1) throw InputError("cmdp", 0, "--trials must be at least 1");
  const Plan& plan = *art.plan;
  Scene believed = art.scene;  // what the executor believes, with --localize's ranges if given
  if (!a.localize.empty()) set_localization(believed, a.localize);
  const Scene& scene = believed;
  const auto engine = make_engine(scene, art.engine, a.file);
  RunReport out = plan_report(scene, *engine, plan.method, art.options, &plan);
  out.threads = art.provenance.threads;
  // The executor believes the plan's scene; the trials run in `world` (the same unless perturbed).
  out.perturbation = parse_perturb(a.perturb);
  const Scene world = evaluation_world(scene, out.perturbation);
  std::unique_ptr<Engine> world_engine;  // the plan's engine in a changed world, or another engine
  if ((!a.engine.empty() && a.engine != art.engine.name) || out.perturbation)
    world_engine = trials_engine(world, art, *engine, a.engine, a.engine_source, a.file);
  if (!a.engine.empty() && a.engine != art.engine.name) out.evaluation_engine = world_engine->info().name;
  out.plan_file = a.file;
  EvaluationSettings e;
  e.trials = a.trials;
  e.seed = a.seed ? *a.seed : art.options.seed;
  e.threads = resolve_threads(a.threads);
  e.progress = a.progress;
  e.plot = a.plot;
  e.rollouts = a.rollouts;
  add_evaluation(out, world, world_engine ? *world_engine : *engine,
                 [&] { return make_executor(scene, *engine, plan); }, &plan, e);
  return out;
}

}  // namespace cmdp
