#include "run_method.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "cmdp/baselines/waypoint.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/progress.hpp"
#include "cmdp/viz/value_plot.hpp"

namespace cmdp_app {
namespace {
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
}  // namespace

int default_sims(const std::string& method) { return method == "composite" ? 12 : 24; }
std::size_t default_samples(const std::string& method) { return method == "composite" ? 5000 : 25000; }

json run_method(const cmdp::Scene& scene, RunArgs a) {
  a.plan.threads = cmdp::resolve_threads(a.plan.threads);
  a.plan.sim.analytic_free_space = !a.engine_only;
  a.plan.progress = cmdp::Progress::wanted(a.quiet);
  if (a.trials < 1) throw cmdp::InputError("cmdp", 0, "--trials must be at least 1");
  if (a.plan.samples == 0) a.plan.samples = default_samples(a.method);
  if (!a.plot.empty() && a.method == "waypoint")
    throw cmdp::InputError("cmdp", 0, "--plot draws a plan's value function: use it with full, composite or sarsa");
  if (a.plan.samples_per_action <= 0) a.plan.samples_per_action = default_sims(a.method);

  std::unique_ptr<cmdp::Plan> plan;
  cmdp::ControllerFactory factory;
  if (a.method == "full" || a.method == "composite" || a.method == "sarsa") {
    plan = a.method == "full"        ? cmdp::plan_full(scene, a.plan)
           : a.method == "composite" ? cmdp::plan_composite(scene, a.plan)
                                     : cmdp::plan_sarsa(scene, a.plan);
    factory = [&] { return cmdp::make_executor(scene, *plan); };
  } else if (a.method == "waypoint") {
    const cmdp::Box2DSimulator sim(scene);
    cmdp::WaypointPlan wp = cmdp::make_waypoint_plan(scene, sim, -1, a.waypoint_margin);
    wp.arrive = a.waypoint_arrive;
    wp.retry_after = a.waypoint_retry;
    factory = [wp] { return std::make_unique<cmdp::WaypointController>(wp); };
  } else {
    throw cmdp::InputError("cmdp", 0, "--method must be full, composite, sarsa or waypoint, got '" + a.method + "'");
  }

  cmdp::EvalOptions eo;
  eo.trials = a.trials;
  eo.seed = a.plan.seed;
  eo.threads = a.plan.threads;
  eo.sim = a.plan.sim;
  const auto t0 = std::chrono::steady_clock::now();
  cmdp::Progress bar("evaluation", static_cast<std::uint64_t>(a.trials), a.plan.progress);
  const cmdp::Evaluation ev = cmdp::evaluate(scene, factory, eo, &bar);
  bar.finish();
  const double evaluate_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const cmdp::PlanTiming timing = plan ? plan->timing : cmdp::PlanTiming{};
  json out;
  out["scene"] = scene.name;
  out["method"] = a.method;
  out["seed"] = a.plan.seed;
  out["threads"] = a.plan.threads;
  out["num_states"] = plan ? plan->mdp.num_states() : 0;
  out["num_primitive_actions"] = plan ? plan->mdp.actions.size() : 0;
  out["num_options"] = plan ? plan->mdp.option_target.size() : 0;
  out["sim_calls"] = plan ? plan->stats.calls : 0;
  out["engine_calls"] = plan ? plan->stats.engine_calls : 0;
  out["engine_only"] = a.engine_only;
  out["samples"] = plan ? a.plan.samples : 0;
  out["samples_per_action"] = plan ? a.plan.samples_per_action : 0;
  out["num_transitions"] = plan ? plan->mdp.num_outcomes() : 0;
  out["mdp_bytes"] = plan ? plan->mdp.bytes() : 0;
  if (plan && plan->method == "sarsa") {
    out["sarsa"] = {{"budget_sim_calls", plan->stats.calls},
                    {"episodes", plan->episodes},
                    {"learning_successes", plan->learning_successes},
                    {"learning_curve", plan->learning_curve},
                    {"alpha", a.plan.sarsa.alpha},
                    {"epsilon", a.plan.sarsa.epsilon},
                    {"initial_q", a.plan.sarsa.initial_q}};
  }
  if (plan && plan->method == "composite") {
    const auto& cp = a.plan.composite;
    out["num_surface_points"] = plan->composite.surface_points;
    out["composite"] = {{"depth", cp.depth},
                        {"contact_test", cmdp::to_string(cp.test)},
                        {"accepted_coerced", plan->accepted_coerced},
                        {"accepted_probe", plan->accepted_probe},
                        {"decimated", plan->decimated},
                        {"dropped_rows", plan->composite.dropped_rows},
                        {"tau", cmdp::to_string(cp.tau)}};
  }
  out["timing"] = {{"sampling_s", timing.sampling_s},
                   {"transitions_s", timing.transitions_s},
                   {"solve_s", timing.solve_s},
                   {"plan_s", timing.plan_s},
                   {"evaluate_s", evaluate_s}};
  if (plan) {
    out["solve"] = {{"status", cmdp::to_string(plan->solution.status)},
                    {"iterations", plan->solution.iterations},
                    {"residual", plan->solution.residual}};
  } else {
    out["solve"] = {{"status", "none"}, {"iterations", 0}, {"residual", 0.0}};
  }
  json goals = json::object();
  for (std::size_t g = 0; g < scene.goals.size(); ++g) goals[scene.goals[g].name] = ev.goal_counts[g];
  out["evaluation"] = {{"trials", ev.trials},
                       {"successes", ev.successes},
                       {"success_rate", ev.success_rate},
                       {"success_ci95", {ev.ci_lo, ev.ci_hi}},
                       {"mean_steps", number_or_null(ev.mean_steps)},
                       {"median_steps", number_or_null(ev.median_steps)},
                       {"goal_counts", goals},
                       {"feedback_searches", ev.searches}};
  if (!a.plot.empty()) {
    cmdp::Box2DSimulator sim(scene, a.plan.sim);
    const auto noise = cmdp::make_noise_model(scene);
    auto controller = factory();
    std::vector<cmdp::Pose> path;
    cmdp::rollout(scene, *noise, *controller, sim, a.plan.seed, 0, &path);
    cmdp::PlotOptions po;
    po.title = scene.name + ", " + a.method + " (" + std::to_string(plan->mdp.num_states()) +
               " states): value, and evaluation trial 0";
    cmdp::plot_value(a.plot, scene, plan->mdp, plan->solution, path, po);
    out["plot"] = a.plot;
  }
  return out;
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
}

}  // namespace cmdp_app
