// The paper's Table I: the waypoint controller (the paper's, and with retries: the best simple
// controller), full MDP (25000), composite MDP (5000, 2 sigma) as the paper ran it and as cmdp runs
// it, the full MDP with every step in the engine (as the paper ran it), and SARSA at the full MDP's
// simulator budget (plain, as the paper, and with cmdp's learning aids), all on the same trials.
#include <algorithm>
#include <cstdio>

#include "cmdp/scene.hpp"
#include "experiments.hpp"
#include "output.hpp"

namespace cmdp_app {

RunArgs ExperimentArgs::for_method(cmdp::Method method, const cmdp::Scene& scene) const {
  RunArgs r = run;
  r.method = method;
  r.plan = flags.resolve(method, false, &scene);
  return r;
}

int run_table(const TableArgs& a) {
  using cmdp::Method;
  const cmdp::Scene scene = cmdp::load_scene(a.base.run.scene);
  if (!a.plots.empty()) make_plot_dir(a.plots);
  struct Row {
    std::string label;
    Method method;
    std::size_t samples;
    bool engine_only;
    bool as_paper = false;  // composite: no refinement, nearest-state outcomes; SARSA: plain
    int retry = 0;          // waypoint: back off after this many steps without progress
  };
  std::vector<Row> rows = {
      {"Waypoint controller", Method::Waypoint, 0, false},
      {"Waypoint controller, retrying after a stall (not in the paper)", Method::Waypoint, 0, false, false, 2},
      {"Full MDP", Method::Full, 25000, false},
      {"Full MDP, engine only", Method::Full, 25000, true},
      {"Composite MDP (2-sigma), as the paper (nearest state, no refinement)", Method::Composite, 5000, false, true},
      {"Composite MDP (2-sigma), cmdp (k-nearest outcomes, refined)", Method::Composite, 5000, false},
      {"SARSA (equal simulator budget), plain as the paper", Method::Sarsa, 25000, false, true},
      {"SARSA (equal simulator budget), exploring starts, traces, decaying epsilon", Method::Sarsa, 25000, false}};
  rows.erase(std::remove_if(rows.begin(), rows.end(),
                            [&](const Row& r) {
                              return (a.skip_sarsa && r.method == Method::Sarsa) || (a.skip_engine_only && r.engine_only);
                            }),
             rows.end());
  std::vector<RunReport> reports;
  std::string md = "| Method | # Samples | Computation time (s) | % Success (95% CI) | Mean solution length (steps) |\n"
                   "|---|---|---|---|---|\n";
  std::string csv = "method,samples,plan_s,success_rate,ci_lo,ci_hi,mean_steps,num_states,sim_calls,engine_calls\n";
  for (const Row& row : rows) {
    RunArgs r = a.base.for_method(row.method, scene);
    r.engine_only = row.engine_only;
    // The paper's sizes, unless the scene's plan block (or --full-samples) gives the method its own.
    const bool scene_sized = std::any_of(scene.plan_defaults.begin(), scene.plan_defaults.end(), [&](const auto& d) {
      return d.method == row.method && d.name == "samples";
    });
    if (row.method == Method::Full && a.full_samples) r.plan.samples = a.full_samples;
    else if (row.samples && !scene_sized) r.plan.samples = row.samples;
    if (row.as_paper && row.method == Method::Composite) {
      r.plan.composite.refine_rounds = 0;
      r.plan.composite.entry_rounds = 0;  // nor states grown where the goal is entered (ours too)
      r.plan.composite.assign_k = 1;
    }
    if (row.as_paper && row.method == Method::Sarsa) r.plan.sarsa = cmdp::plain_sarsa(r.plan.sarsa);
    if (row.retry) {
      r.waypoint_retry = row.retry;  // the tuned retry setting (docs/reproducing-the-paper.md)
      r.waypoint_arrive = 0.05;
    }
    r.plan.composite.depth = 2.0;
    if (!a.plots.empty()) {
      const std::string stem = a.plots + "/" + scene.name + "_" + cmdp::to_string(row.method) +
                               (row.engine_only ? "_engine_only" : "") + (row.as_paper ? "_as_paper" : "") +
                               (row.retry ? "_retry" : "");
      if (cmdp::plans(row.method)) r.plot = stem + "_value.png";
      r.rollout_plot = stem + "_rollout.png";
      if (row.method == Method::Sarsa) r.learning_plot = stem + "_learning.png";
    }
    std::fprintf(stderr, "table: %s ...\n", row.label.c_str());
    RunReport rep = run_method(scene, r);
    rep.label = row.label;
    const cmdp::Evaluation& e = rep.evaluation->result;
    char line[512];
    std::snprintf(line, sizeof line, "| %s | %s | %.1f | %.1f (%.1f-%.1f) | %s |\n", row.label.c_str(),
                  row.samples ? std::to_string(r.plan.samples).c_str() : "-", rep.plan_s(), 100 * e.success_rate,
                  100 * e.ci_lo, 100 * e.ci_hi, e.successes ? csv_number(e.mean_steps).c_str() : "-");
    md += line;
    const cmdp::SimStats stats = rep.plan ? rep.plan->stats : cmdp::SimStats{};
    csv += "\"" + row.label + "\"," + std::to_string(row.samples ? r.plan.samples : 0) + "," + csv_number(rep.plan_s()) + "," +
           csv_number(e.success_rate) + "," + csv_number(e.ci_lo) + "," + csv_number(e.ci_hi) + "," +
           csv_number(e.mean_steps) + "," + std::to_string(rep.states()) + "," + std::to_string(stats.calls) + "," +
           std::to_string(stats.engine_calls) + "\n";
    reports.push_back(std::move(rep));
  }
  std::printf("%s", md.c_str());
  const std::string prefix = a.out.empty() ? "table_" + scene.name : a.out;
  write_reports(prefix + ".json", reports);
  write_text(prefix + ".csv", csv);
  write_text(prefix + ".md", md);
  std::fprintf(stderr, "wrote %s.md, %s.json and %s.csv\n", prefix.c_str(), prefix.c_str(), prefix.c_str());
  return 0;
}

}  // namespace cmdp_app
