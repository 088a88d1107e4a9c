// Time, not calls, for SE3 (issue 34; the SE2 test is tests/policy/runtime.cpp): a peg_in_hole_3d
// plan measured at 1, 10 and 100 times its rate reaches the goal as often as at its own rate.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/planner.hpp"
#include "loop_rate.hpp"
#include "test_support.hpp"

using namespace cmdp;

TEST(LoopRate3d, AnyLoopRateKeepsThePlansSuccess) {
  const Scene scene = load_scene("peg_in_hole_3d");
  const auto engine = make_engine(scene);
  PlanOptions po = cmdp_test::plan_options(300, 0, 2);
  po.samples_per_action = 4;
  po.composite.entry_rounds = 0;  // the sizes of its figures, planned before plans grew (their test: tests/mdp/entry_states.cpp)
  const auto plan = make_plan(scene, *engine, po, Method::Composite, cmdp_test::threads(2));
  const std::string file = (std::filesystem::temp_directory_path() / "cmdp_loop_rate_3d.h5").string();
  write_plan_file(file, scene, engine->info(), po, *plan, {});
  PlanRuntime runtime(file);
  constexpr int kTrials = 40;
  const Evaluation ev = cmdp_test::evaluate_plan(scene, *plan, cmdp_test::trials(kTrials, 0));
  const cmdp_test::LoopResult one = cmdp_test::run_loop(runtime, *engine, kTrials, 1, 0);
  std::printf("peg_in_hole_3d (%zu states): evaluate %d of %d, the loop at 1x %d\n", plan->mdp.num_states(), ev.successes,
              kTrials, one.successes);
  EXPECT_EQ(one.successes, ev.successes);
  ASSERT_GT(ev.successes, kTrials / 2);
  for (int rate : {10, 100}) {
    const cmdp_test::LoopResult r = cmdp_test::run_loop(runtime, *engine, kTrials, rate, 0);
    std::printf("rate %dx: %d of %d, %ld plan steps (1x: %ld)\n", rate, r.successes, kTrials, r.plan_steps, one.plan_steps);
    EXPECT_GE(r.successes / double(kTrials), ev.ci_lo) << rate << "x";
    EXPECT_LE(r.successes / double(kTrials), ev.ci_hi) << rate << "x";
  }
  std::filesystem::remove(file);
}
