#pragma once
// Describing a plan and solving it for another goal: what `cmdp info --json` and Python's
// Plan.describe() print (one serialiser), and `cmdp resolve` / Plan.resolve().
#include <string>

#include "cmdp/api/report.hpp"
#include "cmdp/artifact.hpp"

namespace cmdp {

// Counts, parameters, engine, goals, noise, provenance and digest of a plan (complete or not);
// `file` names where it is (its size is read from there; "" for a plan in memory: no file keys).
json describe_plan(const PlanArtifact& plan, const std::string& file);

// Solves the plan's stored transitions for another goal (a goal region of its scene by name, or
// lo,hi per axis of its space), in place; what `cmdp resolve --json` reports but the files.
json resolve_plan(PlanArtifact& plan, const std::string& goal, int threads);

}  // namespace cmdp
