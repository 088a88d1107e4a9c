#pragma once
// Plans that several slow tests evaluate, built once: the fixture test SharedPlans.* (run first by
// ctest, tests/CMakeLists.txt) writes them as plan files, and the tests that need them read them.
// A test run on its own, or a file older than this test binary, builds (and writes) the plan
// afresh, so a stale plan is never evaluated.
#include <filesystem>
#include <memory>
#include <string>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/parameters.hpp"
#include "cmdp/planner.hpp"

namespace cmdp_test {

// `name` must say everything that makes the plan (scene variant, method, options).
inline std::unique_ptr<cmdp::Plan> shared_plan(const std::string& name, const cmdp::Scene& scene,
                                               const cmdp::PlanOptions& options, cmdp::Method method,
                                               bool rebuild = false) {
  namespace fs = std::filesystem;
  const fs::path dir = CMDP_SHARED_PLAN_DIR;
  const fs::path path = dir / (name + ".h5");
  std::error_code ec;
  const bool fresh = fs::exists(path, ec) && fs::last_write_time(path, ec) > fs::last_write_time("/proc/self/exe", ec);
  if (fresh && !rebuild) {
    try {
      cmdp::PlanArtifact a = cmdp::read_plan_file(path.string());
      bool same = a.complete && a.plan->method == method;
      for (const cmdp::Parameter& p : cmdp::parameters())
        if (p.in_plan_file()) same = same && p.get(a.options) == p.get(options);
      if (same) {
        cmdp::set_executor_options(scene, options, *a.plan);  // the test's scene (e.g. its noise)
        return std::move(a.plan);
      }
    } catch (const cmdp::InputError&) {
      // damaged or foreign: built again below
    }
  }
  const auto engine = cmdp::make_engine(scene);
  auto plan = cmdp::make_plan(scene, *engine, options, method);
  fs::create_directories(dir, ec);
  cmdp::write_plan_file(path.string(), scene, engine->info(), options, *plan, cmdp::Provenance{});
  return plan;
}

}  // namespace cmdp_test

#include "cmdp/scene.hpp"
#include "test_support.hpp"

namespace cmdp_test {

// The narrow corridor without noise, with goal region `goal` alone (0 angled_first, 1 blunt_first).
inline cmdp::Scene noise_free_corridor(std::size_t goal) {
  cmdp::Scene scene = cmdp::load_scene("narrow_corridor");
  scene.noise.sigma.assign(scene.noise.sigma.size(), 0.0);
  scene.goals = {scene.goals.at(goal)};
  return scene;
}

// Its default composite plan (5000 states, M = 8, seed 1), shared by the corridor tests.
inline std::unique_ptr<cmdp::Plan> noise_free_corridor_plan(std::size_t goal, bool rebuild = false) {
  const cmdp::Scene scene = noise_free_corridor(goal);
  return shared_plan("corridor_noise_free_" + scene.goals[0].name + "_composite_5000_seed1", scene,
                     plan_options(5000, 1), cmdp::Method::Composite, rebuild);
}

}  // namespace cmdp_test
