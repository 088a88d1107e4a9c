#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cmdp/scene.hpp"

namespace {

struct CliResult {
  int code;
  std::string out;
};

// stderr: where it goes ("2>/dev/null", or "2>&1" to read it with stdout).
CliResult run(const std::string& args, const char* stderr_to = "2>/dev/null") {
  const std::string cmd = std::string(CMDP_EXE) + " " + args + " " + stderr_to;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// The same, with stderr in `out` (for the messages of refused arguments).
CliResult run_with_errors(const std::string& args) { return run(args, "2>&1"); }

}  // namespace

TEST(Cli, ScenesListsOneLineEach) {
  const CliResult r = run("scenes");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), static_cast<long>(cmdp::builtin_scenes().size()));
  EXPECT_NE(r.out.find("narrow_corridor"), std::string::npos);
  EXPECT_NE(r.out.find("peg_in_hole_3d"), std::string::npos);
}

TEST(Cli, SimulateJsonHasEveryStep) {
  const CliResult r = run("simulate --scene peg_in_hole --pose 0,1.3,0 --command 0,-1,0 --steps 6 --seed 3 --json");
  ASSERT_EQ(r.code, 0);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["steps"].size(), 7u);
  for (const auto& s : j["steps"]) {
    for (const char* key : {"step", "x", "y", "theta", "valid", "in_contact", "clearance"}) EXPECT_TRUE(s.contains(key)) << key;
    EXPECT_TRUE(s["valid"].template get<bool>());
  }
  // Pushed down onto the hole edge or into the hole: it ends lower and touching something.
  EXPECT_LT(j["steps"][6]["y"].get<double>(), 1.0);
  EXPECT_TRUE(j["steps"][6]["in_contact"].get<bool>());
  // Same seed, same output.
  EXPECT_EQ(run("simulate --scene peg_in_hole --pose 0,1.3,0 --command 0,-1,0 --steps 6 --seed 3 --json").out, r.out);
}

TEST(Cli, BadArgumentsExitWith2) {
  EXPECT_EQ(run("simulate --scene peg_in_hole --pose 0,1 --command 0,0,0").code, 2);
  EXPECT_EQ(run("simulate --scene peg_in_hole --pose 0,1,x --command 0,0,0").code, 2);
  EXPECT_EQ(run("simulate --scene peg_in_hole --pose 0,1,nan --command 0,0,0").code, 2);
  // Beyond what Box2D's floats hold (an angle of 1e200 aborted inside Box2D before it was checked).
  const CliResult far = run_with_errors("simulate --scene peg_in_hole --pose 0.5,0.05,1e200 --command 0,-1,0");
  EXPECT_EQ(far.code, 2);
  EXPECT_NE(far.out.find("--pose: theta must be a finite number within +-100"), std::string::npos) << far.out;
  EXPECT_EQ(run("simulate --scene peg_in_hole --pose 0,1,0 --command 0,0,0 --sigma -1").code, 2);
  EXPECT_EQ(run("simulate --scene peg_in_hole --pose 0,1,0").code, 2);
  EXPECT_EQ(run("simulate --scene no_such --pose 0,1,0 --command 0,0,0").code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
  EXPECT_EQ(run("simulate --scene peg_in_hole --pose 0,1,0 --command 0,0,0 --steps many").code, 2);
}

namespace {
// A small composite plan under a name of the test's own (ctest runs tests in parallel processes).
std::string plan_file_for_cli_tests(const std::string& name) {
  const std::string p = ::testing::TempDir() + "/cmdp_cli_" + name + ".h5";
  const CliResult r = run("plan --scene peg_in_hole --method composite --samples 800 --sims 4 --quiet -o " + p);
  EXPECT_EQ(r.code, 0);
  return p;
}
}  // namespace

TEST(Cli, EvaluateGivesTheSameReportAsRun) {
  const std::string plan = plan_file_for_cli_tests("evaluate");
  const CliResult a = run("evaluate " + plan + " --trials 40 --json --quiet");
  const CliResult b = run("run --scene peg_in_hole --method composite --samples 800 --sims 4 --trials 40 --json --quiet");
  ASSERT_EQ(a.code, 0);
  ASSERT_EQ(b.code, 0);
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["evaluation"]["successes"], jb["evaluation"]["successes"]);
  EXPECT_EQ(ja["evaluation"]["mean_steps"], jb["evaluation"]["mean_steps"]);
  for (const char* key : {"num_states", "num_options", "num_transitions", "sim_calls", "engine_calls"})
    EXPECT_EQ(ja[key], jb[key]) << key;
  // Every planning parameter of the composite MDP, from the one registry, alike in run, evaluate
  // and info (cmdp/parameters.hpp).
  const auto info = nlohmann::json::parse(run("info --json " + plan).out);
  EXPECT_EQ(ja["parameters"], jb["parameters"]);
  EXPECT_EQ(info["parameters"], jb["parameters"]);
  for (const char* key : {"samples", "samples_per_action", "depth", "assign_k", "refine_rounds", "refine_radius", "tau"})
    EXPECT_TRUE(info["parameters"].contains(key)) << key;
  EXPECT_EQ(info["parameters"]["samples"], 800);
  EXPECT_EQ(info["parameters"]["samples_per_action"], 4);
  EXPECT_FALSE(info["parameters"].contains("epsilon")) << "SARSA's parameters are not the composite MDP's";
}

TEST(Cli, PlanningFlagsAreCheckedAgainstTheRegistry) {
  const auto refused = [](const std::string& args, const std::string& message) {
    const CliResult r = run_with_errors(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << ": got '" << r.out << "'";
  };
  refused("run --method full --depth 3 --trials 1", "--depth shapes composite plans only, not --method full's");
  refused("run --samples 0 --trials 1", "--samples must be a whole number from 1 to 100000000, got 0");
  refused("run --method composite --assign-k 99 --trials 1", "--assign-k must be a whole number from 1 to 32, got 99");
  refused("run --method composite --depth lots --trials 1", "--depth expects a number from 0 to 20, got 'lots'");
  refused("run --method composite --tau quick --trials 1", "--tau must be one of distance, measured, got quick");
  refused("run --method teleport --trials 1", "--method must be one of full, composite, sarsa, waypoint, got 'teleport'");
  refused("plan --method sarsa -o x.h5", "--method must be one of full, composite, got 'sarsa'");
  EXPECT_EQ(run("run --method waypoint --seed 3 --trials 2 --quiet").code, 0) << "the seed also draws the evaluation";
  const CliResult help = run("run --help");
  EXPECT_NE(help.out.find("[default: 25000 (full, sarsa), 5000 (composite)]"), std::string::npos) << help.out;
}

TEST(Cli, ResolveSolvesForAnotherGoalWithoutSimulating) {
  const std::string plan = plan_file_for_cli_tests("resolve");
  const std::string same = ::testing::TempDir() + "/cmdp_cli_same_goal.h5";
  const std::string left = ::testing::TempDir() + "/cmdp_cli_left_goal.h5";
  // The scene's own goal by name: the same transitions (digest) and the same goal states.
  CliResult r = run("resolve " + plan + " --goal inserted -o " + same + " --json");
  ASSERT_EQ(r.code, 0);
  const auto info = nlohmann::json::parse(run("info --json " + plan).out);
  const auto info_same = nlohmann::json::parse(run("info --json " + same).out);
  EXPECT_EQ(info_same["transitions_digest"], info["transitions_digest"]);
  EXPECT_EQ(info_same["num_goal_states"], info["num_goal_states"]);
  EXPECT_EQ(info_same["provenance"]["sim_calls"], info["provenance"]["sim_calls"]);
  // Provenance names the build: a 12-digit revision, or "unknown" outside a git checkout.
  const std::string revision = info["provenance"]["git_revision"];
  EXPECT_TRUE(revision == "unknown" ||
              (revision.size() == 12 && revision.find_first_not_of("0123456789abcdef") == std::string::npos))
      << "git_revision '" << revision << "'";
  EXPECT_EQ(info["engine"]["name"], "box2d");

  // A new goal: the peg standing on the surface left of the hole. The resolved policy gets there.
  r = run("resolve " + plan + " --goal=-1.3,-0.7,0.95,1.1,-0.1,0.1 -o " + left + " --json");
  ASSERT_EQ(r.code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["goal_states"].get<int>(), 0);
  EXPECT_LT(j["resolve_s"].get<double>(), j["original_plan_s"].get<double>());
  r = run("evaluate " + left + " --trials 60 --json --quiet");
  ASSERT_EQ(r.code, 0);
  const auto ev = nlohmann::json::parse(r.out)["evaluation"];
  EXPECT_GE(ev["success_rate"].get<double>(), 0.8);
  EXPECT_EQ(ev["goal_counts"]["custom"], ev["successes"]);

  // Goals the stored states cannot serve, and names the scene does not have.
  EXPECT_EQ(run("resolve " + plan + " --goal 5,6,5,6,0,0.1 -o " + left).code, 2);
  EXPECT_EQ(run("resolve " + plan + " --goal nowhere -o " + left).code, 2);
  EXPECT_EQ(run("resolve " + plan + " --goal 1,0,0,1,0,1 -o " + left).code, 2);
}

// Refusing to overwrite an unfinished build is checked in tests/scripts/interrupt_resume.sh.
TEST(Cli, PlanChecksItsArguments) {
  const std::string path = ::testing::TempDir() + "/cmdp_cli_small_full.h5";
  const CliResult r = run("plan --scene peg_in_hole --method full --samples 200 --sims 2 --quiet -o " + path);
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(run("plan --resume " + path + " --quiet").code, 0);  // complete: nothing to resume
  EXPECT_EQ(run("plan --scene peg_in_hole --method waypoint -o " + path).code, 2);
  EXPECT_EQ(run("plan --scene peg_in_hole --method full").code, 2);  // no -o
  EXPECT_EQ(run("plan --scene peg_in_hole --method full -o /no/such/dir/p.h5").code, 2);  // before sampling
  EXPECT_EQ(run("run --method full --samples 200 --trials 1 --plot /no/such/dir/v.png").code, 2);
}

// A plan file is written beside its path and renamed over it: a device, pipe or directory there
// would be replaced (as root, even /dev/full). Refused before any work; the node is left as it was.
TEST(Cli, PlanOutputThatIsNotARegularFileIsRefused) {
  const std::string fifo = ::testing::TempDir() + "/cmdp_cli_fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& args : {"plan --samples 50 --sims 2 --quiet -o " + fifo,
                                  "run --samples 50 --sims 2 --trials 1 --quiet -o " + fifo,
                                  "plan --samples 50 --sims 2 --quiet -o " + ::testing::TempDir()}) {
    const CliResult r = run_with_errors(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.out.find("exists and is not a regular file"), std::string::npos) << r.out;
  }
  struct stat st {};
  ASSERT_EQ(stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the pipe was replaced";
  std::remove(fifo.c_str());
}

TEST(Cli, PlotDrawsEveryKindFromAPlanFile) {
  const std::string plan = plan_file_for_cli_tests("plot");
  const std::string dir = ::testing::TempDir();
  for (const char* kind : {"value", "rollout", "options"})
    for (const char* ext : {".png", ".svg"})
      EXPECT_EQ(run("plot " + plan + " --kind " + kind + " --width 500 --height 400 -o " + dir + "/cli_" + kind + ext).code, 0)
          << kind << ext;
  EXPECT_EQ(run("plot " + plan + " --kind value --projection xtheta -o " + dir + "/cli_xtheta.png").code, 0);
  EXPECT_EQ(run("plot " + plan + " --kind animation --width 300 --height 240 -o " + dir + "/cli_anim.gif").code, 0);
  EXPECT_EQ(run("plot " + plan + " --kind animation -o " + dir + "/cli_anim.png").code, 2);  // not a GIF
  EXPECT_EQ(run("plot " + plan + " --kind value -o " + dir + "/cli_value.jpg").code, 2);
  EXPECT_EQ(run("plot " + plan + " --kind bogus -o " + dir + "/x.png").code, 2);
  // --engine runs the drawn path in another engine: one of the scene's space (SE2 has one), else refused.
  const CliResult in_engine = run("plot " + plan + " --kind rollout --engine box2d -o " + dir + "/cli_engine.png");
  EXPECT_EQ(in_engine.code, 0) << in_engine.out;
  const CliResult wrong = run_with_errors("plot " + plan + " --kind rollout --engine bullet -o " + dir + "/x.png");
  EXPECT_EQ(wrong.code, 2);
  EXPECT_NE(wrong.out.find("engine 'bullet' simulates se3 scenes"), std::string::npos) << wrong.out;
  EXPECT_EQ(run("plot " + plan + " --kind options --engine box2d -o " + dir + "/x.png").code, 2);
}

TEST(Cli, PlotSweepReadsTheSweepCsvAndReportsBadLines) {
  const std::string dir = ::testing::TempDir();
  EXPECT_EQ(run("plot-sweep " + std::string(CMDP_SOURCE_DIR) + "/docs/data/sweep_peg_in_hole.csv -o " + dir + "/fig5.png").code, 0);
  const std::string bad = dir + "/bad_sweep.csv";
  FILE* f = std::fopen(bad.c_str(), "w");
  std::fputs("method,samples,depth,success_rate,mean_steps,plan_s\ncomposite,1000,2,0.9,30,1\ncomposite,lots,2,0.9,30,1\n", f);
  std::fclose(f);
  const std::string cmd = std::string(CMDP_EXE) + " plot-sweep " + bad + " -o " + dir + "/x.png 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(out.find("bad_sweep.csv:3:"), std::string::npos) << out;
  EXPECT_NE(out.find("samples 'lots' is not a number"), std::string::npos) << out;
}

// plot-curves: a curve per value of the series column (quoted names with commas in them), drawn in the
// order of x on a linear or logarithmic axis; a bad number, a missing column, a second axis and a
// non-positive x on a log axis each name the file (and line).
TEST(Cli, PlotCurvesDrawsEachSeriesAndReportsBadInput) {
  const std::string dir = ::testing::TempDir();
  const auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    return path;
  };
  const std::string good = write("cmdp_cli_curves.csv",
                                 "controller,play_percent,trials,successes,success_rate,ci_lo,ci_hi\n"
                                 "\"composite, defaults\",1,500,494,0.988,0.974,0.994\n"
                                 "\"composite, defaults\",5,500,500,1,0.992,1\n"
                                 "\"composite, defaults\",2,500,498,0.996,0.986,0.999\n"
                                 "waypoint controller,5,500,259,0.518,0.474,0.562\n"
                                 "waypoint controller,1,500,12,0.024,0.014,0.041\n");
  const std::string png = dir + "/cmdp_cli_curves.png";
  std::remove(png.c_str());
  const CliResult lin = run("plot-curves " + good + " -o " + png);
  EXPECT_EQ(lin.code, 0) << lin.out;
  EXPECT_NE(lin.out.find("(2 curves)"), std::string::npos) << lin.out;
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  const CliResult log = run("plot-curves " + good + " --x play_percent --log-x --xlabel 'play per side (%)' -o " + png);
  EXPECT_EQ(log.code, 0) << log.out;
  const auto fails_with = [&](const std::string& args, const std::string& text) {
    const CliResult r = run_with_errors("plot-curves " + args + " -o " + dir + "/x.png");
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.out.find(text), std::string::npos) << r.out;
  };
  fails_with(write("cmdp_cli_curves_nan.csv", "controller,x,success_rate,ci_lo,ci_hi\na,1,0.5,0.4,0.6\na,two,0.5,0.4,0.6\n"),
             "cmdp_cli_curves_nan.csv:3: error: x 'two' is not a number");
  fails_with(write("cmdp_cli_curves_cols.csv", "controller,x,success_rate\na,1,0.5\n"),
             "cmdp_cli_curves_cols.csv:1: error: the header needs the columns success_rate, ci_lo and ci_hi");
  fails_with(good + " --x depth", "no column 'depth' in the header (--x)");
  fails_with(write("cmdp_cli_curves_axes.csv", "controller,x,y,success_rate,ci_lo,ci_hi\na,1,1,0.5,0.4,0.6\na,1,2,0.5,0.4,0.6\n"),
             "cmdp_cli_curves_axes.csv:3: error: 'a' has a second point at x = 1 (the first on line 2)");
  fails_with(write("cmdp_cli_curves_zero.csv", "controller,x,success_rate,ci_lo,ci_hi\na,0,0.5,0.4,0.6\n") + " --log-x",
             "cmdp_cli_curves_zero.csv:2: error: --log-x needs every x positive, got 0");
  // cmdp robustness --engine's CSV: a curve per controller and engine.
  const CliResult engines = run("plot-curves " +
                                write("cmdp_cli_curves_engines.csv",
                                      "controller,engine,friction,trials,successes,success_rate,ci_lo,ci_hi,mean_steps\n"
                                      "\"plan\",bullet,0.5,10,9,0.9,0.6,0.98,20\n\"plan\",mujoco,0.5,10,8,0.8,0.49,0.94,21\n"
                                      "\"waypoint controller\",bullet,0.5,10,5,0.5,0.24,0.76,22\n") +
                                " --x friction -o " + png);
  EXPECT_EQ(engines.code, 0) << engines.out;
  EXPECT_NE(engines.out.find("(3 curves)"), std::string::npos) << engines.out;
  fails_with(write("cmdp_cli_curves_ci.csv", "controller,x,success_rate,ci_lo,ci_hi\na,1,0.5,0.6,0.7\n"),
             "cmdp_cli_curves_ci.csv:2: error: expected 0 <= ci_lo <= success_rate <= ci_hi <= 1");
}

// SARSA's report: its learning aids among the parameters, the learning curve in blocks that add up
// to the episodes, and its picture; the waypoint controller's report names its waypoint and the
// direction out of the goal.
TEST(Cli, BaselinesReportWhatTheyLearntAndWhereTheyApproachFrom) {
  const std::string png = ::testing::TempDir() + "/cmdp_cli_learning.png";
  std::remove(png.c_str());
  const CliResult r =
      run("run --method sarsa --samples 500 --budget 20000 --trials 5 --json --quiet --plot-learning " + png);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["parameters"]["explore"], 0.5);
  EXPECT_EQ(j["parameters"]["lambda"], 0.5);
  const auto& curve = j["sarsa"]["learning_curve"];
  ASSERT_EQ(curve.size(), 20u);
  std::uint64_t episodes = 0, start = 0;
  for (const auto& b : curve) {
    episodes += b["episodes"].get<std::uint64_t>();
    start += b["start_episodes"].get<std::uint64_t>();
  }
  EXPECT_EQ(episodes, j["sarsa"]["episodes"].get<std::uint64_t>());
  EXPECT_EQ(start, j["sarsa"]["start_episodes"].get<std::uint64_t>());
  EXPECT_EQ(j["learning_plot"], png);
  struct stat st {};
  EXPECT_EQ(stat(png.c_str(), &st), 0);
  EXPECT_GT(st.st_size, 1000);

  const CliResult refused = run_with_errors("run --method waypoint --trials 1 --plot-learning " + png);
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.out.find("--plot-learning draws SARSA's learning curve"), std::string::npos) << refused.out;

  const auto w = nlohmann::json::parse(run("run --method waypoint --trials 2 --json --quiet").out);
  EXPECT_EQ(w["waypoint"]["approach"], nlohmann::json::array({0.0, 1.0, 0.0}));
  EXPECT_NEAR(w["waypoint"]["pose"]["y"].get<double>(), 1.05, 1e-9);
}

// cmdp evaluate in a changed world: the perturbation recorded in the report, a bad item refused.
TEST(Cli, EvaluateInAPerturbedWorld) {
  const std::string plan = plan_file_for_cli_tests("perturb");
  const CliResult r =
      run("evaluate " + plan + " --trials 20 --json --quiet --perturb friction=2.5 --perturb shift=0.05,0");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["perturbation"]["friction"], 2.5);
  EXPECT_EQ(j["perturbation"]["shift"], nlohmann::json::array({0.05, 0.0}));
  EXPECT_EQ(j["evaluation"]["trials"], 20);
  const auto nominal = nlohmann::json::parse(run("evaluate " + plan + " --trials 20 --json --quiet").out);
  EXPECT_FALSE(nominal.contains("perturbation"));
  const CliResult bad = run_with_errors("evaluate " + plan + " --trials 2 --perturb gravity=9.81");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("unknown key 'gravity'"), std::string::npos) << bad.out;
}

// cmdp robustness: a row per controller and point in the CSV, the curves drawn; a bad axis refused.
TEST(Cli, RobustnessSweepsAPerturbationAxis) {
  const std::string plan = plan_file_for_cli_tests("robustness");
  const std::string prefix = ::testing::TempDir() + "/cmdp_cli_robustness";
  const CliResult r = run("robustness " + plan + " --sweep shift_x=0,0.05 --sweep friction=0.5,2 --trials 10 -o " + prefix);
  ASSERT_EQ(r.code, 0) << r.out;
  std::FILE* f = std::fopen((prefix + ".csv").c_str(), "r");
  ASSERT_NE(f, nullptr);
  char line[512];
  int rows = 0;
  std::string header;
  while (std::fgets(line, sizeof line, f)) {
    if (rows == 0) header = line;
    ++rows;
  }
  std::fclose(f);
  EXPECT_EQ(header, "controller,shift_x,friction,trials,successes,success_rate,ci_lo,ci_hi,mean_steps\n");
  EXPECT_EQ(rows, 1 + 2 * 4) << "the plan and the waypoint controller at 2 x 2 points";
  struct stat st {};
  EXPECT_EQ(stat((prefix + ".png").c_str(), &st), 0);
  const CliResult bad = run_with_errors("robustness " + plan + " --sweep gravity=1,2");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("--sweep expects AXIS=V1,V2,..."), std::string::npos) << bad.out;
  const CliResult bad_value = run_with_errors("robustness " + plan + " --sweep friction=0.5,-1 --trials 2");
  EXPECT_EQ(bad_value.code, 2);
  EXPECT_NE(bad_value.out.find("friction must be from 0 to 100, got -1"), std::string::npos) << bad_value.out;
}

// --engine runs every point in the engines named (a column of its own, a curve each); an engine
// of another space is refused before any trial.
TEST(Cli, RobustnessRunsThePointsInEachEngineNamed) {
  const std::string plan = plan_file_for_cli_tests("robustness_engines");  // its own: tests run in parallel
  const std::string prefix = ::testing::TempDir() + "/cmdp_cli_robustness_engines";
  const CliResult r = run("robustness " + plan + " --sweep friction=0.5 --engine box2d --no-waypoint --trials 5 -o " + prefix);
  ASSERT_EQ(r.code, 0) << r.out;
  std::FILE* f = std::fopen((prefix + ".csv").c_str(), "r");
  ASSERT_NE(f, nullptr);
  char line[512];
  std::string header, row;
  if (std::fgets(line, sizeof line, f)) header = line;
  if (std::fgets(line, sizeof line, f)) row = line;
  std::fclose(f);
  EXPECT_EQ(header, "controller,engine,friction,trials,successes,success_rate,ci_lo,ci_hi,mean_steps\n");
  EXPECT_NE(row.find(",box2d,0.5,5,"), std::string::npos) << row;
  const CliResult bad = run_with_errors("robustness " + plan + " --sweep friction=0.5 --engine mujoco --trials 2");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("engine 'mujoco' simulates se3 scenes"), std::string::npos) << bad.out;
}

// A robust plan from the command line: the spread in the plan's report, in the file (info) and
// reused on evaluation; bad items, a method that cannot use it, and --resume with it are refused.
TEST(Cli, PlanOverASpreadOfWorlds) {
  const std::string p = ::testing::TempDir() + "/cmdp_cli_robust.h5";
  const CliResult r = run("plan --scene peg_in_hole --method composite --samples 800 --sims 4 --quiet --json -o " + p +
                          " --robust shift_x=-0.05,0.05 --robust friction=0.1,2.5");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["robust"]["shift_x"], nlohmann::json::array({-0.05, 0.05}));
  EXPECT_EQ(j["robust"]["friction"], nlohmann::json::array({0.1, 2.5}));
  EXPECT_FALSE(j["robust"].contains("sigma"));
  EXPECT_GE(j["composite"]["persistence"]["failed_rollouts"].size(), 1u);
  const auto info = nlohmann::json::parse(run("info " + p + " --json").out);
  EXPECT_EQ(info["robust"], j["robust"]);
  EXPECT_EQ(info["persistence"]["failed_rollouts"], j["composite"]["persistence"]["failed_rollouts"]);
  EXPECT_EQ(run("evaluate " + p + " --trials 10 --quiet").code, 0);
  const auto refused = [](const std::string& args, const std::string& message) {
    const CliResult bad = run_with_errors(args);
    EXPECT_EQ(bad.code, 2) << args;
    EXPECT_NE(bad.out.find(message), std::string::npos) << bad.out;
  };
  refused("plan --scene peg_in_hole --method composite -o /tmp/cmdp_cli_never.h5 --robust friction=2.5,0.5",
          "--robust: error: friction needs finite bounds lo < hi");
  refused("plan --scene peg_in_hole --method composite -o /tmp/cmdp_cli_never.h5 --robust mass=1,2",
          "KEY one of shift_x, shift_y, rotate, friction, sigma");
  refused("run --method waypoint --trials 2 --robust friction=0.1,2.5", "use it with full or composite");
  refused("plan --resume " + p + " --robust friction=0.1,2.5", "leave out --robust");
  refused("plan --resume " + p + " --engine box2d", "continues with the engine the plan file records");
}

// A scene's plan block sets its plans' defaults; a flag overrides it; the plan file records the result.
TEST(Cli, ASceneFilesPlanBlockSetsDefaultsUnderTheFlags) {
  std::string text;
  {
    FILE* f = std::fopen((std::string(CMDP_SOURCE_DIR) + "/scenes/peg_in_hole.yaml").c_str(), "r");
    ASSERT_NE(f, nullptr);
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
    std::fclose(f);
  }
  text += "plan: {composite: {samples: 300, samples_per_action: 2, refine_rounds: 0}}\n";
  const std::string scene = ::testing::TempDir() + "/cmdp_cli_plan_block.yaml";
  const std::string p = ::testing::TempDir() + "/cmdp_cli_plan_block.h5";
  {
    FILE* f = std::fopen(scene.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }
  const CliResult r = run("plan --scene " + scene + " --method composite --sims 3 --quiet --json -o " + p);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["parameters"]["samples"], 300);             // the scene's
  EXPECT_EQ(j["parameters"]["samples_per_action"], 3);    // the flag over the scene's 2
  EXPECT_EQ(j["parameters"]["refine_rounds"], 0);         // the scene's
  EXPECT_EQ(j["parameters"]["option_samples"], 8);        // the library's
  const auto info = nlohmann::json::parse(run("info " + p + " --json").out);
  EXPECT_EQ(info["parameters"], j["parameters"]);
  const auto full = nlohmann::json::parse(run("run --scene " + scene + " --method full --samples 400 --sims 2 --trials 2 --quiet --json").out);
  EXPECT_EQ(full["parameters"]["samples"], 400);  // the block is the composite's only
}

TEST(Cli, TheEngineIsChosenByNameAndCheckedAgainstTheScenesSpace) {
  const std::string sim = "simulate --scene peg_in_hole --pose 0,1.3,0 --command 0,-1,0 --steps 4 --seed 3 --json";
  const CliResult by_default = run(sim), named = run(sim + " --engine box2d");
  ASSERT_EQ(by_default.code, 0);
  EXPECT_EQ(named.out, by_default.out) << "box2d is the SE2 scenes' default";
  const CliResult wrong = run_with_errors(sim + " --engine bullet");
  EXPECT_EQ(wrong.code, 2);
  EXPECT_NE(wrong.out.find("--engine: error: engine 'bullet' simulates se3 scenes; peg_in_hole is se2 (box2d)"),
            std::string::npos)
      << wrong.out;
  const CliResult unknown = run_with_errors(sim + " --engine ode");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.out.find("'ode' is no engine of cmdp's (for this scene: box2d)"), std::string::npos) << unknown.out;
  // A scene file's `engine:` is checked where it is written.
  const std::string file = testing::TempDir() + "/engine_scene.yaml";
  std::string text = cmdp::builtin_scenes().front().text;
  text += "\nengine: bullet\n";
  FILE* f = std::fopen(file.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  const int line = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  const CliResult in_file = run_with_errors("simulate --scene " + file + " --pose 0,1.3,0 --command 0,-1,0");
  EXPECT_EQ(in_file.code, 2);
  EXPECT_NE(in_file.out.find(file + ":" + std::to_string(line) + ": error: 'engine' 'bullet' simulates se3 scenes"),
            std::string::npos)
      << in_file.out;
}

TEST(Cli, EvaluateReportsThePlansEngineAndTheTrialsOne) {
  const std::string plan = testing::TempDir() + "/engine_plan.h5";
  ASSERT_EQ(run("plan --scene peg_in_hole --method composite --samples 300 --sims 2 --refine 0 --quiet --engine box2d -o " + plan).code, 0);
  const CliResult same = run("evaluate " + plan + " --trials 20 --json --quiet");
  const CliResult named = run("evaluate " + plan + " --trials 20 --json --quiet --engine box2d");
  ASSERT_EQ(same.code, 0);
  ASSERT_EQ(named.code, 0);
  const auto a = nlohmann::json::parse(same.out), b = nlohmann::json::parse(named.out);
  EXPECT_EQ(a["engine"], "box2d");
  EXPECT_FALSE(a.contains("evaluation_engine"));
  EXPECT_FALSE(b.contains("evaluation_engine")) << "naming the plan's own engine runs it as recorded";
  EXPECT_EQ(a["evaluation"]["successes"], b["evaluation"]["successes"]) << "the same engine runs the same trials";
  EXPECT_EQ(run("evaluate " + plan + " --trials 5 --quiet --engine bullet").code, 2);
}

// A plan over two engines ("bullet+dart"): recorded as such, evaluated in it or in either alone; a
// mix that names an engine twice is refused.
TEST(Cli, APlanOverTwoEnginesIsRecordedAndRunsInEither) {
  const std::string plan = testing::TempDir() + "/mixed_engine_plan.h5";
  ASSERT_EQ(run("plan --scene peg_in_hole_3d --method composite --samples 40 --goal-samples 10 --sims 2 --refine 0 "
                "--entry-rounds 0 --quiet --engine bullet+dart -o " + plan).code,
            0);
  const CliResult info = run("info " + plan);
  EXPECT_NE(info.out.find("engine bullet+dart bullet.analytic_free_space=1"), std::string::npos) << info.out;
  const CliResult own = run("evaluate " + plan + " --trials 4 --json --quiet");
  const CliResult dart = run("evaluate " + plan + " --trials 4 --json --quiet --engine dart");
  ASSERT_EQ(own.code, 0) << own.out;
  ASSERT_EQ(dart.code, 0) << dart.out;
  EXPECT_EQ(nlohmann::json::parse(own.out)["engine"], "bullet+dart");
  EXPECT_EQ(nlohmann::json::parse(dart.out)["evaluation_engine"], "dart");
  const CliResult twice = run_with_errors("evaluate " + plan + " --trials 4 --engine mujoco+mujoco");
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.out.find("engine 'mujoco+mujoco' names mujoco twice"), std::string::npos) << twice.out;
}

// A plan whose starts have no way into the goal (a lid over the hole) says so on the terminal, in
// its report and in cmdp info, though value iteration converged.
TEST(Cli, APlanWithoutAWayIntoTheGoalWarns) {
  const std::string scene = std::string(CMDP_TEST_DATA_DIR) + "/lidded_hole.yaml";
  const std::string file = (std::filesystem::temp_directory_path() / "cmdp_lidded_hole.h5").string();
  const CliResult plan = run_with_errors("plan --scene " + scene + " --method full --samples 1500 --quiet -o " + file);
  ASSERT_EQ(plan.code, 0) << plan.out;
  EXPECT_NE(plan.out.find("cmdp: warning: none of the"), std::string::npos) << plan.out;
  EXPECT_NE(plan.out.find("states in the start region has a way into the goal"), std::string::npos) << plan.out;
  const CliResult info = run("info " + file + " --json");
  ASSERT_EQ(info.code, 0);
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["solve"]["status"], "converged");
  EXPECT_EQ(j["reach"]["start_reaching"], 0);
  EXPECT_GT(j["reach"]["start_states"].get<int>(), 0);
  ASSERT_EQ(j["warnings"].size(), 1u);
  // The same plan over the open hole: no warning.
  const CliResult open = run_with_errors("plan --scene peg_in_hole --method full --samples 1500 --quiet --json -o " + file);
  ASSERT_EQ(open.code, 0);
  EXPECT_EQ(open.out.find("cmdp: warning"), std::string::npos) << open.out;
  EXPECT_NE(open.out.find("\"warnings\": []"), std::string::npos);
  std::filesystem::remove(file);
}
