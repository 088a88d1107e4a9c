#include "run_method.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cmdp/artifact.hpp"
#include "cmdp/baselines/waypoint.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/progress.hpp"
#include "cmdp/viz/plots.hpp"

namespace cmdp_app {
namespace {
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
}  // namespace

int default_sims(const std::string& method) { return method == "composite" ? 8 : 24; }
std::size_t default_samples(const std::string& method) { return method == "composite" ? 5000 : 25000; }

void prepare(RunArgs& a) {
  a.plan.threads = cmdp::resolve_threads(a.plan.threads);
  a.engine.analytic_free_space = !a.engine_only;
  a.plan.progress = cmdp::Progress::wanted(a.quiet);
  if (a.trials < 1) throw cmdp::InputError("cmdp", 0, "--trials must be at least 1");
  if (a.plan.samples == 0) a.plan.samples = default_samples(a.method);
  if (a.plan.samples_per_action <= 0) a.plan.samples_per_action = default_sims(a.method);
}

json plan_report(const cmdp::Scene& scene, const cmdp::Engine& engine, const std::string& method,
                 const cmdp::PlanOptions& opt, const cmdp::Plan* plan) {
  const cmdp::PlanTiming timing = plan ? plan->timing : cmdp::PlanTiming{};
  json out;
  out["scene"] = scene.name;
  out["method"] = method;
  out["seed"] = opt.seed;
  out["threads"] = opt.threads;
  out["num_states"] = plan ? plan->mdp.num_states() : 0;
  out["num_goal_states"] = plan ? plan->mdp.num_goal_states() : 0;
  out["num_primitive_actions"] = plan ? plan->mdp.actions.size() : 0;
  out["num_options"] = plan ? plan->mdp.option_target.size() : 0;
  out["sim_calls"] = plan ? plan->stats.calls : 0;
  out["engine_calls"] = plan ? plan->stats.engine_calls : 0;
  out["engine_only"] = !engine.analytic_free_space();
  out["samples"] = plan ? opt.samples : 0;
  out["samples_per_action"] = plan ? opt.samples_per_action : 0;
  out["num_transitions"] = plan ? plan->mdp.num_outcomes() : 0;
  out["mdp_bytes"] = plan ? plan->mdp.bytes() : 0;
  if (plan && plan->method == "sarsa") {
    out["sarsa"] = {{"budget_sim_calls", plan->stats.calls},
                    {"episodes", plan->episodes},
                    {"learning_successes", plan->learning_successes},
                    {"learning_curve", plan->learning_curve},
                    {"alpha", opt.sarsa.alpha},
                    {"epsilon", opt.sarsa.epsilon},
                    {"initial_q", opt.sarsa.initial_q}};
  }
  if (plan && plan->method == "composite") {
    const auto& cp = opt.composite;
    out["num_surface_points"] = plan->composite.surface_points;
    out["composite"] = {{"depth", cp.depth},
                        {"contact_test", cmdp::to_string(cp.test)},
                        {"accepted_coerced", plan->accepted_coerced},
                        {"accepted_probe", plan->accepted_probe},
                        {"decimated", plan->decimated},
                        {"dropped_rows", plan->composite.dropped_rows},
                        {"tau", cmdp::to_string(cp.tau)},
                        {"refine_rounds", cp.refine_rounds},
                        {"refined_states", plan->refined},
                        {"refine_s", timing.refine_s}};
  }
  out["timing"] = {{"sampling_s", timing.sampling_s},
                   {"transitions_s", timing.transitions_s},
                   {"solve_s", timing.solve_s},
                   {"plan_s", timing.plan_s}};
  if (plan) {
    out["solve"] = {{"status", cmdp::to_string(plan->solution.status)},
                    {"iterations", plan->solution.iterations},
                    {"residual", plan->solution.residual}};
  } else {
    out["solve"] = {{"status", "none"}, {"iterations", 0}, {"residual", 0.0}};
  }
  return out;
}

void add_evaluation(json& out, const cmdp::Scene& scene, const cmdp::Engine& engine,
                    const cmdp::ControllerFactory& factory, const cmdp::Plan* plan, const EvalArgs& a) {
  cmdp::EvalOptions eo;
  eo.trials = a.trials;
  eo.seed = a.seed;
  eo.threads = a.threads;
  const auto t0 = std::chrono::steady_clock::now();
  cmdp::Progress bar("evaluation", static_cast<std::uint64_t>(a.trials), a.progress);
  const cmdp::Evaluation ev = cmdp::evaluate(scene, engine, factory, eo, &bar);
  bar.finish();
  out["timing"]["evaluate_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  json goals = json::object();
  for (std::size_t g = 0; g < scene.goals.size(); ++g) goals[scene.goals[g].name] = ev.goal_counts[g];
  out["evaluation"] = {{"trials", ev.trials},
                       {"seed", a.seed},
                       {"successes", ev.successes},
                       {"success_rate", ev.success_rate},
                       {"success_ci95", {ev.ci_lo, ev.ci_hi}},
                       {"mean_steps", number_or_null(ev.mean_steps)},
                       {"median_steps", number_or_null(ev.median_steps)},
                       {"goal_counts", goals},
                       {"feedback_searches", ev.searches}};
  if (a.plot.empty() && a.rollout_plot.empty()) return;
  const auto simulator = engine.make_simulator();
  cmdp::Simulator& sim = *simulator;
  const auto noise = cmdp::make_noise_model(scene);
  auto controller = factory();
  std::vector<cmdp::Pose> path;
  const cmdp::TrialResult trial = cmdp::rollout(scene, *noise, *controller, sim, a.seed, 0, &path);
  std::string name = scene.name + ", " + out["method"].get<std::string>();
  if (plan) name += " (" + std::to_string(plan->mdp.num_states()) + " states)";
  cmdp::PlotOptions po;
  if (!a.plot.empty()) {
    po.title = name + ": value, and evaluation trial 0";
    cmdp::plot_value(a.plot, scene, plan->mdp, plan->solution, path, po);
    out["plot"] = a.plot;
  }
  if (!a.rollout_plot.empty()) {
    po.title = name + ": evaluation trial 0, " + (trial.success ? "reached the goal" : "failed");
    cmdp::plot_rollout(a.rollout_plot, scene, path, po);
    out["rollout_plot"] = a.rollout_plot;
  }
}

EvalArgs eval_args(const RunArgs& a) {
  EvalArgs e;
  e.trials = a.trials;
  e.seed = a.plan.seed;
  e.threads = a.plan.threads;
  e.progress = a.plan.progress;
  e.plot = a.plot;
  e.rollout_plot = a.rollout_plot;
  return e;
}

void check_output_directory(const std::string& path) {
  const std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
  if (!std::filesystem::is_directory(dir))
    throw cmdp::InputError(path, 0, "cannot write here: directory " + dir.string() + " does not exist");
}

json run_method(const cmdp::Scene& scene, RunArgs a) {
  prepare(a);
  for (const std::string* out : {&a.output, &a.plot, &a.rollout_plot})
    if (!out->empty()) check_output_directory(*out);
  if (!a.plot.empty() && a.method == "waypoint")
    throw cmdp::InputError("cmdp", 0, "--plot draws a plan's value function: use it with full, composite or sarsa");

  const auto engine = cmdp::make_box2d_engine(scene, a.engine);
  std::unique_ptr<cmdp::Plan> plan;
  cmdp::ControllerFactory factory;
  if (a.method == "full" || a.method == "composite" || a.method == "sarsa") {
    plan = a.method == "full"        ? cmdp::plan_full(scene, *engine, a.plan)
           : a.method == "composite" ? cmdp::plan_composite(scene, *engine, a.plan)
                                     : cmdp::plan_sarsa(scene, *engine, a.plan);
    factory = [&] { return cmdp::make_executor(scene, *engine, *plan); };
  } else if (a.method == "waypoint") {
    cmdp::WaypointPlan wp = cmdp::make_waypoint_plan(scene, *engine->make_checker(), -1, a.waypoint_margin);
    wp.arrive = a.waypoint_arrive;
    wp.retry_after = a.waypoint_retry;
    factory = [wp] { return std::make_unique<cmdp::WaypointController>(wp); };
  } else {
    throw cmdp::InputError("cmdp", 0, "--method must be full, composite, sarsa or waypoint, got '" + a.method + "'");
  }
  if (!a.output.empty()) {
    if (!plan || plan->method == "sarsa") throw cmdp::InputError("cmdp", 0, "-o writes a plan file: use it with full or composite");
    cmdp::write_plan_file(a.output, scene, engine->info(), a.plan, *plan, provenance(a.plan.threads));
  }
  json out = plan_report(scene, *engine, a.method, a.plan, plan.get());
  add_evaluation(out, scene, *engine, factory, plan.get(), eval_args(a));
  if (!a.output.empty()) out["plan_file"] = a.output;
  return out;
}

cmdp::Provenance provenance(int threads) {
  cmdp::Provenance p;
  p.cmdp_version = CMDP_VERSION;
  p.git_revision = CMDP_GIT_REVISION;
  p.threads = threads;
  return p;
}

void print_summary(const json& r) {
  const auto& e = r["evaluation"];
  const auto& t = r["timing"];
  const bool planned = r["num_states"].get<std::size_t>() > 0;
  std::printf("%s, %s", r["scene"].get<std::string>().c_str(), r["method"].get<std::string>().c_str());
  if (planned) {
    std::printf(": %zu states, %zu actions, %.2fM simulator calls (%.2fM in Box2D)\n", r["num_states"].get<std::size_t>(),
                r["num_primitive_actions"].get<std::size_t>(), r["sim_calls"].get<double>() / 1e6,
                r["engine_calls"].get<double>() / 1e6);
    if (r.contains("num_surface_points"))
      std::printf("%zu surface points, %zu feedback options\n", r["num_surface_points"].get<std::size_t>(),
                  r["num_options"].get<std::size_t>());
    if (r.contains("composite") && !r["composite"]["refined_states"].empty()) {
      std::string added;
      for (const auto& n : r["composite"]["refined_states"]) added += (added.empty() ? "" : ", ") + std::to_string(n.get<std::uint64_t>());
      std::printf("refinement: states added per round %s (%.1f s of the transitions)\n", added.c_str(),
                  r["composite"]["refine_s"].get<double>());
    }
    std::printf("plan %.1f s (sampling %.1f, transitions %.1f, solve %.1f); value iteration %s after %d iterations\n",
                t["plan_s"].get<double>(), t["sampling_s"].get<double>(), t["transitions_s"].get<double>(),
                t["solve_s"].get<double>(), r["solve"]["status"].get<std::string>().c_str(),
                r["solve"]["iterations"].get<int>());
  } else {
    std::printf(" (no planning)\n");
  }
  const double mean = e["mean_steps"].is_null() ? NAN : e["mean_steps"].get<double>();
  const double median = e["median_steps"].is_null() ? NAN : e["median_steps"].get<double>();
  std::printf("evaluation: %d/%d succeeded (%.1f%%, 95%% CI %.1f-%.1f%%), mean %.2f steps, median %.1f, %.1f s\n",
              e["successes"].get<int>(), e["trials"].get<int>(), 100 * e["success_rate"].get<double>(),
              100 * e["success_ci95"][0].get<double>(), 100 * e["success_ci95"][1].get<double>(), mean, median,
              t["evaluate_s"].get<double>());
  if (e["feedback_searches"].get<std::uint64_t>())
    std::printf("feedback-target searches: %llu\n",
                static_cast<unsigned long long>(e["feedback_searches"].get<std::uint64_t>()));
  if (r.contains("plot")) std::printf("plot: %s\n", r["plot"].get<std::string>().c_str());
  if (r.contains("rollout_plot")) std::printf("rollout plot: %s\n", r["rollout_plot"].get<std::string>().c_str());
  if (r.contains("plan_file")) std::printf("plan file: %s\n", r["plan_file"].get<std::string>().c_str());
}

}  // namespace cmdp_app
