// libFuzzer target: cmdp_act's protocol (cmdp/act_lines.hpp) over a tiny SE2 and a tiny SE3 plan,
// planned once at start-up. An input's first byte picks the plan (odd: SE3); the rest is
// NUL-separated: the options, then the stdin text (its lines answered in order). Only an InputError may come out, and every
// answer is a command within the limits set or a zero one.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cmdp/act_lines.hpp"
#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/planner.hpp"

namespace {

std::unique_ptr<cmdp::PlanRuntime> tiny_plan(const std::string& scene_name, std::size_t samples) {
  const cmdp::Scene scene = cmdp::load_scene(scene_name);
  const auto engine = cmdp::make_engine(scene);
  cmdp::PlanOptions po = cmdp::default_options(cmdp::Method::Composite);
  po.samples = samples;
  po.goal_samples = 5;
  po.samples_per_action = 2;
  po.composite.refine_rounds = 0;
  po.composite.entry_rounds = 0;
  cmdp::RunSettings run;
  run.threads = 1;
  const auto plan = cmdp::make_plan(scene, *engine, po, cmdp::Method::Composite, run);
  const std::string file = (std::filesystem::temp_directory_path() / ("cmdp_fuzz_act_" + scene_name + ".h5")).string();
  cmdp::write_plan_file(file, scene, engine->info(), po, *plan, {});
  auto runtime = std::make_unique<cmdp::PlanRuntime>(file);
  std::filesystem::remove(file);
  return runtime;
}

std::unique_ptr<cmdp::PlanRuntime> se2, se3;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  se2 = tiny_plan("peg_in_hole", 100);
  se3 = tiny_plan("peg_in_hole_3d", 20);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  cmdp::PlanRuntime& runtime = (data[0] & 1) ? *se3 : *se2;
  std::vector<std::string> parts(1);
  for (std::size_t i = 1; i < size && parts.size() < 32; ++i) {
    if (data[i] == 0) parts.emplace_back();
    else parts.back().push_back(static_cast<char>(data[i]));
  }
  const std::string text = parts.back();
  parts.pop_back();
  runtime.reset();
  runtime.set_step_budget(runtime.scene().step_budget);
  try {
    runtime.set_frames({});
    runtime.set_limits({});
    cmdp::configure_act(runtime, parts);
  } catch (const cmdp::InputError&) {
    return 0;
  }
  std::istringstream lines(text);
  std::string line;
  for (long n = 1; std::getline(lines, line) && n <= 64; ++n) {
    std::string answer;
    try {
      answer = cmdp::answer_act_line(runtime, line, n);
    } catch (const cmdp::InputError&) {
      continue;
    }
    if (answer.empty() || answer.find(" acting") == std::string::npos) continue;
    // An acting command is finite and within the limits set.
    std::istringstream in(answer);
    const int lengths = runtime.scene().space->length_axes(), dim = runtime.scene().space->twist_dim();
    double v[6] = {}, speed = 0, turn = 0;
    for (int i = 0; i < dim; ++i) in >> v[i];
    for (int i = 0; i < dim; ++i) (i < lengths ? speed : turn) += v[i] * v[i];
    const cmdp::SafetyLimits& limits = runtime.limits();
    if (!std::isfinite(speed) || !std::isfinite(turn) ||
        (limits.max_speed > 0 && std::sqrt(speed) > limits.max_speed * (1 + 1e-15)) ||
        (limits.max_angular_speed > 0 && std::sqrt(turn) > limits.max_angular_speed * (1 + 1e-15)))
      __builtin_trap();
  }
  return 0;
}
