// Adaptive sizing of composite plans (mdp/sizing.hpp; refine_rounds auto).
#include <gtest/gtest.h>

#include <filesystem>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/mdp/refinement.hpp"
#include "cmdp/mdp/sizing.hpp"
#include "cmdp/planner.hpp"
#include "test_support.hpp"

using namespace cmdp;

TEST(Sizing, EnoughRolloutsThatAPerfectRoundClearsTheTarget) {
  for (double target : {0.9, 0.95, 0.99, 0.995}) {
    const int n = sizing_trials(target, 1);
    double lo = 0, hi = 0;
    wilson95(n, n, lo, hi);
    EXPECT_GE(lo, target) << target;
    wilson95(n - 1, n - 1, lo, hi);
    EXPECT_LT(lo, target) << target;  // and not one more than needed
  }
  EXPECT_EQ(sizing_trials(0.99, 200), 381);  // 200 of 200 has a lower bound of 0.981 only
  EXPECT_EQ(sizing_trials(0.9, 200), 200);   // never fewer than asked for
}

TEST(Sizing, StopsAtTheTargetAPlateauTheRoundCapAndTheBudgets) {
  SizingRule rule;  // 0.99, patience 2, 12 rounds
  {
    Sizing s(rule);
    EXPECT_EQ(s.after_round(0, 381, 0, false), SizingStop::None);
    EXPECT_EQ(s.after_round(300, 381, 0, false), SizingStop::None);
    EXPECT_EQ(s.after_round(380, 381, 0, false), SizingStop::None);  // 99.7%, lower bound 0.985
    EXPECT_EQ(s.after_round(381, 381, 0, false), SizingStop::Target);
  }
  {
    Sizing s(rule);
    EXPECT_EQ(s.after_round(200, 381, 0, false), SizingStop::None);
    EXPECT_EQ(s.after_round(200, 381, 0, false), SizingStop::None);   // not above the best: one
    EXPECT_EQ(s.after_round(201, 381, 0, false), SizingStop::None);   // above: counted afresh
    EXPECT_EQ(s.after_round(150, 381, 0, false), SizingStop::None);
    EXPECT_EQ(s.after_round(201, 381, 0, false), SizingStop::Plateau);
    s.restart_patience();  // grown where the goal is entered instead
    EXPECT_EQ(s.after_round(190, 381, 0, false), SizingStop::None);
    EXPECT_EQ(s.after_round(190, 381, 0, false), SizingStop::Plateau);
  }
  {
    SizingRule r = rule;
    r.max_rounds = 3;
    Sizing s(r);
    EXPECT_EQ(s.after_round(1, 381, 0, false), SizingStop::None);
    EXPECT_EQ(s.after_round(2, 381, 0, false), SizingStop::None);
    EXPECT_EQ(s.after_round(3, 381, 0, false), SizingStop::RoundLimit);
  }
  {
    SizingRule r = rule;
    r.budget = 1000;
    Sizing s(r);
    EXPECT_EQ(s.after_round(1, 381, 999, false), SizingStop::None);
    EXPECT_EQ(s.after_round(2, 381, 1000, false), SizingStop::Budget);
    Sizing t(r);
    EXPECT_EQ(t.after_round(381, 381, 5000, true), SizingStop::Target);  // the target first
    EXPECT_EQ(Sizing(rule).after_round(5, 381, 0, true), SizingStop::Time);
  }
}

namespace {

PlanOptions sized_options(std::size_t samples) {
  PlanOptions po = cmdp_test::plan_options(samples, 3);
  po.composite.refine_rounds = kAutoRounds;
  return po;
}

}  // namespace

// The last round's rollouts are of the final plan: rolled out again on the same seeds, its own
// executor reaches the goal exactly as often; the round added nothing; the plan is the same on one
// thread and on two.
TEST(Sizing, TheLastRoundMeasuresTheFinalPlan) {
  const Scene scene = load_scene("peg_in_hole");
  const auto engine = make_engine(scene);
  const PlanOptions po = sized_options(1500);
  const auto plan = plan_composite(scene, *engine, po, cmdp_test::threads(2));
  ASSERT_FALSE(plan->sizing_stopped.empty());
  ASSERT_GE(plan->refine_successes.size(), 2u);
  EXPECT_EQ(plan->refined.size(), plan->refine_successes.size());
  EXPECT_EQ(plan->refined.back(), 0u);
  EXPECT_EQ(plan->refine_trials, 381u);
  SimPool sims(*engine, 2);
  RefinementOptions ro;
  ro.trials = static_cast<int>(plan->refine_trials);
  ro.seed = po.seed;
  ro.round = plan->refine_successes.size();
  const auto noise = make_noise_model(scene);
  const RefinementRound again = refinement_poses(
      scene, *noise, [&] { return make_executor(scene, *engine, *plan, /*localize=*/false); }, *plan->tree, sims, ro);
  EXPECT_EQ(again.successes, plan->refine_successes.back());
  const auto one = plan_composite(scene, *engine, po, cmdp_test::threads(1));
  EXPECT_EQ(transitions_digest(one->mdp), transitions_digest(plan->mdp));
  EXPECT_EQ(one->refine_successes, plan->refine_successes);
  EXPECT_EQ(one->sizing_stopped, plan->sizing_stopped);
}

// A budget of engine calls ends the rounds after the first (whose rollouts spend it), and the
// plan file keeps why and how many rollouts each round had.
TEST(Sizing, ABudgetEndsTheRoundsAndThePlanFileSaysWhy) {
  const Scene scene = load_scene("peg_in_hole");
  const auto engine = make_engine(scene);
  PlanOptions po = sized_options(600);
  po.composite.plan_budget = 1;
  const auto plan = plan_composite(scene, *engine, po);
  EXPECT_EQ(plan->sizing_stopped, to_string(SizingStop::Budget));
  ASSERT_EQ(plan->refine_successes.size(), 1u);
  EXPECT_EQ(plan->refined, std::vector<std::uint64_t>{0});
  const std::string path = (std::filesystem::temp_directory_path() / "cmdp_sizing_budget.h5").string();
  write_plan_file(path, scene, engine->info(), po, *plan, {});
  const PlanArtifact a = read_plan_file(path);
  EXPECT_EQ(a.options.composite.refine_rounds, kAutoRounds);
  EXPECT_EQ(a.options.composite.plan_budget, 1u);
  EXPECT_EQ(a.plan->sizing_stopped, plan->sizing_stopped);
  EXPECT_EQ(a.plan->refine_trials, 381u);
  EXPECT_EQ(a.plan->refine_successes, plan->refine_successes);
  std::filesystem::remove(path);
}
