#include "cmdp/eval/perturbation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cmdp/engines/box2d.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/space/se3.hpp"
#include "cmdp/error.hpp"
#include "test_support.hpp"

using namespace cmdp;

namespace {

void expect_refused(const std::vector<std::string>& items, const std::string& message) {
  try {
    parse_perturbation(items);
    ADD_FAILURE() << "accepted " << items[0];
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(Perturbation, ParsesEveryKeyAndRefusesWhatItCannotUse) {
  const Perturbation p = parse_perturbation(
      {"friction=2.5", "shift=0.05,-0.01", "rotate=0.02", "body_scale=1.03", "sigma=0.3", "substeps=10"});
  EXPECT_EQ(*p.friction, 2.5);
  EXPECT_EQ(p.shift.x, 0.05);
  EXPECT_EQ(p.shift.y, -0.01);
  EXPECT_EQ(p.rotate, 0.02);
  EXPECT_EQ(p.body_scale, 1.03);
  EXPECT_EQ(*p.sigma, std::vector<double>{0.3});
  EXPECT_EQ(*p.substeps, 10);
  EXPECT_EQ(p.items().size(), 6u);
  EXPECT_TRUE(parse_perturbation({}).empty());
  EXPECT_TRUE(parse_perturbation({"shift=0,0"}).empty()) << "no change is no perturbation";
  expect_refused({"frction=2"}, "unknown key 'frction' (known: friction, shift, rotate, body_scale, sigma, noise, nu, "
                                "contact_sigma, bias, substeps, step_budget)");
  expect_refused({"noise=laplace"}, "noise must be one of gaussian, uniform, student_t, biased_gaussian, contact_gaussian");
  expect_refused({"nu=2"}, "nu must be from 3 to 100");
  expect_refused({"friction"}, "expects KEY=VALUE");
  expect_refused({"friction=abc"}, "friction expects a number, got 'abc'");
  expect_refused({"friction=nan"}, "friction expects a number");
  expect_refused({"friction=-1"}, "friction must be from 0 to 100, got -1");
  expect_refused({"shift=0.1"}, "shift expects two numbers DX,DY");
  expect_refused({"shift=0.1,"}, "shift expects comma-separated numbers");
  expect_refused({"substeps=2.5"}, "substeps expects a whole number");
  expect_refused({"friction=1", "friction=2"}, "friction is given twice");
  const Scene scene = load_scene("peg_in_hole");
  EXPECT_THROW(perturbed(scene, parse_perturbation({"sigma=0.1,0.2"})), InputError) << "one sigma or one per component";
  EXPECT_THROW(perturbed(scene, parse_perturbation({"nu=4"})), InputError) << "nu without student_t";
  EXPECT_THROW(perturbed(scene, parse_perturbation({"noise=contact_gaussian"})), InputError) << "needs contact_sigma";
  const Scene t = perturbed(scene, parse_perturbation({"noise=student_t", "nu=4", "sigma=0.3"}));
  EXPECT_EQ(t.noise.model, "student_t");
  EXPECT_EQ(t.noise.nu, 4);
  EXPECT_EQ(t.noise.sigma, std::vector<double>(3, 0.3));
}

// Nothing given: the same world, the same trials.
TEST(Perturbation, NoneLeavesTheWorldAsPlanned) {
  const Scene scene = load_scene("peg_in_hole");
  const Scene same = perturbed(scene, Perturbation{});
  ASSERT_EQ(same.polygons().obstacles.size(), scene.polygons().obstacles.size());
  for (std::size_t i = 0; i < scene.polygons().obstacles.size(); ++i)
    for (std::size_t k = 0; k < scene.polygons().obstacles[i].size(); ++k) {
      EXPECT_EQ(same.polygons().obstacles[i][k].x, scene.polygons().obstacles[i][k].x);
      EXPECT_EQ(same.polygons().obstacles[i][k].y, scene.polygons().obstacles[i][k].y);
    }
  const Evaluation a = cmdp_test::waypoint_baseline(scene, cmdp_test::trials(60, 0));
  const Evaluation b = cmdp_test::waypoint_baseline(same, cmdp_test::trials(60, 0));
  EXPECT_EQ(a.successes, b.successes);
  EXPECT_EQ(a.mean_steps, b.mean_steps);
}

// The fixture moves as one: obstacles and goals shifted (exactly) or turned about the first goal's
// centre; a body pose moved with them has the same clearance; the start region and the body stay.
TEST(Perturbation, FixtureShiftAndTurnMoveObstaclesAndGoalsTogether) {
  const Scene scene = load_scene("peg_in_hole");
  const auto nominal = make_engine(scene)->make_checker();
  const Pose probe{0.005, 0.3, 0.01};  // in the hole, near its right wall
  {
    const Scene s = perturbed(scene, parse_perturbation({"shift=0.05,-0.02"}));
    EXPECT_EQ(s.polygons().obstacles[0][1].x, scene.polygons().obstacles[0][1].x + 0.05);
    EXPECT_EQ(s.polygons().obstacles[0][1].y, scene.polygons().obstacles[0][1].y - 0.02);
    EXPECT_EQ(s.goals[0].axis[se2::kX].lo, scene.goals[0].axis[se2::kX].lo + 0.05);
    EXPECT_EQ(s.start.axis[se2::kX].lo, scene.start.axis[se2::kX].lo);
    const auto moved = make_engine(s)->make_checker();
    EXPECT_NEAR(moved->clearance({probe[0] + 0.05, probe[1] - 0.02, probe[2]}), nominal->clearance(probe), 1e-5);
    EXPECT_LT(moved->clearance(probe), nominal->clearance(probe)) << "the wall came closer";
  }
  {
    const Perturbation quarter = parse_perturbation({"rotate=1.5707963267948966"});
    const double turn = quarter.rotate;
    const Scene s = perturbed(scene, quarter);
    const Pose c = scene.goals[0].center();
    const double dx = probe[0] - c[0], dy = probe[1] - c[1];
    const Pose turned{c[0] - std::sin(turn) * dy + std::cos(turn) * dx, c[1] + std::sin(turn) * dx + std::cos(turn) * dy,
                      probe[2] + turn};
    EXPECT_NEAR(make_engine(s)->make_checker()->clearance(turned), nominal->clearance(probe), 1e-4);
    EXPECT_NEAR(s.goals[0].axis[se2::kTheta].lo, scene.goals[0].axis[se2::kTheta].lo + turn, 1e-12);
    EXPECT_NEAR(s.goals[0].center()[0], c[0], 1e-12) << "the pivot is the goal's centre";
  }
}

// The controller keeps its belief, the world changes: a waypoint controller aimed at where the hole
// was succeeds less often when it is 0.05 (twice the play) away, and the perturbed world's own
// physics (friction, body size, noise) reach the trials.
TEST(Perturbation, TheControllerKeepsItsBeliefInAChangedWorld) {
  const Scene scene = load_scene("peg_in_hole");
  const auto engine = make_engine(scene);
  const WaypointPlan wp = make_waypoint_plan(scene, *engine->make_checker());
  const auto factory = [&] { return std::make_unique<WaypointController>(wp); };
  const EvalOptions opt = cmdp_test::trials(300, 0);
  const Evaluation nominal = evaluate(scene, *engine, factory, opt, nullptr);
  // (A body 1.1 times as large leaves 0.0025 of play per side; at 1.05, 0.015, Box2D at its finer
  // length factor finds it about as easy as the nominal 0.0275.)
  for (const char* item : {"shift=0.05,0", "body_scale=1.1", "sigma=0.8"}) {
    const Scene world = perturbed(scene, parse_perturbation({item}));
    const Evaluation e = evaluate(world, *make_engine(world), factory, opt, nullptr);
    EXPECT_LT(e.success_rate, nominal.ci_lo) << item << ": " << e.successes << " vs " << nominal.successes;
  }
}

// SE3: the fixture's solids and the goal move together in x and y, the body scales about its pivot,
// friction and noise change as in SE2, and the shifted plate reaches the engine (a peg standing in
// the hole is in collision once the hole has moved); a turn is refused.
TEST(Perturbation, Se3FixtureShiftsWithItsGoal) {
  const Scene nominal = load_scene("peg_in_hole_3d");
  Perturbation p = parse_perturbation({"shift=0.3,-0.1", "friction=1.5", "sigma=0.3", "body_scale=1.1"}, "--perturb");
  const Scene s = perturbed(nominal, p);
  ASSERT_EQ(s.solids().obstacles.size(), nominal.solids().obstacles.size());
  for (std::size_t k = 0; k < s.solids().obstacles.size(); ++k)
    for (std::size_t i = 0; i < s.solids().obstacles[k].size(); ++i) {
      EXPECT_DOUBLE_EQ(s.solids().obstacles[k][i].x, nominal.solids().obstacles[k][i].x + 0.3);
      EXPECT_DOUBLE_EQ(s.solids().obstacles[k][i].y, nominal.solids().obstacles[k][i].y - 0.1);
      EXPECT_EQ(s.solids().obstacles[k][i].z, nominal.solids().obstacles[k][i].z);
    }
  EXPECT_DOUBLE_EQ(s.goals[0].axis[se3::kX].mid(), nominal.goals[0].axis[se3::kX].mid() + 0.3);
  EXPECT_DOUBLE_EQ(s.goals[0].axis[se3::kY].mid(), nominal.goals[0].axis[se3::kY].mid() - 0.1);
  EXPECT_EQ(s.goals[0].axis[se3::kRz].lo, nominal.goals[0].axis[se3::kRz].lo);
  EXPECT_DOUBLE_EQ(s.solids().body[0][0].z, 1.1 * nominal.solids().body[0][0].z);
  EXPECT_EQ(s.physics.friction, 1.5);
  EXPECT_EQ(s.noise.sigma, std::vector<double>(6, 0.3));

  Pose in_hole;  // the peg upright, its tip half way down the nominal hole
  in_hole[se3::kZ] = 0.5;
  EXPECT_TRUE(make_engine(nominal)->make_checker()->is_valid(in_hole));
  EXPECT_FALSE(make_engine(perturbed(nominal, parse_perturbation({"shift=0.3,0"}, "--perturb")))->make_checker()->is_valid(in_hole));
  try {
    perturbed(nominal, parse_perturbation({"rotate=0.1"}, "--perturb"));
    FAIL() << "a turn of an SE3 fixture was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rotate: SE3 fixtures can be shifted (shift_x, shift_y), not turned (rotate)"), std::string::npos) << e.what();
  }
}
