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
    EXPECT_EQ(s.after_round(195, 381, 0, false), SizingStop::None);   // within chance of the best: one
    EXPECT_EQ(s.after_round(201, 381, 0, false), SizingStop::Plateau);
  }
  {
    // A round far below the best (150 of 381 against 201: intervals 0.35-0.44 and 0.48-0.58) counts
    // for nothing: the plan is unsettled, not on a plateau; the rounds within chance of it count.
    Sizing s(rule);
    EXPECT_EQ(s.after_round(201, 381, 0, false), SizingStop::None);
    EXPECT_EQ(s.after_round(150, 381, 0, false), SizingStop::None);
    EXPECT_EQ(s.after_round(190, 381, 0, false), SizingStop::None);   // within chance: one
    EXPECT_EQ(s.after_round(120, 381, 0, false), SizingStop::None);   // far below: still one
    EXPECT_EQ(s.after_round(201, 381, 0, false), SizingStop::Plateau);
    // se3_hole_beside_start's rounds: 148, 179, 120 (far below), 173 (one), 190 (a new best).
    Sizing t(rule);
    for (int k : {148, 179, 120, 173, 190, 195}) EXPECT_EQ(t.after_round(k, 200, 0, false), SizingStop::None) << k;
    EXPECT_EQ(t.after_round(190, 200, 0, false), SizingStop::None);
    EXPECT_EQ(t.after_round(193, 200, 0, false), SizingStop::Plateau);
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

TEST(Sizing, WorthConfirmingOnlyWhereThePerfectRestClearsTheTarget) {
  EXPECT_TRUE(worth_confirming(200, 200, 381, 0.99));
  EXPECT_FALSE(worth_confirming(199, 200, 381, 0.99));  // 380 of 381: 0.985
  EXPECT_FALSE(worth_confirming(200, 200, 200, 0.99));  // no more to run
  EXPECT_TRUE(worth_confirming(197, 200, 200 + 300, 0.98));
}

// A round's rollouts run in two parts and joined (extend_round) are the round run at once: the
// same counts and the same poses to add, in order.
TEST(Sizing, AnExtendedRoundIsTheRoundRunAtOnce) {
  const Scene scene = load_scene("peg_in_hole");
  const auto engine = make_engine(scene);
  const auto plan = plan_composite(scene, *engine, cmdp_test::plan_options(600, 1, 0));
  SimPool sims(*engine, 2);
  const auto noise = make_noise_model(scene);
  const auto factory = [&] { return make_executor(scene, *engine, *plan, /*localize=*/false); };
  RefinementOptions ro;
  ro.trials = 90;
  ro.round = 3;
  const RefinementRound whole = refinement_poses(scene, *noise, factory, *plan->tree, sims, ro);
  ro.trials = 50;
  RefinementRound first = refinement_poses(scene, *noise, factory, *plan->tree, sims, ro);
  ro.first_trial = 50;
  ro.trials = 40;
  extend_round(first, refinement_poses(scene, *noise, factory, *plan->tree, sims, ro), *scene.space, ro.radius);
  EXPECT_EQ(first.trials, whole.trials);
  EXPECT_EQ(first.successes, whole.successes);
  EXPECT_EQ(first.stats.calls, whole.stats.calls);
  ASSERT_GT(whole.added.size(), 1u);
  ASSERT_EQ(first.added.size(), whole.added.size());
  for (std::size_t i = 0; i < whole.added.size(); ++i)
    for (int k = 0; k < scene.space->dim(); ++k) ASSERT_EQ(first.added[i][k], whole.added[i][k]) << i;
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
  const PlanOptions po = sized_options(800);
  const auto plan = plan_composite(scene, *engine, po, cmdp_test::threads(2));
  ASSERT_FALSE(plan->sizing_stopped.empty());
  ASSERT_GE(plan->refine_successes.size(), 2u);
  EXPECT_EQ(plan->refined.size(), plan->refine_successes.size());
  EXPECT_EQ(plan->refined.back(), 0u);
  ASSERT_EQ(plan->round_trials.size(), plan->refine_successes.size());
  EXPECT_EQ(plan->refine_trials, plan->round_trials.back());
  for (std::size_t i = 0; i < plan->round_trials.size(); ++i) {  // 200, or 381 where 381 could clear 0.99
    const std::uint64_t n = plan->round_trials[i], k = plan->refine_successes[i];
    EXPECT_TRUE(n == 200 || n == 381) << n;
    if (n == 381) {
      EXPECT_GE(k, 200u) << i;  // extended: its first 200 all succeeded
    } else {
      EXPECT_LT(k, 200u) << i;  // not: one of them failed
    }
  }
  if (plan->sizing_stopped == to_string(SizingStop::Target)) {
    EXPECT_EQ(plan->refine_trials, 381u);
  }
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
  EXPECT_EQ(a.plan->round_trials, plan->round_trials);
  EXPECT_EQ(a.plan->refine_trials, plan->refine_trials);
  EXPECT_EQ(a.plan->refine_successes, plan->refine_successes);
  std::filesystem::remove(path);
}
