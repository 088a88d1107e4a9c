// Golden digests (Box2D's test_determinism is the model): the transitions_digest of the default full
// and composite plans of every built-in scene at small fixed sizes, and the evaluation figures of
// one run per scene. A change that moves one must say why in its commit message, with the figures
// that show the new value is right; refactors must leave every one of them as it is.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/planner.hpp"
#include "test_support.hpp"

namespace {

struct Golden {
  const char* scene;
  const char* method;
  const char* digest;
  int successes;       // of kTrials evaluation trials, seed 0
  long total_steps;    // summed over the successful trials
  unsigned long long sim_calls;
};

constexpr int kTrials = 60;

// The methods' library defaults at small sizes: full 1500 states with M = 8, composite 600 states
// with M = 8 (refinement and k-nearest assignment as by default).
bool is_full(const std::string& method) { return cmdp::parse_method(method) == cmdp::Method::Full; }

cmdp::PlanOptions golden_options(const std::string& method) {
  return cmdp_test::plan_options(is_full(method) ? 1500 : 600, 0);  // M = 8
}

std::unique_ptr<cmdp::Plan> golden_plan(const cmdp::Scene& scene, const std::string& method, int threads) {
  const cmdp::PlanOptions po = golden_options(method);
  const auto engine = cmdp::make_engine(scene);
  const cmdp::RunSettings run = cmdp_test::threads(threads);
  return is_full(method) ? cmdp::plan_full(scene, *engine, po, run) : cmdp::plan_composite(scene, *engine, po, run);
}

// Pinned at 7af06c4 (the last commit before the architecture work of issue 13).
const Golden kGolden[] = {
    {"peg_in_hole", "full", "e7f7b0758ea5904851d58d331499808a3747bd16bc7dd3a92525db32513be392", 30, 968, 279443},
    {"peg_in_hole", "composite", "2970757035fb2dc8402a3daf8f1527a7734fec8c9b687dcd0ab4a25899e328ab", 58, 1288, 442496},
    {"narrow_corridor", "full", "dad9d9de8436cf9026d2678d5af827b4df0aabeb8663168850ef2a10814a44dc", 5, 243, 279785},
    {"narrow_corridor", "composite", "10db73644eb76a09e4005779e60e7d37b500b47bde224f5fdf0d6695cecaa460", 60, 1618, 435866},
    {"block_opening", "full", "dfc07471b3f09d62554495418c869c39afef7605406295a082cace546f1d0f70", 12, 313, 308290},
    {"block_opening", "composite", "8ac8cdf101fa1c36dc9d69e19431bf3a2a8cacb181deb8fc829de9d98c7f729f", 60, 1002, 474397},
};

void PrintTo(const Golden& g, std::ostream* os) { *os << g.scene << " " << g.method; }

class GoldenDigest : public ::testing::TestWithParam<Golden> {};

TEST_P(GoldenDigest, PlanAndEvaluationAreUnchanged) {
  const Golden& g = GetParam();
  const cmdp::Scene scene = cmdp::load_scene(g.scene);
  const auto plan = golden_plan(scene, g.method, 2);
  const std::string digest = cmdp::transitions_digest(plan->mdp);
  const cmdp::Evaluation ev = cmdp_test::evaluate_plan(scene, *plan, cmdp_test::trials(kTrials, 0));
  long steps = 0;
  for (const auto& r : ev.results)
    if (r.success) steps += r.steps;
  // The line to paste into kGolden when a change is meant to move it.
  std::printf("    {\"%s\", \"%s\", \"%s\", %d, %ld, %llu},\n", g.scene, g.method, digest.c_str(), ev.successes, steps,
              static_cast<unsigned long long>(plan->stats.calls));
  EXPECT_EQ(digest, g.digest);
  EXPECT_EQ(ev.successes, g.successes);
  EXPECT_EQ(steps, g.total_steps);
  EXPECT_EQ(plan->stats.calls, g.sim_calls);
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenes, GoldenDigest, ::testing::ValuesIn(kGolden),
                         [](const ::testing::TestParamInfo<Golden>& info) {
                           return std::string(info.param.scene) + "_" + info.param.method;
                         });

// The baselines on the same trials: the waypoint controller on every scene, SARSA (a small budget;
// its "digest" is the learnt Q table's) on peg_in_hole.
struct GoldenBaseline {
  const char* scene;
  const char* method;
  int successes;
  long total_steps;
  unsigned long long learning_episodes;
  unsigned long long q_hash;  // FNV-1a of SARSA's Q table's bytes
  bool aided = false;         // SARSA: with its default learning aids (else plain, the paper's)
};

unsigned long long fnv1a(const std::vector<double>& v) {
  unsigned long long h = 1469598103934665603ull;
  const auto* b = reinterpret_cast<const unsigned char*>(v.data());
  for (std::size_t i = 0; i < v.size() * sizeof(double); ++i) h = (h ^ b[i]) * 1099511628211ull;
  return h;
}
const GoldenBaseline kBaselines[] = {
    {"peg_in_hole", "waypoint", 30, 686, 0, 0},
    {"narrow_corridor", "waypoint", 53, 1683, 0, 0},
    {"block_opening", "waypoint", 36, 697, 0, 0},
    {"peg_in_hole", "sarsa", 0, 0, 2500, 9369815965175434243ull},
    {"peg_in_hole", "sarsa", 4, 139, 2513, 2828864232186447680ull, true},
};

TEST(GoldenDigest, BaselinesAreUnchanged) {
  for (const GoldenBaseline& g : kBaselines) {
    const cmdp::Scene scene = cmdp::load_scene(g.scene);
    cmdp::Evaluation ev;
    unsigned long long episodes = 0, q_hash = 0;
    if (cmdp::parse_method(g.method) == cmdp::Method::Waypoint) {
      ev = cmdp_test::waypoint_baseline(scene, cmdp_test::trials(kTrials, 0));
    } else {
      cmdp::PlanOptions po = cmdp_test::plan_options(1500, 0);
      if (g.aided) po.sarsa = cmdp::default_options(cmdp::Method::Sarsa).sarsa;
      po.sarsa.budget = 100000;
      const auto plan = cmdp::plan_sarsa(scene, *cmdp::make_engine(scene), po);
      episodes = plan->sarsa.episodes;
      q_hash = fnv1a(plan->sarsa.q);
      ev = cmdp_test::evaluate_plan(scene, *plan, cmdp_test::trials(kTrials, 0));
    }
    long steps = 0;
    for (const auto& r : ev.results)
      if (r.success) steps += r.steps;
    std::printf("    {\"%s\", \"%s\", %d, %ld, %llu, %lluull%s},\n", g.scene, g.method, ev.successes, steps, episodes,
                q_hash, g.aided ? ", true" : "");
    EXPECT_EQ(ev.successes, g.successes) << g.scene << " " << g.method;
    EXPECT_EQ(steps, g.total_steps) << g.scene << " " << g.method;
    EXPECT_EQ(episodes, g.learning_episodes) << g.scene << " " << g.method;
    EXPECT_EQ(q_hash, g.q_hash) << g.scene << " " << g.method;
  }
}

// One thread gives the same bits as two (the full suite checks more counts elsewhere).
// The golden plans are built on 2 threads; 1 and 7 (more threads than cores, uneven chunks) give the
// same digest.
TEST(GoldenDigest, OneThreadMatchesTheGoldenComposite) {
  const cmdp::Scene scene = cmdp::load_scene("peg_in_hole");
  for (int threads : {1, 7}) {
    const auto plan = golden_plan(scene, "composite", threads);
    EXPECT_EQ(cmdp::transitions_digest(plan->mdp), kGolden[1].digest) << threads << " threads";
  }
}

}  // namespace
