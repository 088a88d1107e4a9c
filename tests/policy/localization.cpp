// Finding the fixture by touch (policy/localizing_executor.hpp): the candidate grid, the frames the
// plan acts in, a filter that learns only from contact, and plans that find a moved hole.
#include "cmdp/policy/localizing_executor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/box2d.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/noise.hpp"
#include "test_support.hpp"

using namespace cmdp;

namespace {

Scene localized(const std::string& name, const std::vector<std::string>& items) {
  Scene s = load_scene(name);
  s.localize = parse_localization(items);
  return s;
}

// The same command throughout: what the filter sees is then the physics alone.
using Constant = cmdp_test::ConstantController;

}  // namespace

TEST(Localization, TheGridSpansEveryRangeAtMostAStepApart) {
  const Scene scene = load_scene("peg_in_hole");
  Localization loc = parse_localization({"shift_x=-0.05,0.05", "step=0.005"});
  auto grid = localization_grid(scene, loc, "test");
  ASSERT_EQ(grid.size(), 21u);
  EXPECT_DOUBLE_EQ(grid.front().dx, -0.05);
  EXPECT_DOUBLE_EQ(grid.back().dx, 0.05);
  EXPECT_NEAR(grid[10].dx, 0.0, 1e-15);
  for (const auto& c : grid) EXPECT_EQ(c.dy, 0.0);

  // No step: the widest range / 20; a step that does not divide a range makes it a little narrower.
  loc = parse_localization({"shift_x=-0.05,0.05", "shift_y=0,0.02"});
  EXPECT_DOUBLE_EQ(loc.grid_step(), 0.005);
  EXPECT_EQ(localization_grid(scene, loc, "test").size(), 21u * 5u);
  loc = parse_localization({"rotate=-0.1,0.1", "step=0.03"});
  grid = localization_grid(scene, loc, "test");
  ASSERT_EQ(grid.size(), 8u);  // 0.2 / 0.03 -> 7 spaces of 0.0286
  EXPECT_LE(grid[1].angle - grid[0].angle, 0.03);

  // What the plan file stores reads back the same.
  loc = parse_localization({"shift_x=-0.05,0.05", "rotate=-0.02,0.02", "step=0.01"});
  std::vector<std::string> items;
  const std::string text = loc.text();
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t semi = std::min(text.find(';', at), text.size());
    items.push_back(text.substr(at, semi - at));
    at = semi + 1;
  }
  EXPECT_EQ(parse_localization(items).text(), text);

  // Too many candidates, the wrong keys, SE3 turns: refused with what is wrong.
  try {
    localization_grid(scene, parse_localization({"shift_x=-1,1", "shift_y=-1,1", "step=0.01"}), "here");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("40401 candidate fixtures (at most 1000)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_localization({"friction=0.1,1"}), InputError);
  EXPECT_THROW(parse_localization({"step=0.01"}), InputError);
  EXPECT_THROW(parse_localization({"shift_x=-0.05,0.05", "step=0"}), InputError);
  EXPECT_THROW(parse_localization({"shift_x=-0.05,0.05", "step=0.01", "step=0.02"}), InputError);
  EXPECT_THROW(localization_grid(load_scene("peg_in_hole_3d"), parse_localization({"rotate=-0.1,0.1"}), "x"), InputError);
}

// The plan acts in the fixture's frame: stepping the scene's simulator from the pose the plan sees,
// with the command turned into that frame, is stepping the world's (to float rounding).
TEST(Localization, TheFixtureFrameIsTheOneTheEngineSees) {
  const Scene scene = load_scene("peg_in_hole");
  const auto engine = make_engine(scene);
  const auto world_sim = engine->make_simulator();
  const auto scene_sim = engine->make_simulator();
  const World w = fixture_world(scene, 0.03, -0.01, 0.04);
  world_sim->set_world(w);
  const double c = std::cos(0.04), s = std::sin(0.04);
  const Pose poses[] = {{0.01, 0.3, 0.02}, {-0.02, 1.0, 0.1}, {0.3, 1.03, -0.05}};
  const Twist commands[] = {{{0.0, -1.0, 0.0}}, {{0.7, -0.7, 0.0}}, {{-0.5, -0.5, 0.7}}};
  int moved = 0;
  for (const Pose& p : poses)
    for (const Twist& u : commands) {
      // The command the plan gives in its frame, and what the robot is told.
      const Twist in_scene{{c * u[0] + s * u[1], -s * u[0] + c * u[1], u[2]}};
      const Twist told = from_fixture_frame(scene, w, in_scene);
      EXPECT_NEAR(told[0], u[0], 1e-12);
      EXPECT_NEAR(told[1], u[1], 1e-12);
      const Pose in_world = world_sim->propagate(p, told, Twist{}, scene.physics.dt);
      const Pose in_frame = scene_sim->propagate(to_fixture_frame(scene, w, p), in_scene, Twist{}, scene.physics.dt);
      const Pose back = to_fixture_frame(scene, w, in_world);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], in_frame[k], 2e-4) << k;
      moved += scene.space->distance(in_world, p) > 1e-3;
    }
  EXPECT_GE(moved, 6);  // not a test of bodies at rest
}

// Dropped straight down onto a hole moved 0.05 right, the peg lands on its left edge. In free
// flight every candidate predicts the same, and the belief does not move; on landing, the candidates
// under which the peg would have dropped in (the hole within its play of where it is) fall behind,
// and the estimate leaves the scene's fixture.
TEST(Localization, OnlyContactTellsTheCandidatesApart) {
  const Scene scene = localized("peg_in_hole", {"shift_x=-0.05,0.05", "step=0.005"});
  const auto engine = make_engine(scene);
  LocalizingExecutor ex(scene, *engine, std::make_unique<Constant>(Twist{{0.0, -1.0, 0.0}}));
  const auto world = engine->make_simulator();
  world->set_world(fixture_world(scene, 0.05, 0.0, 0.0));
  Pose pose{0.0, 1.35, 0.0};  // the tip 0.35 above the surface
  ex.reset();
  EXPECT_EQ(ex.candidates()[ex.estimate()].dx, 0.0);
  int free_steps = 0;
  for (int step = 0; step < 5; ++step) {  // three steps of flight, then it lands
    const Twist u = ex.act(pose);
    const bool free = world->clearance(pose) > 0.15;  // away from every candidate's fixture
    pose = world->propagate(pose, u, Twist{}, scene.physics.dt);
    if (free && step > 0) {
      ++free_steps;
      for (double w : ex.log_weights()) EXPECT_EQ(w, 0.0) << "free flight told a candidate apart";
    }
  }
  ex.act(pose);  // the last step's update
  EXPECT_GE(free_steps, 1);
  EXPECT_NEAR(pose[1], 1.0, 0.03) << "resting on the surface";
  const auto& w = ex.log_weights();
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double d = ex.candidates()[i].dx;
    if (std::abs(d) < 0.01) {
      EXPECT_LT(w[i], -2.0) << "candidate " << d << " would have let it drop in";
    }
  }
  EXPECT_GT(w[20], -1.0) << "the true fixture is among the most likely";
  EXPECT_GE(std::abs(ex.candidates()[ex.estimate()].dx), 0.01);
}

// The same in SE3 (Bullet moves its fixture in x and y): the square peg dropped onto a hole moved
// 0.05 in x puts the candidates under which it would have gone in, or tipped the other way, behind.
TEST(Localization, OnlyContactTellsTheCandidatesApartInSe3) {
  const Scene scene = localized("peg_in_hole_3d", {"shift_x=-0.05,0.05", "step=0.01"});
  const auto engine = make_engine(scene);
  Twist down;
  down[2] = -1.0;
  LocalizingExecutor ex(scene, *engine, std::make_unique<Constant>(down));
  const auto world = engine->make_simulator();
  world->set_world(fixture_world(scene, 0.05, 0.0, 0.0));
  Pose pose;
  pose[2] = 1.35;
  ex.reset();
  for (int step = 0; step < 5; ++step) {
    const Twist u = ex.act(pose);
    const bool free = world->clearance(pose) > 0.15;
    pose = world->propagate(pose, u, Twist{}, scene.physics.dt);
    if (free && step > 0) {
      for (double w : ex.log_weights()) EXPECT_EQ(w, 0.0) << "free flight told a candidate apart";
    }
  }
  ex.act(pose);
  EXPECT_NEAR(pose[2], 1.0, 0.03) << "resting on the plate";
  const auto& w = ex.log_weights();
  ASSERT_EQ(w.size(), 11u);
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (std::abs(ex.candidates()[i].dx) < 0.01) {
      EXPECT_LT(w[i], -2.0) << "candidate " << ex.candidates()[i].dx << " would have let it drop in";
    }
  }
  // Landing on the hole's -x edge tips the peg towards +x: holes moved the other way are behind too,
  // and the estimate is on the side the hole went (the tipping, one noise-free step, does not single
  // out 0.05 among 0.02-0.05).
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (ex.candidates()[i].dx < 0.0) {
      EXPECT_LT(w[i], -2.0) << "candidate " << ex.candidates()[i].dx;
    }
  }
  EXPECT_GE(ex.candidates()[ex.estimate()].dx, 0.02);
}

// End to end on peg_in_hole with the hole 0.05 off (twice its play): the nominal plan's executor
// finds it by touch where the plain executor jams; in the world as planned it costs nothing; the
// same trials whatever the thread count; the plan file keeps the block.
TEST(LocalizingExecutor, FindsAMovedHoleByTouch) {
  const Scene nominal = load_scene("peg_in_hole");
  const Scene scene = localized("peg_in_hole", {"shift_x=-0.05,0.05", "step=0.005"});
  const auto engine = make_engine(nominal);
  const auto plan = make_plan(nominal, *engine, default_options(Method::Composite), Method::Composite);
  const Scene world = perturbed(nominal, parse_perturbation({"shift=0.05,0"}));
  const auto world_engine = make_engine(world);
  const auto run = [&](const Scene& belief, const Scene& in, const Engine& in_engine, int threads) {
    EvalOptions eo = cmdp_test::trials(150, 0);
    eo.threads = threads;
    return evaluate(in, in_engine, [&] { return make_executor(belief, *engine, *plan); }, eo, nullptr);
  };
  const Evaluation plain = run(nominal, world, *world_engine, 2), found = run(scene, world, *world_engine, 2);
  EXPECT_LT(plain.success_rate, 0.85) << plain.successes;
  EXPECT_GE(found.success_rate, 0.95) << found.successes;
  const Evaluation one = run(scene, world, *world_engine, 1);
  ASSERT_EQ(one.results.size(), found.results.size());
  for (std::size_t i = 0; i < one.results.size(); ++i) {
    EXPECT_EQ(one.results[i].success, found.results[i].success) << i;
    EXPECT_EQ(one.results[i].steps, found.results[i].steps) << i;
  }
  const Evaluation home = run(scene, nominal, *engine, 2), home_plain = run(nominal, nominal, *engine, 2);
  EXPECT_GE(home.success_rate, home_plain.success_rate - 0.02) << home.successes << " vs " << home_plain.successes;

  const std::string file = (std::filesystem::temp_directory_path() / "cmdp_localized_plan.h5").string();
  write_plan_file(file, scene, engine->info(), default_options(Method::Composite), *plan, {});
  const PlanArtifact back = read_plan_file(file);
  EXPECT_EQ(back.scene.localize.text(), scene.localize.text());
  std::filesystem::remove(file);
}

// Running ahead (a robot's loop: the step's simulations on the executor's own thread while the robot
// moves, Controller::run_ahead) gives the same trials as simulating in act(), and along a trial the
// same command bits. Run under ThreadSanitizer too (scripts/sanitize.sh).
TEST(LocalizingExecutor, RunningAheadGivesTheSameCommands) {
  const Scene nominal = load_scene("peg_in_hole");
  const Scene scene = localized("peg_in_hole", {"shift_x=-0.05,0.05", "step=0.01"});
  const auto engine = make_engine(nominal);
  const auto plan = make_plan(nominal, *engine, cmdp_test::plan_options(800, 0), Method::Composite);
  const Scene world = perturbed(nominal, parse_perturbation({"shift=0.05,0"}));
  const auto world_engine = make_engine(world);
  EvalOptions eo = cmdp_test::trials(16, 0);
  eo.threads = 2;
  const auto run = [&](bool ahead) {
    return evaluate(world, *world_engine, [&] {
      auto c = make_executor(scene, *engine, *plan);
      c->run_ahead(ahead);
      return c;
    }, eo, nullptr);
  };
  const Evaluation inline_ = run(false), ahead = run(true);
  for (std::size_t i = 0; i < ahead.results.size(); ++i) {
    EXPECT_EQ(ahead.results[i].success, inline_.results[i].success) << i;
    EXPECT_EQ(ahead.results[i].steps, inline_.results[i].steps) << i;
  }
  const auto sim = world_engine->make_simulator();
  const auto noise = make_noise_model(world);
  auto sync = make_executor(scene, *engine, *plan), early = make_executor(scene, *engine, *plan);
  early->run_ahead(true);
  std::vector<Pose> path;
  rollout(world, *noise, *sync, *sim, 0, 3, &path);
  sync->reset();
  early->reset();
  for (const Pose& p : path) {
    const Twist a = sync->act(p), b = early->act(p);
    for (int i = 0; i < 3; ++i) ASSERT_EQ(a[i], b[i]);
  }
  early->settle();
  early->run_ahead(false);  // and back: the worker's last job finished, none left behind
  EXPECT_EQ(early->act(path.front())[0], sync->act(path.front())[0]);
}
