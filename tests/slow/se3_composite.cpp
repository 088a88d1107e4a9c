// A composite plan of peg_in_hole_3d on Bullet through the whole pipeline: deterministic across
// threads, written and read back whole, evaluated alike from the file, and run in MuJoCo.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"

using namespace cmdp;

TEST(Se3Pipeline, CompositePlansAreDeterministicAndStoredWhole) {
  const Scene scene = load_scene("peg_in_hole_3d");
  const auto engine = make_engine(scene);
  PlanOptions o = default_options(Method::Composite);
  o.samples = 200;
  o.samples_per_action = 2;
  o.composite.refine_rounds = 1;
  o.composite.refine_trials = 50;
  o.composite.entry_rounds = 0;  // a small plan at fixed sizes (growth's own tests: tests/mdp/entry_states.cpp)
  RunSettings one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = make_plan(scene, *engine, o, Method::Composite, one);
  const auto b = make_plan(scene, *engine, o, Method::Composite, two);
  EXPECT_GT(a->mdp.num_states(), 200u);
  EXPECT_GT(a->mdp.option_target.size(), 0u);
  EXPECT_EQ(a->mdp.check(), "");
  EXPECT_EQ(transitions_digest(a->mdp), transitions_digest(b->mdp));
  EXPECT_EQ(a->solution.value, b->solution.value);
  const std::string path = (std::filesystem::temp_directory_path() / "cmdp_se3_plan.h5").string();
  write_plan_file(path, scene, engine->info(), o, *a, Provenance{});
  const PlanArtifact back = read_plan_file(path);
  EXPECT_EQ(back.digest, transitions_digest(a->mdp));
  EXPECT_EQ(back.scene.space->name(), "se3");
  EXPECT_EQ(back.plan->mdp.state_dim, 6);
  EvalOptions eo;
  eo.trials = 20;
  const auto factory_a = [&] { return make_executor(scene, *engine, *a); };
  const auto read_engine = make_engine(back.scene, back.engine, path);
  const auto factory_back = [&] { return make_executor(back.scene, *read_engine, *back.plan); };
  eo.threads = 1;
  const Evaluation ea = evaluate(scene, *engine, factory_a, eo, nullptr);
  eo.threads = 2;
  const Evaluation eb = evaluate(back.scene, *read_engine, factory_back, eo, nullptr);
  EXPECT_EQ(ea.successes, eb.successes);
  for (int t = 0; t < eo.trials; ++t) EXPECT_EQ(ea.results[t].steps, eb.results[t].steps) << t;
  std::filesystem::remove(path);

  // The same plan run in MuJoCo (issue 33): its trials are as deterministic there. (How well plans
  // transfer is measured at full size in docs/engines-3d.md; this small plan reaches no goal.)
  EngineOptions other_engine;
  other_engine.name = "mujoco";
  const auto mujoco = make_engine(scene, other_engine);
  eo.threads = 1;
  const Evaluation m1 = evaluate(scene, *mujoco, factory_a, eo, nullptr);
  eo.threads = 2;
  const Evaluation m2 = evaluate(scene, *mujoco, factory_a, eo, nullptr);
  std::printf("bullet plan: %d of %d in bullet, %d in mujoco\n", ea.successes, eo.trials, m1.successes);
  EXPECT_EQ(m1.successes, m2.successes);
  for (int t = 0; t < eo.trials; ++t) EXPECT_EQ(m1.results[t].steps, m2.results[t].steps) << t;
}
