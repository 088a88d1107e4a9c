// Policy-driven refinement of the composite cloud (mdp/refinement.hpp).
#include <gtest/gtest.h>

#include "cmdp/engines/engines.hpp"

#include "cmdp/eval/evaluate.hpp"
#include "cmdp/mdp/refinement.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/space/se3.hpp"
#include "cmdp/planner.hpp"
#include "test_support.hpp"

using namespace cmdp;
using namespace cmdp::se2;  // kX, kY, kTheta: these tests are about SE2 scenes

// The added states follow the sampled ones and are what refinement promises: contact-likely poses
// outside the goal, each farther than the radius from every state before it.
TEST(Refinement, AddsUncoveredContactPosesAfterTheSampledStates) {
  const Scene scene = load_scene("peg_in_hole");
  const auto base = plan_composite(scene, *cmdp::make_engine(scene), cmdp_test::plan_options(1500, 2, 0));
  const auto plan = plan_composite(scene, *cmdp::make_engine(scene), cmdp_test::plan_options(1500, 2, 2));
  const std::size_t S0 = base->mdp.num_states();
  ASSERT_EQ(plan->refined.size(), 2u);
  ASSERT_GT(plan->refined[0], 0u);
  ASSERT_EQ(plan->mdp.num_states(), S0 + plan->refined[0] + plan->refined[1]);
  EXPECT_TRUE(plan->mdp.check().empty()) << plan->mdp.check();
  const auto checker = make_engine(scene)->make_checker();
  const GeometryChecker& sim = *checker;
  const double radius = PlanOptions{}.composite.refine_radius;
  for (std::size_t s = 0; s < S0; ++s) {  // the sampled cloud is kept as it was
    ASSERT_EQ(plan->mdp.states[s][kX], base->mdp.states[s][kX]);
    ASSERT_EQ(plan->mdp.states[s][kTheta], base->mdp.states[s][kTheta]);
  }
  for (std::size_t s = S0; s < plan->mdp.num_states(); ++s) {
    const Pose& p = plan->mdp.states[s];
    EXPECT_LT(plan->mdp.goal[s], 0);
    EXPECT_LT(scene.goal_index(p), 0);
    EXPECT_LE(sim.clearance(p), plan->executor.flight.contact_depth);
    EXPECT_TRUE(sim.is_valid(p) || sim.clearance(p) > -0.02) << "deep in an obstacle";
    for (std::size_t t = 0; t < s; ++t)
      ASSERT_GT(scene.space->distance(p, plan->mdp.states[t]), radius) << s << " is covered by " << t;
  }
  // Every added state has rows of its own (primitive actions, and options where it is a surface point).
  for (std::size_t s = S0; s < plan->mdp.num_states(); ++s)
    EXPECT_LT(plan->mdp.state_rows[s], plan->mdp.state_rows[s + 1]) << s;
}

// kept_apart against the scan it replaces (every kept pose tried in order), on clustered poses in
// SE2 and SE3, with poses exactly one radius apart along x (the grid's cell edges), and radius 0.
TEST(KeptApart, KeepsWhatAScanOfTheKeptPosesKeeps) {
  const auto scan = [](const StateSpace& space, const std::vector<Pose>& poses, double radius) {
    std::vector<Pose> kept;
    for (const Pose& p : poses) {
      bool covered = false;
      for (const Pose& q : kept) covered = covered || space.distance(p, q) <= radius;
      if (!covered) kept.push_back(p);
    }
    return kept;
  };
  const Se2Space se2(0.5);
  const Se3Space se3(1.0);
  for (const StateSpace* space : {static_cast<const StateSpace*>(&se2), static_cast<const StateSpace*>(&se3)})
    for (double radius : {0.0, 0.02, 0.05, 0.3}) {
      CounterRng rng(7, Stream::Validation);
      std::vector<Pose> poses;
      for (int i = 0; i < 3000; ++i) {
        Pose p;
        for (int k = 0; k < space->dim(); ++k) p[k] = 0.3 * (rng.uniform() - 0.5);  // dense: many within radius
        poses.push_back(p);
      }
      for (int i = -20; i <= 20; ++i) {  // on the cells' edges
        Pose p;
        p[0] = i * radius;
        poses.push_back(p);
      }
      poses.push_back(poses.front());  // a repeat is covered even at radius 0
      const std::vector<Pose> want = scan(*space, poses, radius), got = kept_apart(*space, poses, radius);
      ASSERT_EQ(got.size(), want.size()) << space->name() << " radius " << radius;
      for (std::size_t i = 0; i < got.size(); ++i)
        for (int k = 0; k < space->dim(); ++k) ASSERT_EQ(got[i][k], want[i][k]);
      EXPECT_LT(got.size(), poses.size());
    }
}
