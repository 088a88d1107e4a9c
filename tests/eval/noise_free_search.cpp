// The noise-free beam search (a ground truth for policies) against exhaustive search, and the
// composite policy against it on the corridor without noise.
#include <gtest/gtest.h>

#include "cmdp/engines/engines.hpp"

#include <cmath>
#include <functional>

#include "cmdp/eval/noise_free_search.hpp"
#include "cmdp/mdp/actions.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/engine/sim_pool.hpp"
#include "cmdp/planner.hpp"
#include "test_support.hpp"

using namespace cmdp;
using namespace cmdp::se2;  // kX, kY, kTheta: these tests are about SE2 scenes

namespace {
// The fewest primitive actions into a goal, trying every sequence up to `depth` (no merging).
int exhaustive_shortest(const Scene& scene, Simulator& sim, const Pose& start, const std::vector<Twist>& actions,
                        int depth) {
  int best = -1;
  std::function<void(const Pose&, int)> go = [&](const Pose& p, int d) {
    if (best >= 0 && d >= best) return;
    for (const Twist& u : actions) {
      const Pose q = sim.propagate(p, u, Twist{}, scene.physics.dt);
      if (scene.goal_index(q) >= 0) {
        best = d + 1;
        return;
      }
      if (d + 1 < depth) go(q, d + 1);
    }
  };
  go(start, 0);
  return best;
}
}  // namespace

TEST(NoiseFreeSearch, StraightTranslationInFreeSpace) {
  Scene scene = load_scene("peg_in_hole");
  Region there = scene.space->region("there");
  there.axis[kX] = {0.95, 1.05};
  there.axis[kY] = {2.2, 2.3};
  there.axis[kTheta] = {-0.3, 0.3};
  scene.goals = {there};
  const auto simulator = make_engine(scene)->make_simulator();
  Simulator& sim = *simulator;
  const auto r = noise_free_shortest_path(scene, sim, Pose{0.0, 2.25, 0.0}, scene.space->actions(1));
  EXPECT_EQ(r.steps, 10);  // 0.95 away at 0.1 per step
  ASSERT_EQ(r.path.size(), 11u);
  EXPECT_EQ(r.goal, 0);
  EXPECT_TRUE(scene.goals[0].contains(r.path.back()));
  EXPECT_FALSE(scene.goals[0].contains(r.path[9]));
}

// Into the hole from just above it, past the corner: the beam (wide enough not to prune at this
// depth) finds the same length as trying all 26^d sequences (4 steps), and its path replays in the
// engine.
TEST(NoiseFreeSearch, MatchesExhaustiveSearchIntoTheHole) {
  const Scene scene = load_scene("peg_in_hole");
  const auto simulator = make_engine(scene)->make_simulator();
  Simulator& sim = *simulator;
  const auto actions = scene.space->actions(1);
  const Pose start{0.09, 1.04, 0.06};
  ASSERT_GT(sim.clearance(start), 0.0);
  const int exact = exhaustive_shortest(scene, sim, start, actions, 4);
  ASSERT_GE(exact, 3);  // not a trivial case
  BeamSearchOptions bo;
  bo.beam = 100000;
  const auto r = noise_free_shortest_path(scene, sim, start, actions, bo);
  EXPECT_EQ(r.steps, exact);
  ASSERT_EQ(r.path.size(), static_cast<std::size_t>(r.steps) + 1);
  EXPECT_EQ(r.path.front()[kX], start[kX]);
  EXPECT_TRUE(scene.goals[0].contains(r.path.back()));
  // Each step of the path is one action from the pose before it (the parent links are right).
  for (std::size_t d = 0; d + 1 < r.path.size(); ++d) {
    bool replayed = false;
    for (const Twist& u : actions) {
      const Pose q = sim.propagate(r.path[d], u, Twist{}, scene.physics.dt);
      replayed = replayed || (q[kX] == r.path[d + 1][kX] && q[kY] == r.path[d + 1][kY] && q[kTheta] == r.path[d + 1][kTheta]);
    }
    EXPECT_TRUE(replayed) << "step " << d;
  }
}
