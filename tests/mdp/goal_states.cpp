// The explicit goal states (mdp/sampler.hpp add_goal_states): valid, inside their region, the same
// for any thread count, found where the region leaves the body little room, and a clear error
// naming the region where it leaves none.
#include <gtest/gtest.h>

#include <string>

#include "cmdp/engine/sim_pool.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/mdp/sampler.hpp"
#include "cmdp/scene.hpp"

using namespace cmdp;

namespace {

SampledStates goal_states(const Scene& scene, int threads, std::size_t n = 50) {
  const auto engine = make_engine(scene);
  SimPool sims(*engine, threads);
  SamplerOptions o;
  o.goal_samples = n;
  o.threads = threads;
  o.seed = 3;
  SampledStates out;
  add_goal_states(scene, o, sims, out);
  return out;
}

void expect_valid_in_goal(const Scene& scene, const SampledStates& s, std::size_t n) {
  ASSERT_EQ(s.states.size(), n * scene.goals.size());
  const auto checker = make_engine(scene)->make_checker();
  for (std::size_t i = 0; i < s.states.size(); ++i) {
    EXPECT_TRUE(scene.goals[s.goal[i]].contains(s.states[i])) << i;
    EXPECT_TRUE(checker->is_valid(s.states[i])) << i;
  }
}

}  // namespace

// 0.008 of play per side (1.6% of the square peg's width) and a goal 0.02 wide: few of the region's
// poses are valid, and the sampler still finds its 50 (rejection alone sat at 'sampling 1/100').
TEST(GoalStates, ATightHoleGetsItsGoalStatesTheSameForAnyThreadCount) {
  const Scene scene = load_scene(std::string(CMDP_TEST_DATA_DIR) + "/tight_hole_3d.yaml");
  const SampledStates one = goal_states(scene, 1), two = goal_states(scene, 2);
  expect_valid_in_goal(scene, one, 50);
  ASSERT_EQ(one.states.size(), two.states.size());
  for (std::size_t i = 0; i < one.states.size(); ++i)
    for (int k = 0; k < scene.space->dim(); ++k) ASSERT_EQ(one.states[i][k], two.states[i][k]) << i;
}

// An SE2 goal region whose valid part is a small part of it (the hole's 0.025 of play in a region
// 2 wide, and the tilt in one of 1.0): settling by zero-command steps finds them.
TEST(GoalStates, AWideRegionAroundTheHoleFillsUp) {
  Scene scene = load_scene("peg_in_hole");
  scene.goals[0].axis[0] = {-1.0, 1.0};
  scene.goals[0].axis[2] = {-0.5, 0.5};
  expect_valid_in_goal(scene, goal_states(scene, 2, 200), 200);
}

// A region without room (inside the hole's floor, past the load-time check here) is an input
// error naming the scene file's line of that region, not a stall.
TEST(GoalStates, ARegionWithoutRoomIsAClearError) {
  Scene scene = load_scene("peg_in_hole");
  scene.goals[0].axis[1] = {-1.15, -1.12};
  try {
    goal_states(scene, 2);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("peg_in_hole.yaml:21:"), std::string::npos) << m;
    EXPECT_NE(m.find("goal region 'inserted': none of"), std::string::npos) << m;
  }
}
