// Robust planning at full size (docs/robustness.md): a plan over a spread of worlds keeps working
// where the world differs from the nominal one.
#include <gtest/gtest.h>

#include "cmdp/engine/world.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/planner.hpp"
#include "test_support.hpp"

using namespace cmdp;

// The study's claim at full size (docs/robustness.md): where the hole is 0.05 (twice its play) from
// where the plan believes it and the friction is 2.5, the nominal plan jams in most trials and the
// robust one does not (100-step trials, so that the slower high-friction insertions are not counted
// as failures: what is measured is traps, not speed).
TEST(RobustPlanning, KeepsSucceedingWhereTheFixtureMovedAndTheFrictionRose) {
  const Scene nominal = load_scene("peg_in_hole");
  Scene robust = nominal;
  robust.robust = parse_world_spread({"shift_x=-0.05,0.05", "friction=0.1,2.5", "sigma=0.167,0.5"});
  PlanOptions po = default_options(Method::Composite);
  po.composite.refine_rounds = 2;  // the fixed rounds its figures were measured at (the default sizes itself)
  const auto engine = make_engine(nominal);
  const auto plain = make_plan(nominal, *engine, po, Method::Composite);
  const auto sturdy = make_plan(robust, *engine, po, Method::Composite);
  const Scene world = perturbed(nominal, parse_perturbation({"shift=0.05,0", "friction=2.5", "step_budget=100"}));
  const auto world_engine = make_engine(world);
  const EvalOptions eo = cmdp_test::trials(200, 0);
  const auto run = [&](const Scene& belief, const Plan& plan) {
    const auto belief_engine = make_engine(belief);
    return evaluate(world, *world_engine, [&] { return make_executor(belief, *belief_engine, plan); }, eo, nullptr);
  };
  const Evaluation a = run(nominal, *plain), b = run(robust, *sturdy);
  EXPECT_LT(a.success_rate, 0.7) << a.successes;
  EXPECT_GT(b.success_rate, 0.9) << b.successes;
  // And in the world as planned it loses at most 2 points (40-step trials).
  const EvalOptions nominal_trials = cmdp_test::trials(300, 1);
  const Evaluation c = cmdp_test::evaluate_plan(nominal, *plain, nominal_trials);
  const Evaluation d = evaluate(nominal, *engine, [&] { return make_executor(robust, *engine, *sturdy); }, nominal_trials,
                                nullptr);
  EXPECT_GE(d.success_rate, c.success_rate - 0.02) << d.successes << " vs " << c.successes;
}
