#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace {

struct CliResult {
  int code;
  std::string out;
};

CliResult run(const std::string& args) {
  const std::string cmd = std::string(CMDP_EXE) + " " + args + " 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace

TEST(Cli, ScenesListsOneLineEach) {
  const CliResult r = run("scenes");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 3);
  EXPECT_NE(r.out.find("narrow_corridor"), std::string::npos);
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
  EXPECT_EQ(run("simulate --scene peg_in_hole --pose 0,1,0 --command 0,0,0 --sigma -1").code, 2);
  EXPECT_EQ(run("simulate --scene peg_in_hole --pose 0,1,0").code, 2);
  EXPECT_EQ(run("simulate --scene no_such --pose 0,1,0 --command 0,0,0").code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
  EXPECT_EQ(run("simulate --scene peg_in_hole --pose 0,1,0 --command 0,0,0 --steps many").code, 2);
}
