// States where the goal is entered (mdp/entry_states.hpp): the flights out of the goal leave poses
// outside it, in the contact band, apart from every state; and a plan whose rollouts fail grows
// there and succeeds.
#include <gtest/gtest.h>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/box2d.hpp"
#include "cmdp/mdp/entry_states.hpp"
#include "cmdp/noise.hpp"
#include "test_support.hpp"

using namespace cmdp;

namespace {

Scene deep_hole() { return load_scene(std::string(CMDP_TEST_DATA_DIR) + "/deep_hole.yaml"); }

// deep_hole at 30 contact samples and two refinement rounds: the hole holds no state but the goal's.
PlanOptions sparse(int entry_rounds) {
  PlanOptions po = cmdp_test::plan_options(30, 0, 2);
  po.composite.entry_rounds = entry_rounds;
  return po;
}

}  // namespace

TEST(EntryStates, FlightsOutOfTheGoalLeavePosesInContactApartFromEveryState) {
  const Scene scene = deep_hole();
  const auto engine = make_engine(scene);
  const auto plan = plan_composite(scene, *engine, sparse(0), cmdp_test::threads(2));
  const auto noise = make_noise_model(scene);
  EntryOptions eo;
  eo.max_steps = scene.step_budget;
  eo.contact_depth = (1.0 + 2.0 * noise->scale()) * scene.physics.dt;
  std::size_t goal_states = 0;
  for (std::size_t s = 0; s < plan->mdp.num_states(); ++s) goal_states += plan->mdp.is_goal(s) ? 1 : 0;
  std::vector<Pose> added[2];
  for (int workers : {1, 2}) {
    SimPool sims(*engine, workers);
    const EntryRound round = entry_poses(scene, *noise, plan->mdp, *plan->tree, sims, eo);
    EXPECT_EQ(round.flights, goal_states * plan->mdp.actions.size());  // every goal state, every action
    EXPECT_GT(round.stats.calls, round.flights);
    added[workers - 1] = round.added;
  }
  ASSERT_EQ(added[0].size(), added[1].size());  // the same for any number of workers
  for (std::size_t i = 0; i < added[0].size(); ++i)
    for (int k = 0; k < scene.space->dim(); ++k) ASSERT_EQ(added[0][i][k], added[1][i][k]);
  const std::vector<Pose>& poses = added[0];
  ASSERT_GT(poses.size(), 50u);
  auto checker = engine->make_checker();
  std::size_t in_hole = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose& p = poses[i];
    EXPECT_LT(scene.goal_index(p), 0);
    EXPECT_TRUE(scene.workspace.contains(p));
    EXPECT_LE(checker->clearance(p), eo.contact_depth);
    double d = 0.0;
    plan->tree->nearest(p, &d);
    EXPECT_GT(d, eo.radius);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GT(scene.space->distance(p, poses[j]), eo.radius);
    in_hole += p[1] < 1.6 ? 1 : 0;  // the peg's tip below the plate's surface
  }
  // Where the goal is entered: the hole between its mouth and the goal's depth.
  EXPECT_GT(in_hole, 20u);
}

TEST(EntryStates, APlanWhoseRolloutsFailGrowsWhereTheGoalIsEntered) {
  const Scene scene = deep_hole();
  const auto engine = make_engine(scene);
  const auto bare = plan_composite(scene, *engine, sparse(0), cmdp_test::threads(2));
  EXPECT_TRUE(bare->entry.empty());
  const int before = cmdp_test::evaluate_plan(scene, *bare, cmdp_test::trials(100, 0)).successes;
  const auto grown = plan_composite(scene, *engine, sparse(2), cmdp_test::threads(2));
  ASSERT_FALSE(grown->entry.empty());
  EXPECT_GT(grown->entry[0], 100u);
  const int after = cmdp_test::evaluate_plan(scene, *grown, cmdp_test::trials(100, 0)).successes;
  std::printf("deep_hole, 30 contact samples: %d/100 without entry states (%zu states), %d/100 grown (%zu states)\n",
              before, bare->mdp.num_states(), after, grown->mdp.num_states());
  EXPECT_LE(before, 5);
  EXPECT_GE(after, 90);
  // The same plan for any thread count.
  const auto again = plan_composite(scene, *engine, sparse(2), cmdp_test::threads(1));
  EXPECT_EQ(transitions_digest(again->mdp), transitions_digest(grown->mdp));
}

// A hole narrower than Box2D's skins cannot be entered (docs/scene-format.md, Skin): at the length
// factor 1 (not the one box2d_def_for chooses for it) no growth helps, and the plan says so.
TEST(EntryStates, APlanWhoseOwnRolloutsFailSaysSo) {
  const Scene scene = load_scene(std::string(CMDP_TEST_DATA_DIR) + "/tight_hole.yaml");
  const auto engine = make_box2d_engine(scene, Box2DDef{});
  const auto plan = plan_composite(scene, *engine, cmdp_test::plan_options(300, 0, 2), cmdp_test::threads(2));
  ASSERT_EQ(plan->refine_successes.size(), plan->refined.size());
  EXPECT_EQ(plan->refine_trials, 200u);
  EXPECT_EQ(plan->refine_successes.back(), 0u);
  EXPECT_FALSE(plan->entry.empty());
  const std::vector<std::string> warnings = plan_warnings(scene, *plan);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("reached the goal in only 0 of 200"), std::string::npos) << warnings[0];
  EXPECT_TRUE(plan_warnings(load_scene("peg_in_hole"),
                            *plan_composite(load_scene("peg_in_hole"), *make_engine(load_scene("peg_in_hole")),
                                            cmdp_test::plan_options(600, 0), cmdp_test::threads(2)))
                  .empty());
}
