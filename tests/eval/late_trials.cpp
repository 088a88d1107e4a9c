// Failures past the budget (eval/evaluate.hpp, late_steps): a trial the budget cut short goes on,
// uncounted, on the same noise; it is the same trial as one with a longer budget, and it is told
// apart from a trial going nowhere.
#include <gtest/gtest.h>

#include "cmdp/engines/engines.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/scene.hpp"
#include "test_support.hpp"

using namespace cmdp;

namespace {

using Constant = cmdp_test::ConstantController;

// peg_in_hole started right above the hole, with a little noise: straight down reaches the goal,
// straight up never does.
Scene above_the_hole() {
  Scene s = load_scene("peg_in_hole");
  s.noise.sigma = {0.01, 0.01, 0.01};
  s.start.axis[0] = {-0.01, 0.01};
  s.start.axis[1] = {2.0, 2.05};
  s.start.axis[2] = {-0.01, 0.01};
  return s;
}

}  // namespace

TEST(LateTrials, AFailureCutShortIsTheLongerTrialAndOneGoingNowhereIsNot) {
  Scene scene = above_the_hole();
  scene.step_budget = 60;
  const auto engine = make_engine(scene);
  const auto sim = engine->make_simulator();
  const auto noise = make_noise_model(scene);
  Constant down({0.0, -1.0, 0.0});
  std::vector<Pose> long_path, short_path;
  const TrialResult whole = rollout(scene, *noise, down, *sim, 7, 3, &long_path);
  ASSERT_TRUE(whole.success);
  ASSERT_GT(whole.steps, 6);

  scene.step_budget = whole.steps - 4;  // four steps short
  const TrialResult cut = rollout(scene, *noise, down, *sim, 7, 3, &short_path, Stream::Evaluation, false, 10);
  EXPECT_FALSE(cut.success);
  EXPECT_EQ(cut.steps, scene.step_budget);
  EXPECT_EQ(cut.late, 4);
  ASSERT_EQ(short_path.size(), static_cast<std::size_t>(scene.step_budget + 1));  // the path stops at the budget
  for (std::size_t i = 0; i < short_path.size(); ++i)
    for (int k = 0; k < scene.space->dim(); ++k) EXPECT_EQ(short_path[i][k], long_path[i][k]) << i;
  // Three steps past the budget are not enough; none is the plain trial.
  EXPECT_EQ(rollout(scene, *noise, down, *sim, 7, 3, nullptr, Stream::Evaluation, false, 3).late, 0);
  EXPECT_EQ(rollout(scene, *noise, down, *sim, 7, 3).late, 0);

  Constant up({0.0, 1.0, 0.0});
  EXPECT_EQ(rollout(scene, *noise, up, *sim, 7, 3, nullptr, Stream::Evaluation, false, 10).late, 0);

  // evaluate(): with a budget one step shorter than its fastest trial, exactly the trials that
  // arrive within half the budget past it are late; none asked for, none counted; half the budget by
  // default.
  EvalOptions eo;
  eo.trials = 20;
  const ControllerFactory downwards = [] { return std::make_unique<Constant>(Twist{0.0, -1.0, 0.0}); };
  scene.step_budget = 60;
  const Evaluation fits = evaluate(scene, *engine, downwards, eo, nullptr);
  ASSERT_GE(fits.successes, 15);
  EXPECT_EQ(fits.late_successes, 0);
  EXPECT_EQ(fits.late_steps, 30);
  int shortest = 1000;
  for (const auto& r : fits.results)
    if (r.success) shortest = std::min(shortest, r.steps);
  scene.step_budget = shortest - 1;
  const Evaluation late = evaluate(scene, *engine, downwards, eo, nullptr);
  EXPECT_EQ(late.successes, 0);
  int within = 0;
  for (const auto& r : fits.results) within += r.success && r.steps <= scene.step_budget + scene.step_budget / 2;
  EXPECT_GT(within, 0);
  EXPECT_EQ(late.late_successes, within);
  for (std::size_t i = 0; i < late.results.size(); ++i)
    if (late.results[i].late > 0) EXPECT_EQ(late.results[i].late, fits.results[i].steps - scene.step_budget) << i;
  eo.late_steps = 0;
  const Evaluation none = evaluate(scene, *engine, downwards, eo, nullptr);
  EXPECT_EQ(none.successes, 0);
  EXPECT_EQ(none.late_successes, 0);
  EXPECT_EQ(none.late_steps, 0);
}
