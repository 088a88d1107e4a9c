#pragma once
// Helpers shared by the end-to-end tests.
#include <atomic>

#include "cmdp/baselines/waypoint.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/planner.hpp"

namespace cmdp_test {

// The default waypoint controller evaluated on the same trials as `opt`.
inline cmdp::Evaluation waypoint_baseline(const cmdp::Scene& scene, const cmdp::EvalOptions& opt) {
  const auto engine = cmdp::make_engine(scene);
  const cmdp::WaypointPlan wp = cmdp::make_waypoint_plan(scene, *engine->make_checker());
  return cmdp::evaluate(scene, *engine, [&] { return std::make_unique<cmdp::WaypointController>(wp); }, opt, nullptr);
}

inline cmdp::RunSettings threads(int n) {
  cmdp::RunSettings r;
  r.threads = n;
  return r;
}

// A build that saves to and loads from `journal`, stopped when *stop turns true.
inline cmdp::RunSettings journalled(cmdp::RowJournal* journal, const std::atomic<bool>* stop, int n = 0) {
  cmdp::RunSettings r = threads(n);
  r.journal = journal;
  r.stop = stop;
  return r;
}

inline cmdp::EvalOptions trials(int n, std::uint64_t seed) {
  cmdp::EvalOptions eo;
  eo.trials = n;
  eo.seed = seed;
  eo.threads = 2;
  return eo;
}

// The end-to-end tests' planning options: `samples` states, M = 8 outcomes per action (on all cores:
// RunSettings' default).
inline cmdp::PlanOptions plan_options(std::size_t samples, std::uint64_t seed) {
  cmdp::PlanOptions po;
  po.samples = samples;
  po.samples_per_action = 8;
  po.seed = seed;
  return po;
}

// The same with `refine_rounds` rounds of the composite MDP's refinement.
inline cmdp::PlanOptions plan_options(std::size_t samples, std::uint64_t seed, int refine_rounds) {
  cmdp::PlanOptions po = plan_options(samples, seed);
  po.composite.refine_rounds = refine_rounds;
  return po;
}

// Always the same command: what follows is then the physics (and the noise) alone.
class ConstantController final : public cmdp::Controller {
 public:
  explicit ConstantController(const cmdp::Twist& u) : u_(u) {}
  cmdp::Twist act(const cmdp::Pose&) override { return u_; }

 private:
  cmdp::Twist u_;
};

// A plan's own executor evaluated on the trials of `opt`.
inline cmdp::Evaluation evaluate_plan(const cmdp::Scene& scene, const cmdp::Plan& plan, const cmdp::EvalOptions& opt) {
  const auto engine = cmdp::make_engine(scene);
  return cmdp::evaluate(scene, *engine, [&] { return cmdp::make_executor(scene, *engine, plan); }, opt, nullptr);
}

}  // namespace cmdp_test
