#include "summary.hpp"

#include <cmath>
#include <cstdio>

#include "cmdp/mdp/persistence.hpp"

namespace cmdp_app {

void print_robust(const RunReport& r) {
  if (!r.localize.empty())
    std::printf("localize: the executor finds the fixture by touch among %zu candidates over %s\n",
                r.localize_candidates, ranges_text(r.localize.fixture).c_str());
  if (!r.robust.empty()) std::printf("robust: planned over worlds with %s\n", ranges_text(r.robust).c_str());
  if (!r.plan || r.plan->persistence_failures.empty()) return;
  const PlanSummary& p = *r.plan;
  std::string failed, scaled;
  for (std::size_t i = 0; i < p.persistence_failures.size(); ++i) {
    failed += (i ? ", " : "") + std::to_string(p.persistence_failures[i]);
    scaled += (i ? ", " : "") + std::to_string(p.persistence_trapped[i]);
  }
  std::printf("persistence rounds: failed rollouts %s (of %d each); rows scaled %s\n", failed.c_str(),
              cmdp::PersistenceOptions{}.trials, scaled.c_str());
}

void print_sizing(const json& z) {
  std::printf("sizing: %d rounds (%s); the final plan's own rollouts reached the goal in %llu of %llu "
              "(%.1f%%, 95%% %.1f-%.1f; target: lower bound %.3g) at %llu samples, M = %d\n",
              z["rounds"].get<int>(), z["stopped"].get<std::string>().c_str(),
              z["successes"].get<unsigned long long>(), z["trials"].get<unsigned long long>(),
              100 * z["estimate"].get<double>(), 100 * z["ci"][0].get<double>(), 100 * z["ci"][1].get<double>(),
              z["target"].get<double>(), z["samples"].get<unsigned long long>(), z["samples_per_action"].get<int>());
}

void print_summary(const RunReport& r) {
  std::printf("%s, %s", r.scene.c_str(), cmdp::to_string(r.method));
  if (r.plan) {
    const PlanSummary& p = *r.plan;
    const cmdp::PlanTiming& t = p.timing;
    std::printf(": %zu states, %zu actions, %.2fM simulator calls (%.2fM in the engine)\n", p.states,
                p.primitive_actions, p.stats.calls / 1e6, p.stats.engine_calls / 1e6);
    if (r.method == cmdp::Method::Composite) {
      std::printf("%zu surface points, %zu feedback options\n", p.surface_points, p.options);
      if (!p.refined.empty()) {
        std::string added;
        for (std::uint64_t n : p.refined) added += (added.empty() ? "" : ", ") + std::to_string(n);
        std::string reached;
        for (std::size_t i = 0; i < p.refine_successes.size(); ++i)
          reached += (i ? ", " : "") + std::to_string(p.refine_successes[i]) + "/" +
                     std::to_string(i < p.round_trials.size() ? p.round_trials[i] : p.refine_trials);
        std::printf("refinement: states added per round %s (%.1f s of the transitions%s); its rollouts reached the goal "
                    "in %s\n",
                    added.c_str(), t.refine_s, p.persistence_failures.empty() ? "" : ", persistence rounds included",
                    reached.c_str());
        if (const json z = cmdp::sizing_json(p.sizing_stopped, p.refine_successes, p.round_trials, r.options);
            !z.is_null())
          print_sizing(z);
      }
      if (!p.entry.empty()) {
        std::string added;
        for (std::uint64_t n : p.entry) added += (added.empty() ? "" : ", ") + std::to_string(n);
        std::printf("the plan had no way in, or its rollouts mostly failed: grown where the goal is entered, states "
                    "added per round %s\n", added.c_str());
      }
    }
    print_robust(r);
    if (r.method == cmdp::Method::Sarsa)
      std::printf("plan %.1f s (sampling %.1f, learning %.1f); %llu episodes, %llu reached the goal while learning "
                  "(%llu of the %llu from the start region)\n",
                  t.plan_s, t.sampling_s, t.transitions_s, static_cast<unsigned long long>(p.episodes),
                  static_cast<unsigned long long>(p.learning_successes),
                  static_cast<unsigned long long>(p.start_successes), static_cast<unsigned long long>(p.start_episodes));
    else
      std::printf("plan %.1f s (sampling %.1f, transitions %.1f, solve %.1f); value iteration %s after %d iterations\n",
                  t.plan_s, t.sampling_s, t.transitions_s, t.solve_s, cmdp::to_string(p.status), p.iterations);
  } else {
    std::printf(" (no planning)\n");
  }
  if (r.waypoint) {
    const cmdp::WaypointPlan& w = *r.waypoint;
    const cmdp::StateSpace& space = *w.space;
    const auto num = [](double v) {
      char b[32];
      std::snprintf(b, sizeof b, "%.4g", v);
      return std::string(b);
    };
    std::string pose, approach;
    for (int i = 0; i < space.dim(); ++i)
      pose += std::string(i ? ", " : "") + space.axis_name(i) + " " + num(w.waypoint[i]);
    for (int i = 0; i < space.twist_dim(); ++i)
      approach += std::string(i ? ", " : "") + num(w.approach[i]);
    std::printf("waypoint at %s, out of the goal along (%s)%s\n", pose.c_str(), approach.c_str(),
                w.retry_after > 0 ? (", retrying after " + std::to_string(w.retry_after) + " steps without progress").c_str()
                                  : "");
  }
  if (r.perturbation) {
    std::string what;
    for (const auto& [key, value] : r.perturbation->items()) what += (what.empty() ? "" : ", ") + key + " " + value;
    std::printf("evaluated in a perturbed world: %s\n", what.c_str());
  }
  if (r.evaluation) {
    const cmdp::Evaluation& e = r.evaluation->result;
    char steps[80] = "";  // of the successful trials: none without one
    if (e.successes > 0) std::snprintf(steps, sizeof steps, ", mean %.2f steps, median %.1f", e.mean_steps, e.median_steps);
    // Trials run in another engine than the plan's say so (the plan's figures are not its own then).
    const std::string in = r.evaluation_engine.empty() || r.evaluation_engine == r.engine
                               ? ""
                               : " in " + r.evaluation_engine + " (the plan made in " + r.engine + ")";
    std::printf("evaluation%s: %d/%d succeeded (%.1f%%, 95%% CI %.1f-%.1f%%)%s, %.1f s\n", in.c_str(), e.successes,
                e.trials, 100 * e.success_rate, 100 * e.ci_lo, 100 * e.ci_hi, steps, r.evaluation->seconds);
    // Failures the budget cut short are told apart from those going nowhere: a plan short of its
    // target for want of steps needs a longer budget (or a faster task), not a bigger plan.
    const int failures = e.trials - e.successes;
    if (failures > 0 && e.late_steps > 0)
      std::printf("of the %d failures, %d reached the goal within %d steps past the step budget%s\n", failures,
                  e.late_successes, e.late_steps,
                  2 * e.late_successes > failures ? ": the budget, not the plan, is what most of them lacked" : "");
    if (e.searches) std::printf("feedback-target searches: %llu\n", static_cast<unsigned long long>(e.searches));
  }
  if (!r.plot.empty()) std::printf("plot: %s\n", r.plot.c_str());
  if (!r.rollout_plot.empty()) std::printf("rollout plot: %s\n", r.rollout_plot.c_str());
  if (!r.learning_plot.empty()) std::printf("learning curve: %s\n", r.learning_plot.c_str());
  if (!r.plan_file.empty()) std::printf("plan file: %s\n", r.plan_file.c_str());
}

void print_plan(const RunReport& r, const std::string& path) {
  const PlanSummary& p = *r.plan;
  const cmdp::PlanTiming& t = p.timing;
  std::printf("%s, %s: %zu states (%zu in the goal), %zu actions, %zu options, %zu transitions, %.2fM simulator calls\n",
              r.scene.c_str(), cmdp::to_string(r.method), p.states, p.goal_states, p.primitive_actions, p.options,
              p.transitions, p.stats.calls / 1e6);
  std::printf("plan %.1f s (sampling %.1f, transitions %.1f, solve %.2f); value iteration %s\n", t.plan_s,
              t.sampling_s, t.transitions_s, t.solve_s, cmdp::to_string(p.status));
  print_robust(r);
  std::printf("plan file: %s\n", path.c_str());
}

void print_warnings(const std::vector<std::string>& warnings) {
  std::fflush(stdout);  // after the summary it qualifies
  for (const std::string& w : warnings) std::fprintf(stderr, "cmdp: warning: %s\n", w.c_str());
}

void print_warnings(const RunReport& r) {
  if (r.plan) print_warnings(r.plan->warnings);
}

}  // namespace cmdp_app
