// Robust planning's worlds (engine/world.hpp): a simulator set to a world behaves like the scene
// changed the same way, the draws are uniform and keyed, and robust plans are deterministic,
// stored whole and more robust than nominal ones.
#include "cmdp/engine/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/rng.hpp"
#include "test_support.hpp"

using namespace cmdp;

namespace {

Scene with_spread(const std::string& name, const std::vector<std::string>& items) {
  Scene s = load_scene(name);
  s.robust = parse_world_spread(items);
  return s;
}

// A world drawn from a spread this narrow is the perturbation at its lower bound, to 1e-9.
World narrow_world(const Scene& scene, const std::string& key, double value) {
  char item[96];
  std::snprintf(item, sizeof item, "%s=%.17g,%.17g", key.c_str(), value, value + 1e-9);
  CounterRng rng(0, Stream::Worlds, 0, 0, 0);
  Scene s = scene;
  s.robust = parse_world_spread({item});
  return draw_world(s, s.robust, rng);
}

// Poses in and on the hole of peg_in_hole, pressed and sliding, and commands into its walls.
// (The pivot is the peg's top: resting on the surface it is at y = 1 plus the skins.)
const Pose kPoses[] = {{0.01, 0.3, 0.02}, {-0.02, 1.0, 0.1}, {0.3, 1.02, -0.05}, {-0.6, 1.015, 0.0}};
const Twist kCommands[] = {{{0.0, -1.0, 0.0}}, {{0.7, -0.7, 0.0}}, {{-0.5, -0.5, 0.7}}};

}  // namespace

// The body relative to the fixture is what contact sees: a simulator whose world moves the fixture
// steps, validates and measures like one made from the scene moved the same way (to float rounding:
// Box2D computes in single precision, in other coordinates).
TEST(World, AMovedFixtureActsLikeTheSceneMovedAlike) {
  const Scene scene = load_scene("peg_in_hole");
  for (const auto& [key, value] : std::vector<std::pair<std::string, double>>{{"shift_x", 0.05}, {"rotate", 0.04}}) {
    SCOPED_TRACE(key);
    const World w = narrow_world(scene, key, value);
    ASSERT_TRUE(w.fixture.has_value());
    // The world's draw is within 1e-9 of `value`; the scene is moved by `value` itself.
    const Perturbation p =
        parse_perturbation({key == "rotate" ? "rotate=" + std::to_string(value) : "shift=" + std::to_string(value) + ",0"});
    const auto moved = make_engine(perturbed(scene, p))->make_simulator();
    const auto sim = make_engine(scene)->make_simulator();
    sim->set_world(w);
    for (const Pose& pose : kPoses) {
      EXPECT_EQ(sim->is_valid(pose), moved->is_valid(pose));
      EXPECT_NEAR(sim->clearance(pose), moved->clearance(pose), 1e-5);
      for (const Twist& u : kCommands) {
        const Pose a = sim->propagate(pose, u, Twist{}, scene.physics.dt);
        const Pose b = moved->propagate(pose, u, Twist{}, scene.physics.dt);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 2e-4) << i;
      }
      const CoerceResult ca = sim->coerce(pose, 50), cb = moved->coerce(pose, 50);
      EXPECT_EQ(ca.ok, cb.ok);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(ca.pose[i], cb.pose[i], 2e-4) << i;
    }
  }
}

// Pushed into the hole's wall at 45 degrees from its normal the peg slides down it with the
// scene's friction (0.5: outside the cone, at sin - mu cos = 0.35 of the command) and sticks with
// the world's (2.5: inside it).
TEST(World, ItsFrictionDecidesBetweenStickAndSlide) {
  const Scene scene = load_scene("peg_in_hole");
  const auto sim = make_engine(scene)->make_simulator();
  const Pose against_wall{-0.2775 + 0.25 + 0.017, 0.2, 0.0};  // skins touching the left wall
  ASSERT_TRUE(sim->in_contact(against_wall));
  const Twist push{{-std::sqrt(0.5), -std::sqrt(0.5), 0.0}};
  const double dt = scene.physics.dt;
  const double slid = against_wall[se2::kY] - sim->propagate(against_wall, push, Twist{}, dt)[se2::kY];
  EXPECT_NEAR(slid / dt, std::sqrt(0.5) - 0.5 * std::sqrt(0.5), 0.05 * 0.354);
  World sticky;
  sticky.friction = 2.5;
  const WorldScope in(*sim, sticky);
  const double stuck = against_wall[se2::kY] - sim->propagate(against_wall, push, Twist{}, dt)[se2::kY];
  EXPECT_LT(std::abs(stuck) / dt, 0.01);
}

// A scope puts the scene back: afterwards every result is the nominal one, bit for bit.
TEST(World, AScopeRestoresTheScene) {
  const Scene scene = load_scene("peg_in_hole");
  const auto engine = make_engine(scene);
  const auto fresh = engine->make_simulator();
  const auto sim = engine->make_simulator();
  World w = narrow_world(scene, "shift_x", 0.03);
  w.friction = 1.7;
  {
    const WorldScope in(*sim, w);
    EXPECT_NE(sim->clearance(kPoses[0]), fresh->clearance(kPoses[0]));
  }
  for (const Pose& pose : kPoses)
    for (const Twist& u : kCommands) {
      const Pose a = sim->propagate(pose, u, Twist{}, scene.physics.dt);
      const Pose b = fresh->propagate(pose, u, Twist{}, scene.physics.dt);
      for (int i = 0; i < 3; ++i) EXPECT_EQ(a[i], b[i]);
    }
}

// Each range is drawn uniformly (bounds, mean and variance of 4000 draws), the same key gives the
// same world, and sigma becomes the noise's scale against the scene's sigma.
TEST(World, DrawsAreUniformInTheirRangesAndKeyed) {
  const Scene scene = with_spread("peg_in_hole", {"shift_x=-0.05,0.05", "friction=0.1,2.5", "sigma=0.167,0.5"});
  const int n = 4000;
  double sum_x = 0, sum_xx = 0, sum_f = 0, sum_s = 0;
  for (int k = 0; k < n; ++k) {
    CounterRng rng(7, Stream::Worlds, static_cast<std::uint64_t>(k), 1, 2);
    const World w = draw_world(scene, scene.robust, rng);
    ASSERT_TRUE(w.fixture.has_value());
    const double x = (*w.fixture)[se2::kX];
    EXPECT_EQ((*w.fixture)[se2::kY], 0.0);
    EXPECT_EQ((*w.fixture)[se2::kTheta], 0.0);
    ASSERT_TRUE(x >= -0.05 && x < 0.05) << x;
    ASSERT_TRUE(w.friction >= 0.1 && w.friction < 2.5) << w.friction;
    const double sigma = w.noise_scale * 0.167;
    ASSERT_TRUE(sigma >= 0.167 - 1e-12 && sigma < 0.5) << sigma;
    sum_x += x, sum_xx += x * x, sum_f += w.friction, sum_s += sigma;
    CounterRng again(7, Stream::Worlds, static_cast<std::uint64_t>(k), 1, 2);
    const World same = draw_world(scene, scene.robust, again);
    EXPECT_EQ((*same.fixture)[se2::kX], x);
    EXPECT_EQ(same.friction, w.friction);
  }
  const double se = 0.1 / std::sqrt(12.0 * n);  // standard error of the shift's mean
  EXPECT_NEAR(sum_x / n, 0.0, 4 * se);
  EXPECT_NEAR(sum_xx / n, 0.01 / 12.0, 0.1 * 0.01 / 12.0);
  EXPECT_NEAR(sum_f / n, 1.3, 4 * 2.4 / std::sqrt(12.0 * n));
  EXPECT_NEAR(sum_s / n, (0.167 + 0.5) / 2, 4 * 0.333 / std::sqrt(12.0 * n));
}

// The noise of an outcome in a world of scale k is k times the same draw.
TEST(World, ItsNoiseScaleScalesTheDraws) {
  const Scene scene = load_scene("peg_in_hole");
  const auto model = make_noise_model(scene);
  for (int k = 0; k < 100; ++k) {
    CounterRng a(3, Stream::Transitions, static_cast<std::uint64_t>(k)), b(3, Stream::Transitions, static_cast<std::uint64_t>(k));
    const EpisodeNoise plain(*model, a), scaled(*model, b, 2.5);
    const Twist u{{0.0, -1.0, 0.0}};
    const Twist w1 = plain.sample(kPoses[0], u, a), w2 = scaled.sample(kPoses[0], u, b);
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(w2[i], 2.5 * w1[i]);
  }
}

// An outcome starts at its state, so its world must admit the state: a peg deep in the hole near its
// left wall rules out holes moved far to the right.
TEST(World, AnOutcomesWorldAdmitsItsState) {
  const Scene scene = with_spread("peg_in_hole", {"shift_x=-0.05,0.05"});
  const auto sim = make_engine(scene)->make_simulator();
  const Pose near_left_wall{-0.02, 0.3, 0.0};  // 0.0075 of play left on its left
  ASSERT_TRUE(sim->is_valid(near_left_wall));
  int right = 0;
  for (int k = 0; k < 500; ++k) {
    CounterRng rng(1, Stream::Worlds, static_cast<std::uint64_t>(k));
    const World w = draw_world_at(scene, scene.robust, *sim, near_left_wall, rng);
    ASSERT_TRUE(w.fixture.has_value());
    const WorldScope in(*sim, w);
    EXPECT_TRUE(sim->is_valid(near_left_wall));
    EXPECT_LT((*w.fixture)[se2::kX], 0.0076);
    right += (*w.fixture)[se2::kX] > 0.0;
  }
  EXPECT_GT(right, 0);
}

TEST(World, SpreadItemsAreCheckedWithClearMessages) {
  const auto refused = [](const std::vector<std::string>& items, const std::string& message) {
    try {
      parse_world_spread(items);
      ADD_FAILURE() << "accepted " << items[0];
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("--robust: error: ", 0), 0u) << e.what();
    }
  };
  refused({"offset=0,1"}, "KEY one of shift_x, shift_y, rotate, friction, sigma");
  refused({"friction"}, "expects KEY=LO,HI");
  refused({"friction=0.5"}, "two numbers LO,HI");
  refused({"friction=0.5,x"}, "two numbers LO,HI");
  refused({"friction=2.5,0.5"}, "lo < hi");
  refused({"friction=-1,0.5"}, "must lie within [0, 100]");
  refused({"sigma=0,0.5"}, "must lie within (0, 100]");
  refused({"rotate=-4,0"}, "must lie within [-3.14159");
  refused({"shift_x=0,0.1", "shift_x=0,0.2"}, "given twice");
  const WorldSpread s = parse_world_spread({"sigma=0.167,0.5", "shift_x=-0.05,0.05"});
  EXPECT_EQ(s.text(), "shift_x=-0.050000000000000003,0.050000000000000003;sigma=0.16700000000000001,0.5");
}

// The scene's robust block reads into the same spread.
TEST(World, TheSceneFormatDeclaresASpread) {
  std::string text = load_scene("peg_in_hole").text;
  text += "robust: {shift_x: [-0.05, 0.05], friction: [0.1, 2.5]}\n";
  const Scene s = parse_scene(text, "spread.yaml");
  ASSERT_TRUE(s.robust.shift_x && s.robust.friction);
  EXPECT_FALSE(s.robust.sigma || s.robust.rotate || s.robust.shift_y);
  EXPECT_EQ(s.robust.shift_x->lo, -0.05);
  EXPECT_EQ(s.robust.friction->hi, 2.5);
}

// A robust composite plan is the same for any thread count, goes through a plan file whole (its
// spread, its persistence rounds, rows summing below 1), and its rounds found traps.
TEST(World, RobustPlansAreDeterministicAndStoredWhole) {
  const Scene scene = with_spread("peg_in_hole", {"shift_x=-0.05,0.05", "friction=0.1,2.5"});
  const auto engine = make_engine(scene);
  PlanOptions po = default_options(Method::Composite);
  po.samples = 1500;
  po.samples_per_action = 4;
  const auto one = make_plan(scene, *engine, po, Method::Composite, cmdp_test::threads(1));
  const auto two = make_plan(scene, *engine, po, Method::Composite, cmdp_test::threads(2));
  EXPECT_EQ(transitions_digest(one->mdp), transitions_digest(two->mdp));
  EXPECT_EQ(one->solution.value, two->solution.value);
  ASSERT_FALSE(one->persistence_failures.empty());
  EXPECT_GT(one->persistence_trapped.front(), 0u);
  EXPECT_EQ(one->persistence_failures, two->persistence_failures);
  double lowest = 1.0;  // some row lost mass to its traps
  for (std::uint64_t r = 0; r + 1 < one->mdp.row_outcomes.size(); ++r) {
    double sum = 0;
    for (std::uint64_t k = one->mdp.row_outcomes[r]; k < one->mdp.row_outcomes[r + 1]; ++k) sum += one->mdp.prob[k];
    lowest = std::min(lowest, sum);
  }
  EXPECT_LT(lowest, 0.99);
  EXPECT_EQ(one->mdp.check(/*partial_rows=*/true), "");
  EXPECT_NE(one->mdp.check(), "") << "a nominal plan's rows must still sum to 1";

  const std::string file = (std::filesystem::temp_directory_path() / "cmdp_robust_plan.h5").string();
  write_plan_file(file, scene, engine->info(), po, *one, {});
  const PlanArtifact back = read_plan_file(file);
  EXPECT_EQ(back.digest, transitions_digest(one->mdp));
  EXPECT_EQ(back.scene.robust.text(), scene.robust.text());
  EXPECT_EQ(back.plan->persistence_failures, one->persistence_failures);
  EXPECT_EQ(back.plan->persistence_trapped, one->persistence_trapped);
  std::filesystem::remove(file);
}
