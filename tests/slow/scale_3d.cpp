// The scale property for the SE3 scenes (issue 31; the SE2 scene's in tests/mdp/scale.cpp): a scene
// and its copies scaled by k -- every length, dt and the angular weight -- plan to the same success.
// In CI: peg_in_hole_3d at small sizes, k = 0.001 and 50. The study (CMDP_SCALE_STUDY=1): both SE3
// scenes at their own sizes, k in {0.001, 0.02, 50}, 100 trials each -- 100 of 100 for every copy of
// both (2026-12-20, on 2 cores shared with other work: 45 minutes for round_peg_3d, 12 for
// peg_in_hole_3d).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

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

Evaluation plan_and_evaluate(const Scene& scene, int trials, bool small) {
  const auto engine = make_engine(scene);
  PlanOptions po = default_options(Method::Composite, scene);  // the scene's plan block
  if (small) {
    po.samples = 300;
    po.composite.refine_rounds = 2;
    po.composite.entry_rounds = 0;  // the sizes of its figures, planned before plans grew (their test: tests/mdp/entry_states.cpp)
    po.composite.option_samples = 8;  // and before SE3 plans flew 4 flights per option: 74 of 100 at 4
  }
  const auto plan = plan_composite(scene, *engine, po, cmdp_test::threads(2));
  return cmdp_test::evaluate_plan(scene, *plan, cmdp_test::trials(trials, 0));
}

void expect_the_same_success(const std::string& name, const std::vector<double>& ks, bool small) {
  constexpr int kTrials = 100;
  const Evaluation base = plan_and_evaluate(load_scene(name), kTrials, small);
  std::printf("%s: %d of %d\n", name.c_str(), base.successes, kTrials);
  ASSERT_GT(base.successes, 80);
  for (double k : ks) {
    const Evaluation ev =
        plan_and_evaluate(parse_scene(cmdp_test::scaled_scene(builtin_text(name), k), "copy.yaml"), kTrials, small);
    std::printf("%s scaled by %g: %d of %d\n", name.c_str(), k, ev.successes, kTrials);
    const double rate = ev.successes / static_cast<double>(kTrials);
    EXPECT_GE(rate, base.ci_lo) << name << " scaled by " << k;
    EXPECT_LE(rate, base.ci_hi) << name << " scaled by " << k;
  }
}

}  // namespace

TEST(Scale3d, ACopyScaledByKPlansToTheSameSuccess) { expect_the_same_success("peg_in_hole_3d", {0.001, 50.0}, true); }

class Scale3dStudy : public ::testing::TestWithParam<const char*> {};

TEST_P(Scale3dStudy, ACopyScaledByKPlansToTheSameSuccess) {
  if (!std::getenv("CMDP_SCALE_STUDY")) GTEST_SKIP() << "the study runs with CMDP_SCALE_STUDY=1 (about an hour)";
  expect_the_same_success(GetParam(), {0.001, 0.02, 50.0}, false);
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenes, Scale3dStudy, ::testing::Values("peg_in_hole_3d", "round_peg_3d"));
