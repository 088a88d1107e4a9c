#pragma once
// Runs one method on a scene (plan where it plans, then evaluate) and reports it as the JSON that
// `cmdp run --json` prints; shared by run, table and sweep.
#include <nlohmann/json.hpp>

#include <string>

#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"

namespace cmdp_app {

using json = nlohmann::ordered_json;

struct RunArgs {
  std::string scene = "peg_in_hole";
  std::string method = "full";  // full | composite | waypoint
  cmdp::PlanOptions plan;
  int trials = 500;
  bool json = false, engine_only = false, quiet = false;
  double waypoint_margin = 0.03, waypoint_arrive = 0.03;
  int waypoint_retry = 0;
  std::string plot;  // PNG/SVG of the value function with one executed path (planning methods)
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

json run_method(const cmdp::Scene& scene, RunArgs args);
void print_summary(const json& report);

}  // namespace cmdp_app
