#include "cmdp/baselines/sarsa.hpp"

#include <gtest/gtest.h>

#include "cmdp/engines/box2d.hpp"

#include "cmdp/planner.hpp"

using namespace cmdp;

namespace {

// A chain 0 - 1 - ... - (n-1): action 0 steps left (or stays at 0), action 1 steps right; reaching
// n-1 ends the episode with reward 1. With action 1 slipping back with probability `slip`.
class Chain final : public Environment {
 public:
  Chain(std::uint32_t n, double slip) : n_(n), slip_(slip) {}
  std::uint32_t num_states() const override { return n_; }
  std::uint32_t num_actions() const override { return 2; }
  std::uint32_t reset(std::uint64_t episode, bool) override {
    episode_ = episode;
    t_ = 0;
    s_ = 0;
    return s_;
  }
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
  PlanOptions po;
  po.samples = 1000;
  po.goal_samples = 10;
  po.seed = 4;
  po.sarsa.budget = 20000;
  const auto engine = cmdp::make_box2d_engine(scene);
  const auto a = plan_sarsa(scene, *engine, po), b = plan_sarsa(scene, *engine, po);
  EXPECT_EQ(a->sarsa.q, b->sarsa.q);
  EXPECT_EQ(a->sarsa.episodes, b->sarsa.episodes);
  EXPECT_GE(a->stats.calls, 20000u);
  EXPECT_GT(a->sarsa.episodes, 20000u / static_cast<unsigned>(scene.step_budget) - 1);
}
