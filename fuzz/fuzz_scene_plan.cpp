// libFuzzer target: a scene that loads (SE2 or SE3) is planned (a tiny full MDP) and evaluated for a few steps,
// so values that load but break the engine are found. Only an InputError may come out.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  cmdp::Scene scene;
  try {
    scene = cmdp::parse_scene(text, "fuzz.yaml");
  } catch (const cmdp::InputError&) {
    return 0;
  }
  scene.step_budget = std::min(scene.step_budget, 5);
  cmdp::PlanOptions po = cmdp::default_options(cmdp::Method::Full);
  po.samples = 8;
  po.goal_samples = 2;
  po.samples_per_action = 1;
  cmdp::RunSettings run;
  run.threads = 1;
  try {
    const auto engine = cmdp::make_engine(scene);  // Box2D for SE2 scenes, Bullet for SE3
    const auto plan = cmdp::plan_full(scene, *engine, po, run);
    cmdp::EvalOptions eo;
    eo.trials = 2;
    eo.threads = 1;
    cmdp::evaluate(scene, *engine, [&] { return cmdp::make_executor(scene, *engine, *plan); }, eo, nullptr);
  } catch (const cmdp::InputError&) {  // e.g. too few valid states in this scene's workspace
  }
  return 0;
}
