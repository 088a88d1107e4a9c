#pragma once
// Helpers shared by the end-to-end tests.
#include "cmdp/baselines/waypoint.hpp"
#include "cmdp/eval/evaluate.hpp"

namespace cmdp_test {

// The default waypoint controller evaluated on the same trials as `opt`.
inline cmdp::Evaluation waypoint_baseline(const cmdp::Scene& scene, const cmdp::EvalOptions& opt) {
  const cmdp::Box2DSimulator sim(scene);
  const cmdp::WaypointPlan wp = cmdp::make_waypoint_plan(scene, sim);
  return cmdp::evaluate(scene, [&] { return std::make_unique<cmdp::WaypointController>(wp); }, opt, nullptr);
}

inline cmdp::EvalOptions trials(int n, std::uint64_t seed) {
  cmdp::EvalOptions eo;
  eo.trials = n;
  eo.seed = seed;
  eo.threads = 2;
  return eo;
}

}  // namespace cmdp_test
