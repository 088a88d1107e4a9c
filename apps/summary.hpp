#pragma once
// The command line's human-readable summaries of a report (--json prints cmdp::to_json instead).
#include <string>

#include "cmdp/api/report.hpp"

namespace cmdp_app {

using cmdp::json;
using cmdp::RunReport;
using cmdp::PlanSummary;
using cmdp::EvaluationReport;
using cmdp::to_json;
using cmdp::plan_report;
using cmdp::summarize;
using cmdp::parameters_json;

// The lines saying what a robust plan was built over and what its persistence rounds found (none
// for other plans).
void print_robust(const RunReport& report);
// Adaptive sizing's line (cmdp::sizing_json's object): rounds, why they ended, the final estimate.
void print_sizing(const json& sizing);
// Of a run (plan and evaluation), of a plan file just written.
void print_summary(const RunReport& report);
void print_plan(const RunReport& report, const std::string& path);
// The plan's warnings (a plan without a way into the goal), on stderr whatever --quiet and --json say.
void print_warnings(const std::vector<std::string>& warnings);
void print_warnings(const RunReport& report);

}  // namespace cmdp_app
