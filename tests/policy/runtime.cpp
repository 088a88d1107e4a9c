// The control-loop runtime (include/cmdp/runtime.hpp): a plan file loaded as a robot would load
// it gives the commands `cmdp evaluate` executes, trial by trial and bit for bit; what is not a
// complete plan is refused; the example program answers poses on stdin.
#include "cmdp/runtime.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/noise.hpp"
#include "loop_rate.hpp"
#include "scaled_scene.hpp"
#include "test_support.hpp"

using namespace cmdp;

namespace {

std::string small_composite_plan_file(const std::string& name) {
  const Scene scene = load_scene("peg_in_hole");
  const auto engine = make_engine(scene);
  const PlanOptions po = cmdp_test::plan_options(800, 0);
  const auto plan = make_plan(scene, *engine, po, Method::Composite);
  const std::string file = (std::filesystem::temp_directory_path() / ("cmdp_runtime_" + name + ".h5")).string();
  write_plan_file(file, scene, engine->info(), po, *plan, {});
  return file;
}

// `command` run by the shell, its stdout and stderr; `code` its exit status.
std::string shell(const std::string& command, int& code) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

// The runtime as the simulator's controller: planner poses out to it in the scene's units, its
// twists back to unit commands.
struct RuntimeInTheLoop final : Controller {
  explicit RuntimeInTheLoop(PlanRuntime& r) : runtime(r) {}
  PlanRuntime& runtime;
  void reset() override { runtime.reset(); }
  Twist act(const Pose& pose) override {
    return twist_to_planner(runtime.scene(), runtime.act(pose_to_scene(runtime.scene(), pose)));
  }
};

}  // namespace

// peg_in_hole drawn in metres at a hundredth of its size, moved at 0.01 m/s with the same dt (the
// same task): the runtime takes poses in metres and answers in m/s and rad/s -- the executor's unit
// commands times the speed and, for the rotation, speed / scale = 1 rad/s.
TEST(Runtime, SpeaksTheScenesUnits) {
  YAML::Node root;
  for (const BuiltinScene& b : builtin_scenes())
    if (std::string(b.name) == "peg_in_hole") root = YAML::Load(cmdp_test::scaled_scene(b.text, 0.01));
  root["units"] = "m";
  root["physics"]["dt"] = 0.1;
  root["physics"]["speed"] = 0.01;
  YAML::Emitter text;
  text.SetDoublePrecision(17);
  text << root;
  const Scene scene = parse_scene(text.c_str(), "peg_in_metres.yaml");
  ASSERT_EQ(scene.units.length, "m");
  ASSERT_DOUBLE_EQ(scene.units.scale, 0.01);
  const auto engine = make_engine(scene);
  const PlanOptions po = cmdp_test::plan_options(600, 0);
  const auto plan = make_plan(scene, *engine, po, Method::Composite);
  const std::string file = (std::filesystem::temp_directory_path() / "cmdp_runtime_metres.h5").string();
  write_plan_file(file, scene, engine->info(), po, *plan, {});
  PlanRuntime runtime(file);
  EXPECT_DOUBLE_EQ(runtime.scene().units.scale, 0.01);
  EXPECT_NEAR(scene.physics.dt, 0.1, 1e-12);  // planner time: a step of 0.1 scale, as the original's
  auto executor = make_executor(scene, *engine, *plan);
  const Pose above{0.003, 0.022, 0.1};  // metres: 0.3 scales right of the hole, 2.2 above the plate
  const Pose planner = pose_to_planner(scene, above);
  EXPECT_NEAR(planner[0], 0.3, 1e-12);
  const Twist unit = executor->act(planner), out = runtime.act(above);
  EXPECT_DOUBLE_EQ(out[0], unit[0] * 0.01);
  EXPECT_DOUBLE_EQ(out[1], unit[1] * 0.01);
  EXPECT_DOUBLE_EQ(out[2], unit[2] * 1.0);
  // In the goal, in metres: reached; a pose 5 m away is outside, said in metres.
  runtime.reset();
  EXPECT_EQ(runtime.decide(Pose{0.0, 0.001, 0.0}).status, DecisionStatus::Reached);
  const Decision far = runtime.decide(Pose{5.0, 0.01, 0.0});
  EXPECT_EQ(far.status, DecisionStatus::Outside);
  EXPECT_EQ(far.command[0], 0.0);
  std::filesystem::remove(file);
}

TEST(Runtime, GivesTheCommandsEvaluateExecutes) {
  const std::string file = small_composite_plan_file("evaluate");
  const PlanArtifact art = read_plan_file(file);
  const auto engine = make_engine(art.scene, art.engine, file);
  EvalOptions eo = cmdp_test::trials(40, 3);
  const Evaluation ev =
      evaluate(art.scene, *engine, [&] { return make_executor(art.scene, *engine, *art.plan); }, eo, nullptr);
  PlanRuntime runtime(file);
  RuntimeInTheLoop in_loop(runtime);
  const auto sim = engine->make_simulator();
  const auto noise = make_noise_model(art.scene);
  for (int trial = 0; trial < eo.trials; ++trial) {
    std::vector<Pose> path;
    const TrialResult r = rollout(art.scene, *noise, in_loop, *sim, eo.seed, static_cast<std::uint64_t>(trial), &path);
    EXPECT_EQ(r.success, ev.results[trial].success) << trial;
    EXPECT_EQ(r.steps, ev.results[trial].steps) << trial;
    if (trial != 0) continue;
    // Along that path, the commands of the runtime and of a fresh executor are the same bits.
    auto executor = make_executor(art.scene, *engine, *art.plan);
    runtime.reset();
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const Twist a = runtime.act(path[k]), b = executor->act(path[k]);
      for (int i = 0; i < 3; ++i) ASSERT_EQ(a[i], b[i]) << "step " << k;
    }
  }
  EXPECT_GT(ev.successes, 0);
  std::filesystem::remove(file);
}

TEST(Runtime, RefusesWhatIsNotACompletePlan) {
  const auto refused = [](const std::string& file, const std::string& message) {
    try {
      PlanRuntime r(file);
      ADD_FAILURE() << "loaded " << file;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(file + ":", 0), 0u) << e.what();
    }
  };
  refused("/nonexistent/plan.h5", "error");
  const Scene scene = load_scene("peg_in_hole");
  const auto engine = make_engine(scene);
  const PlanOptions po = cmdp_test::plan_options(300, 0);
  const auto partial = sample_plan(scene, *engine, po, Method::Composite);
  const std::string file = (std::filesystem::temp_directory_path() / "cmdp_runtime_partial.h5").string();
  write_partial_plan_file(file, scene, engine->info(), po, *partial);
  refused(file, "this plan is unfinished");
  std::filesystem::remove(file);
}

// examples/act_from_stdin.cpp: a command per pose line, a new execution at an empty line, the same
// commands as the runtime in this process; a bad line is refused at its line number, exit code 2.
TEST(Runtime, TheExampleLoopAnswersPosesOnStdin) {
  const std::string file = small_composite_plan_file("example");
  const auto run = [&](const std::string& input, int& code) {
    return shell("printf '" + input + "' | " + std::string(CMDP_ACT_EXE) + " " + file, code);
  };
  int code = -1;
  const std::string out = run("0.3 2.3 0.1\\n0.2 1.6 0\\n\\n0.3 2.3 0.1\\n", code);
  ASSERT_EQ(code, 0) << out;
  PlanRuntime runtime(file);
  std::ostringstream expected;
  for (const Pose& p : {Pose{0.3, 2.3, 0.1}, Pose{0.2, 1.6, 0.0}, Pose{0.3, 2.3, 0.1}}) {
    if (p[1] == 2.3 && expected.tellp() > 0) runtime.reset();
    const Twist u = runtime.act(p);
    char line[128];
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g acting\n", u[0], u[1], u[2]);
    expected << line;
  }
  EXPECT_EQ(out, expected.str());
  const std::string bad = run("0.3 2.3 0.1\\n0.3 x 0.1\\n", code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(bad.find("stdin:2: error: expected 3 numbers (a pose), or 4 (the time in seconds, then the pose), got '0.3 x 0.1'"), std::string::npos) << bad;
  // A measurement beyond the scene's limits, or not finite, is a fault told on its line, not an exit.
  const std::string far = run("0.5 0.05 1e200\n0.3 2.3 0.1\n\n0.3 nan 0.1\n", code);
  EXPECT_EQ(code, 0);
  EXPECT_EQ(far, "0 0 0 fault the measured pose: theta must be a finite number within +-100\n"
                 "0 0 0 fault the measured pose: theta must be a finite number within +-100\n"
                 "0 0 0 fault the measured pose is not finite: y = nan\n") << far;
  EXPECT_THROW(runtime.act(Pose{2000.0, 1.0, 0.0}), InputError);
  std::filesystem::remove(file);
}

// A decision, not just a twist: each status reached, with a zero command for all but acting, the
// same from PlanRuntime::decide and from cmdp_act's lines.
TEST(Runtime, DecisionsSayWhetherToGoOn) {
  const std::string file = small_composite_plan_file("decisions");
  PlanRuntime runtime(file);
  const Scene& scene = runtime.scene();
  EXPECT_EQ(runtime.decide(Pose{0.3, 2.3, 0.1}).status, DecisionStatus::Acting);
  const Decision in_goal = runtime.decide(scene.goals[0].center());
  EXPECT_EQ(in_goal.status, DecisionStatus::Reached);
  EXPECT_EQ(in_goal.reason, "in goal region 'inserted'");
  const Decision far = runtime.decide(Pose{5.0, 1.0, 0.0});
  EXPECT_EQ(far.status, DecisionStatus::Outside);
  EXPECT_NE(far.reason.find("x = 5 is outside the plan's workspace [-1.7, 1.7]"), std::string::npos) << far.reason;
  for (const Decision& d : {in_goal, far})
    for (int i = 0; i < 3; ++i) EXPECT_EQ(d.command[i], 0.0);
  runtime.set_step_budget(2);  // the one decision that acted above counts
  EXPECT_EQ(runtime.decide(Pose{0.3, 2.3, 0.1}).status, DecisionStatus::Acting);
  EXPECT_EQ(runtime.decide(Pose{0.3, 2.2, 0.1}).status, DecisionStatus::BudgetSpent);
  runtime.reset();
  EXPECT_EQ(runtime.decide(Pose{0.3, 2.3, 0.1}).status, DecisionStatus::Acting);
  EXPECT_EQ(runtime.decide(Pose{0.3, 2.2, 0.1}).status, DecisionStatus::Acting);
  EXPECT_EQ(runtime.decide(Pose{0.3, 2.1, 0.1}).status, DecisionStatus::BudgetSpent);
  runtime.reset();
  EXPECT_EQ(runtime.decide(Pose{0.3, 2.3, 0.1}).status, DecisionStatus::Acting);
  runtime.stop();
  EXPECT_EQ(runtime.decide(Pose{0.3, 2.3, 0.1}).status, DecisionStatus::Stopped);
  runtime.reset();
  EXPECT_EQ(runtime.decide(Pose{0.3, 2.3, 0.1}).status, DecisionStatus::Acting);
  EXPECT_THROW(runtime.set_step_budget(-1), InputError);

  // The same through cmdp_act: --budget 1, a goal pose, an outside pose, a stop line, a reset.
  int code = -1;
  const std::string out = shell("printf '0.3 2.3 0.1\\n0.3 2.2 0.1\\n0 0.5 0\\n5 1 0\\n\\n0.3 2.3 0.1\\nstop\\n0.3 2.2 0.1\\n' | " +
                                    std::string(CMDP_ACT_EXE) + " " + file + " --budget 1", code);
  ASSERT_EQ(code, 0) << out;
  std::istringstream lines(out);
  std::vector<std::string> status;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream in(line);
    double v[3];
    std::string word;
    in >> v[0] >> v[1] >> v[2] >> word;
    status.push_back(word);
    if (word != "acting") {
      EXPECT_TRUE(v[0] == 0 && v[1] == 0 && v[2] == 0) << line;
    }
  }
  EXPECT_EQ(status, (std::vector<std::string>{"acting", "budget_spent", "reached", "outside", "acting", "stopped"}))
      << out;
  const std::string usage = shell("printf '' | " + std::string(CMDP_ACT_EXE) + " " + file + " --budget x", code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(usage.find("--budget takes a number of steps"), std::string::npos) << usage;
  std::filesystem::remove(file);
}

// Stuck: ten decisions that did not move the body (a robot wedged, or not following) stop it with
// a zero command; along the evaluation's own trials, where the body moves as the plan expects, no
// decision before the goal is stuck (measured: 0 of the 40 trials' decisions).
TEST(Runtime, AStuckBodyIsToldAndAMovingOneIsNot) {
  const std::string file = small_composite_plan_file("stuck");
  PlanRuntime runtime(file);
  const Pose still{0.3, 1.2, 0.0};
  for (int k = 0; k < Supervisor::kStuckWindow; ++k) ASSERT_EQ(runtime.decide(still).status, DecisionStatus::Acting) << k;
  const Decision d = runtime.decide(still);
  EXPECT_EQ(d.status, DecisionStatus::Stuck);
  EXPECT_NE(d.reason.find("the body moved 0 in its last 10 steps"), std::string::npos) << d.reason;
  for (int i = 0; i < 3; ++i) EXPECT_EQ(d.command[i], 0.0);
  runtime.reset();
  EXPECT_EQ(runtime.decide(still).status, DecisionStatus::Acting);

  const PlanArtifact art = read_plan_file(file);
  const auto engine = make_engine(art.scene, art.engine, file);
  const auto sim = engine->make_simulator();
  const auto noise = make_noise_model(art.scene);
  int successes = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Pose> path;
    runtime.reset();
    RuntimeInTheLoop in_loop(runtime);
    const TrialResult r = rollout(art.scene, *noise, in_loop, *sim, 3, static_cast<std::uint64_t>(trial), &path);
    if (!r.success) continue;
    ++successes;
    runtime.reset();
    for (std::size_t k = 0; k + 1 < path.size(); ++k)
      ASSERT_EQ(runtime.decide(path[k]).status, DecisionStatus::Acting) << "trial " << trial << " step " << k;
    EXPECT_EQ(runtime.decide(path.back()).status, DecisionStatus::Reached) << trial;
  }
  EXPECT_GT(successes, 20);
  std::filesystem::remove(file);
}

// Time, not calls (issue 34): the same trials measured at 1, 10 and 100 times the plan's rate, each
// measurement with its time, reach the goal as often as the plan does (within the 95% interval of
// rate 1), and rate 1 is evaluate()'s trials exactly. The SE3 plan's: tests/slow/loop_rate_3d.cpp.
TEST(Runtime, AnyLoopRateKeepsThePlansSuccess) {
  const std::string file = small_composite_plan_file("rate");
  const PlanArtifact art = read_plan_file(file);
  const auto engine = make_engine(art.scene, art.engine, file);
  constexpr int kTrials = 60;
  const Evaluation ev = evaluate(art.scene, *engine, [&] { return make_executor(art.scene, *engine, *art.plan); },
                                 cmdp_test::trials(kTrials, 3), nullptr);
  PlanRuntime runtime(file);
  const cmdp_test::LoopResult one = cmdp_test::run_loop(runtime, *engine, kTrials, 1, 3);
  EXPECT_EQ(one.successes, ev.successes);
  for (int rate : {10, 100}) {
    const cmdp_test::LoopResult r = cmdp_test::run_loop(runtime, *engine, kTrials, rate, 3);
    std::printf("rate %dx: %d of %d (1x: %d), %ld measurements, %ld plan steps (1x: %ld)\n", rate, r.successes, kTrials,
                one.successes, r.measurements, r.plan_steps, one.plan_steps);
    EXPECT_GE(r.successes / double(kTrials), ev.ci_lo) << rate << "x";
    EXPECT_LE(r.successes / double(kTrials), ev.ci_hi) << rate << "x";
    EXPECT_GT(r.measurements, 5L * one.measurements) << "the loop measured at " << rate << "x";
    // Plan steps of dt, not one per measurement (a goal reached mid-step ends a trial sooner).
    EXPECT_NEAR(static_cast<double>(r.plan_steps), static_cast<double>(one.plan_steps), 0.1 * one.plan_steps) << rate << "x";
  }
  // A time that goes back is a fault; a stop is told at once, mid-step.
  runtime.reset();
  const Pose above{0.3, 2.2, 0.0};
  (void)runtime.decide(above, 1.0);
  const Decision back = runtime.decide(above, 0.5);
  EXPECT_EQ(back.status, DecisionStatus::Fault);
  EXPECT_EQ(back.reason, "measurement times must not decrease: 0.5 s after 1 s");
  runtime.reset();
  EXPECT_EQ(runtime.decide(above, 0.0).step, 1);
  EXPECT_EQ(runtime.decide(above, 0.05).step, 1);  // half a step: held
  runtime.stop();
  EXPECT_EQ(runtime.decide(above, 0.06).status, DecisionStatus::Stopped);
  std::filesystem::remove(file);
}

// The robot's frames and limits over a real plan: the tool measured in a base frame where the scene
// is shifted and turned, the pivot ahead of the tool, gets the decision the plain runtime gives at
// the pivot, its twist carried to the tool (policy/robot_frames.hpp); a speed limit under the plan's
// unit command is a fault; the same through cmdp_act's options.
TEST(Runtime, TheRobotsFramesAndLimits) {
  const std::string file = small_composite_plan_file("frames");
  PlanRuntime plain(file), robot(file);
  RobotFrames frames;
  frames.scene_in_base = {0.4, -1.0, 0.3};
  frames.pivot_in_tool = {0.0, -0.1, 0.05};
  robot.set_frames(frames);
  const StateSpace& space = *robot.scene().space;
  for (const Pose& pivot : {Pose{0.3, 2.3, 0.1}, Pose{0.2, 1.6, 0.0}, Pose{-0.4, 1.1, -0.2}}) {
    // The tool pose that puts the pivot there (the frames inverted by hand).
    const double c = std::cos(frames.scene_in_base[2]), s = std::sin(frames.scene_in_base[2]);
    const double th = pivot[2] - frames.pivot_in_tool[2];  // the tool's angle in the scene
    const double tx = pivot[0] - (std::cos(th) * frames.pivot_in_tool[0] - std::sin(th) * frames.pivot_in_tool[1]);
    const double ty = pivot[1] - (std::sin(th) * frames.pivot_in_tool[0] + std::cos(th) * frames.pivot_in_tool[1]);
    const Pose tool{frames.scene_in_base[0] + c * tx - s * ty, frames.scene_in_base[1] + s * tx + c * ty,
                    th + frames.scene_in_base[2]};
    const Pose back = pivot_in_scene(space, frames, tool);
    for (int i = 0; i < 3; ++i) ASSERT_NEAR(back[i], pivot[i], 1e-12);
    plain.reset();
    robot.reset();
    const Decision a = plain.decide(back), b = robot.decide(tool);
    EXPECT_EQ(a.status, b.status);
    const Twist expected = tool_twist(space, frames, tool, a.command);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(b.command[i], expected[i]) << i;
  }
  SafetyLimits slow;
  slow.max_speed = 0.5;  // a unit command moves the pivot at 1
  plain.set_limits(slow);
  plain.reset();
  const Decision d = plain.decide(Pose{0.3, 2.3, 0.1});
  EXPECT_EQ(d.status, DecisionStatus::Fault);
  EXPECT_EQ(d.reason.rfind("the command's speed ", 0), 0u) << d.reason;

  const auto act = [&](const std::string& input, const std::string& options, int& code) {
    return shell("printf '" + input + "' | " + std::string(CMDP_ACT_EXE) + " " + file + " " + options, code);
  };
  int code = -1;
  const std::string limited = act("0 0.3 2.3 0.1\\n0.5 0.3 2.2 0.1\\n", "--max-speed 2 --watchdog 0.2", code);
  EXPECT_EQ(code, 0);
  EXPECT_NE(limited.find(" acting\n0 0 0 fault no measurement for 0.5 s (the watchdog allows 0.2 s)\n"), std::string::npos)
      << limited;
  const std::string framed = act("1 2 0.5\\n", "--scene-in-base 0.4,-1,0.3 --pivot-in-tool 0,-0.1,0.05 --twist-in tool", code);
  EXPECT_EQ(code, 0);
  robot.reset();
  frames.twist_in = TwistAxes::Tool;
  robot.set_frames(frames);
  const Twist u = robot.act(Pose{1.0, 2.0, 0.5});
  char line[160];
  std::snprintf(line, sizeof line, "%.17g %.17g %.17g acting\n", u[0], u[1], u[2]);
  EXPECT_EQ(framed, line);
  for (const auto& [options, message] : std::vector<std::pair<std::string, std::string>>{
           {"--max-speed -1", "max_speed must be a finite number, 0 or more"},
           {"--box 0,1", "the safety box needs one [lo, hi] per length axis (2), got 1"},
           {"--twist-in wrist", "--twist-in takes base or tool, got 'wrist'"},
           {"--scene-in-base 1,2", "--scene-in-base takes a pose of 3 numbers, got '1,2'"},
           {"--speed 1", "unknown option '--speed'"},
           {"--watchdog", "--watchdog needs a value"}}) {
    const std::string out = act("", options, code);
    EXPECT_EQ(code, 2) << options;
    EXPECT_NE(out.find("cmdp_act: error: " + message), std::string::npos) << options << ": " << out;
  }
  std::filesystem::remove(file);
}

// examples/closed_loop.cpp: the loop in C++ against the plan's own engine at 50 Hz (five measurements
// per plan step), with limits, reaching the goal as the plan does; a bad option exits 2.
TEST(Runtime, TheClosedLoopExampleReachesTheGoal) {
  const std::string file = small_composite_plan_file("closed_loop");
  const auto run = [&](const std::string& options, int& code) {
    return shell(std::string(CMDP_CLOSED_LOOP_EXE) + " " + file + " " + options, code);
  };
  int code = -1;
  const std::string out = run("--rate 50 --trials 10", code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("measured at 50 Hz (5 per plan step)"), std::string::npos) << out;
  int reached = -1, trials = -1;
  ASSERT_EQ(std::sscanf(out.substr(out.find("reached the goal in ")).c_str(), "reached the goal in %d of %d", &reached, &trials), 2);
  EXPECT_EQ(trials, 10);
  EXPECT_GE(reached, 8) << out;
  EXPECT_EQ(run("--rate -3", code).find("cmdp_closed_loop: error: --rate takes a positive number, got '-3'"), 0u);
  EXPECT_EQ(code, 2);
  std::filesystem::remove(file);
}
