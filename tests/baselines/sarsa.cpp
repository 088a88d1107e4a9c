#include "cmdp/baselines/sarsa.hpp"

#include <gtest/gtest.h>

#include "cmdp/engines/engines.hpp"

#include "cmdp/planner.hpp"

using namespace cmdp;

namespace {

// A chain 0 - 1 - ... - (n-1): action 0 steps left (or stays at 0), action 1 steps right; reaching
// n-1 ends the episode with reward 1. With action 1 slipping back with probability `slip`. Episodes
// start at 0, or (exploring) anywhere but the goal.
class Chain final : public Environment {
 public:
  Chain(std::uint32_t n, double slip) : n_(n), slip_(slip) {}
  std::uint32_t num_states() const override { return n_; }
  std::uint32_t num_actions() const override { return 2; }
  std::uint32_t reset(std::uint64_t episode, bool exploring) override {
    episode_ = episode;
    t_ = 0;
    // Exploring: any state but the goal.
    s_ = exploring ? static_cast<std::uint32_t>(CounterRng(99, Stream::Validation, episode, 1 << 20).uniform() * (n_ - 1)) : 0;
    exploring_starts += exploring ? 1 : 0;
    return s_;
  }
  std::uint64_t exploring_starts = 0;
  Step step(std::uint32_t a) override {
    CounterRng rng(99, Stream::Validation, episode_, t_++);
    const bool right = a == 1 && rng.uniform() >= slip_;
    s_ = right ? s_ + 1 : (s_ > 0 ? s_ - 1 : 0);
    Step st;
    st.state = s_;
    st.terminal = s_ == n_ - 1;
    st.reward = st.terminal ? 1.0 : 0.0;
    return st;
  }

 private:
  std::uint32_t n_, s_ = 0;
  double slip_;
  std::uint64_t episode_ = 0, t_ = 0;
};

// One state, two actions: action 0 ends the episode with reward 1, action 1 goes nowhere. Counts
// the steps that took action 1 (explorations, once action 0 is learnt) by tenths of the budget.
class Bandit final : public Environment {
 public:
  explicit Bandit(std::uint64_t budget) : budget_(budget) {}
  std::uint32_t num_states() const override { return 1; }
  std::uint32_t num_actions() const override { return 2; }
  std::uint32_t reset(std::uint64_t, bool) override { return 0; }
  Step step(std::uint32_t a) override {
    if (a == 1) ++wrong[std::min<std::uint64_t>(9, 10 * steps_ / budget_)];
    ++steps_;
    Step st;
    st.terminal = a == 0;
    st.reward = st.terminal ? 1.0 : 0.0;
    return st;
  }
  std::uint64_t wrong[10] = {};

 private:
  std::uint64_t budget_, steps_ = 0;
};

// Positions along the chain whose "right" value has been learnt (is above "left").
int learnt_states(const SarsaResult& r, std::uint32_t n) {
  int k = 0;
  for (std::uint32_t s = 0; s + 1 < n; ++s) k += r.q[2 * s + 1] > r.q[2 * s] ? 1 : 0;
  return k;
}

// A small plan on peg_in_hole: 1000 states, 20000 simulator calls.
PlanOptions small_scene_options() {
  PlanOptions po;
  po.samples = 1000;
  po.goal_samples = 10;
  po.seed = 4;
  po.sarsa.budget = 20000;
  return po;
}

}  // namespace

TEST(Sarsa, LearnsTheOptimalPolicyOfAChain) {
  for (double slip : {0.0, 0.2}) {
    Chain chain(6, slip);
    SarsaOptions opt;
    opt.alpha = 0.2;
    opt.epsilon = 0.3;
    opt.gamma = 0.9;
    opt.max_episode_steps = 200;
    opt.budget = 60000;
    opt.seed = 1;
    const SarsaResult r = learn_sarsa(chain, opt);
    EXPECT_GT(r.episodes, 100u);
    EXPECT_EQ(r.steps, opt.budget);
    for (std::uint32_t s = 0; s + 1 < 6; ++s) EXPECT_GT(r.q[2 * s + 1], r.q[2 * s]) << "state " << s << " slip " << slip;
    // Values grow towards the goal, as gamma^(distance) would.
    for (std::uint32_t s = 0; s + 2 < 6; ++s) EXPECT_LT(r.q[2 * s + 1], r.q[2 * (s + 1) + 1]);
    ASSERT_EQ(r.curve.size(), 20u);
    for (const LearningBlock& b : r.curve)
      EXPECT_GT(b.successes, 0.9 * b.episodes) << "episodes reach the goal within 200 steps";
  }
}

TEST(Sarsa, ScenePlanIsDeterministicAndSpendsItsBudget) {
  const Scene scene = load_scene("peg_in_hole");
  const PlanOptions po = small_scene_options();
  const auto engine = cmdp::make_engine(scene);
  const auto a = plan_sarsa(scene, *engine, po), b = plan_sarsa(scene, *engine, po);
  EXPECT_EQ(a->sarsa.q, b->sarsa.q);
  EXPECT_EQ(a->sarsa.episodes, b->sarsa.episodes);
  EXPECT_GE(a->stats.calls, 20000u);
  EXPECT_GT(a->sarsa.episodes, 20000u / static_cast<unsigned>(scene.step_budget) - 1);
}

// A chain longer than the episodes: from its start the goal is out of reach, so plain SARSA learns
// nothing; exploring starts reach it from near the goal and the values bootstrap back to the start.
TEST(Sarsa, ExploringStartsReachAGoalBeyondTheEpisodeLength) {
  SarsaOptions opt;
  opt.alpha = 0.2;
  opt.epsilon = opt.epsilon_end = 0.1;
  opt.gamma = 0.95;
  opt.max_episode_steps = 10;
  opt.budget = 200000;
  opt.seed = 3;
  Chain plain_chain(30, 0.0), exploring_chain(30, 0.0);
  const SarsaResult plain = learn_sarsa(plain_chain, opt);
  EXPECT_EQ(plain.successes, 0u);
  EXPECT_EQ(plain.start_episodes, plain.episodes);
  EXPECT_EQ(plain_chain.exploring_starts, 0u);
  opt.explore = 0.5;
  const SarsaResult exploring = learn_sarsa(exploring_chain, opt);
  EXPECT_GT(exploring.successes, 0u);
  EXPECT_EQ(exploring.episodes - exploring.start_episodes, exploring_chain.exploring_starts);
  EXPECT_NEAR(static_cast<double>(exploring_chain.exploring_starts) / exploring.episodes, 0.5, 0.02);
  EXPECT_EQ(learnt_states(exploring, 30), 29) << "right is best everywhere, down to the start";
  // The curve's blocks add up to the run's episodes, of each kind.
  std::uint64_t episodes = 0, successes = 0, start = 0;
  for (const LearningBlock& b : exploring.curve) {
    episodes += b.episodes;
    successes += b.successes;
    start += b.start_episodes;
    EXPECT_LE(b.start_successes, b.successes);
  }
  EXPECT_EQ(episodes, exploring.episodes);
  EXPECT_EQ(successes, exploring.successes);
  EXPECT_EQ(start, exploring.start_episodes);
}

// Eligibility traces carry one success's reward back along the whole episode; one-step SARSA
// moves it back one state per visit. Same episodes, same budget.
TEST(Sarsa, EligibilityTracesPropagateTheRewardFurther) {
  SarsaOptions opt;
  opt.alpha = 0.2;
  opt.epsilon = opt.epsilon_end = 0.2;
  opt.gamma = 0.95;
  opt.max_episode_steps = 400;
  opt.budget = 1000;  // the first few walks to the goal (seed 5: 2 of them without traces)
  opt.seed = 5;
  Chain a(20, 0.0), b(20, 0.0);
  const SarsaResult one_step = learn_sarsa(a, opt);
  opt.lambda = 0.9;
  const SarsaResult traces = learn_sarsa(b, opt);
  ASSERT_GT(one_step.successes, 0u);
  EXPECT_LE(learnt_states(one_step, 20), static_cast<int>(one_step.successes)) << "one state back per success";
  EXPECT_EQ(learnt_states(traces, 20), 19);
  EXPECT_GT(traces.q[1], 0.0) << "the start state's value is learnt";
}

// Epsilon decays linearly from epsilon to epsilon_end over the budget: a random action (half of
// them the wrong one) in about half the steps at first and almost never at the end.
TEST(Sarsa, EpsilonDecaysOverTheBudget) {
  SarsaOptions opt;
  opt.epsilon = 1.0;
  opt.epsilon_end = 0.0;
  opt.budget = 100000;
  Bandit decaying(opt.budget);
  learn_sarsa(decaying, opt);
  const double first = decaying.wrong[0] / 10000.0, last = decaying.wrong[9] / 10000.0;
  EXPECT_NEAR(first, 0.5 * 0.95, 0.05) << "wrong actions in the first tenth of the budget";
  EXPECT_LT(last, 0.05);
  opt.epsilon = opt.epsilon_end = 0.2;
  Bandit constant(opt.budget);
  learn_sarsa(constant, opt);
  EXPECT_NEAR(constant.wrong[0] / 10000.0, constant.wrong[9] / 10000.0, 0.03);
}

// On a scene, with every learning aid on: deterministic, exploring starts never begin in a goal
// (an episode would end before its first step), and the same for 1 and 2 sampling threads.
TEST(Sarsa, SceneLearningAidsAreDeterministic) {
  const Scene scene = load_scene("peg_in_hole");
  PlanOptions po = small_scene_options();
  po.sarsa.explore = 0.5;
  po.sarsa.lambda = 0.8;
  po.sarsa.epsilon = 0.3;
  po.sarsa.epsilon_end = 0.01;
  po.sarsa.episode_steps = 25;
  const auto engine = cmdp::make_engine(scene);
  RunSettings one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = plan_sarsa(scene, *engine, po, one), b = plan_sarsa(scene, *engine, po, two);
  EXPECT_EQ(a->sarsa.q, b->sarsa.q);
  EXPECT_EQ(a->sarsa.episodes, b->sarsa.episodes);
  EXPECT_GT(a->sarsa.episodes, 20000u / 25 - 1);
  EXPECT_LT(a->sarsa.start_episodes, a->sarsa.episodes);
  KdTree tree(a->mdp.states, scene.space);
  const auto actions = scene.space->actions(1);
  SceneEnvironment env(scene, *engine, a->mdp.states, tree, actions, 4);
  for (std::uint64_t e = 0; e < 200; ++e) {
    const std::uint32_t s = env.reset(e, true);
    EXPECT_LT(scene.goal_index(a->mdp.states[s]), 0) << "episode " << e;
  }
}
