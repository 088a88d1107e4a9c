// The scale property for the SE3 scenes (issue 31; the SE2 scene's in tests/mdp/scale.cpp):
// peg_in_hole_3d and round_peg_3d and their copies scaled by k in {0.001, 0.02, 50} -- every
// length, dt and the angular weight -- plan to the same success at the scene's own sizes.
#include <gtest/gtest.h>

#include <cstdio>

#include "cmdp/engines/engines.hpp"
#include "cmdp/parameters.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"
#include "scaled_scene.hpp"
#include "test_support.hpp"

using namespace cmdp;

namespace {

std::string builtin_text(const std::string& name) {
  for (const BuiltinScene& b : builtin_scenes())
    if (name == b.name) return b.text;
  throw std::runtime_error("no built-in scene " + name);
}

Evaluation plan_and_evaluate(const Scene& scene, int trials) {
  const auto engine = make_engine(scene);
  const PlanOptions po = default_options(Method::Composite, scene);  // the scene's plan block
  const auto plan = plan_composite(scene, *engine, po, cmdp_test::threads(2));
  return cmdp_test::evaluate_plan(scene, *plan, cmdp_test::trials(trials, 0));
}

}  // namespace

class Scale3d : public ::testing::TestWithParam<const char*> {};

TEST_P(Scale3d, ACopyScaledByKPlansToTheSameSuccess) {
  const std::string name = GetParam();
  constexpr int kTrials = 100;
  const Evaluation base = plan_and_evaluate(load_scene(name), kTrials);
  std::printf("%s: %d of %d\n", name.c_str(), base.successes, kTrials);
  ASSERT_GT(base.successes, 80);
  for (double k : {0.001, 0.02, 50.0}) {
    const Evaluation ev = plan_and_evaluate(parse_scene(cmdp_test::scaled_scene(builtin_text(name), k), "copy.yaml"), kTrials);
    std::printf("%s scaled by %g: %d of %d\n", name.c_str(), k, ev.successes, kTrials);
    const double rate = ev.successes / static_cast<double>(kTrials);
    EXPECT_GE(rate, base.ci_lo) << name << " scaled by " << k;
    EXPECT_LE(rate, base.ci_hi) << name << " scaled by " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenes, Scale3d, ::testing::Values("peg_in_hole_3d", "round_peg_3d"));
