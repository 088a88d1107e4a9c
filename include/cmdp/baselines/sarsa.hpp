#pragma once
// SARSA (on-policy TD control, the paper's baseline [9]) over an aggregated state set: a pose is
// represented by its nearest sampled state; epsilon-greedy over the primitive actions; learning
// from episodes in the simulator until a budget of simulator calls is spent. With what a
// practitioner gives it to learn from a sparse reward: exploring starts (a share of the episodes
// begins at a sampled state instead of the start region), eligibility traces (SARSA(lambda),
// replacing traces) and an epsilon that decays linearly over the budget.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "cmdp/nn/kdtree.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/policy/controller.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/engine/simulator.hpp"

namespace cmdp {

// What SARSA learns from: discrete states, reward on reaching the goal.
class Environment {
 public:
  struct Step {
    std::uint32_t state = 0;
    double reward = 0.0;
    bool terminal = false;
  };
  virtual ~Environment() = default;
  virtual std::uint32_t num_states() const = 0;
  virtual std::uint32_t num_actions() const = 0;
  // Starts episode `episode`: in the task's start region, or (exploring) anywhere the learner may be.
  virtual std::uint32_t reset(std::uint64_t episode, bool exploring) = 0;
  virtual Step step(std::uint32_t action) = 0;
};

// The defaults are plain SARSA (the paper's baseline); cmdp's planner sets its own (planner.hpp).
struct SarsaOptions {
  double alpha = 0.1;        // learning rate
  double gamma = 0.98;
  double epsilon = 0.1;      // exploration at the first step
  double epsilon_end = 0.1;  // ... decaying linearly to this at the last step of the budget
  double initial_q = 0.0;    // > 0: optimistic initial values, which drive exploration
  double lambda = 0.0;       // eligibility trace decay (0: one-step SARSA)
  double explore = 0.0;      // share of episodes with an exploring start
  int max_episode_steps = 100;
  std::uint64_t budget = 1000000;  // environment steps (= simulator calls for a scene)
  std::uint64_t seed = 0;
  int curve_points = 20;     // learning curve: this many equal blocks of episodes
};

// One block of the learning curve: its episodes and how many reached the goal, in all and of those
// that began in the start region (the task's own episodes).
struct LearningBlock {
  std::uint64_t episodes = 0, successes = 0;
  std::uint64_t start_episodes = 0, start_successes = 0;
};

struct SarsaResult {
  std::vector<double> q;     // num_states x num_actions, row major
  std::uint64_t episodes = 0;
  std::uint64_t steps = 0;
  std::uint64_t successes = 0;        // episodes that reached the goal while learning
  std::uint64_t start_episodes = 0;   // episodes that began in the start region
  std::uint64_t start_successes = 0;  // ... and reached the goal
  std::vector<LearningBlock> curve;   // in order of the episodes
};

SarsaResult learn_sarsa(Environment& env, const SarsaOptions& opt);

// A scene as an environment: states are the nearest of `states` to the pose, actions are unit
// commands, an episode starts in the start region (or, exploring, at one of `states` outside the
// goal regions) and ends in a goal region (reward 1).
class SceneEnvironment final : public Environment {
 public:
  SceneEnvironment(const Scene& scene, const Engine& engine, const std::vector<Pose>& states, const KdTree& tree,
                   const std::vector<Twist>& actions, std::uint64_t seed);
  std::uint32_t num_states() const override { return static_cast<std::uint32_t>(states_.size()); }
  std::uint32_t num_actions() const override { return static_cast<std::uint32_t>(actions_.size()); }
  std::uint32_t reset(std::uint64_t episode, bool exploring) override;
  Step step(std::uint32_t action) override;
  const SimStats& stats() const { return sim_->stats(); }

 private:
  const Scene& scene_;
  const std::vector<Pose>& states_;
  const KdTree& tree_;
  const std::vector<Twist>& actions_;
  std::uint64_t seed_;
  std::unique_ptr<Simulator> sim_;
  std::unique_ptr<NoiseModel> noise_;
  std::optional<EpisodeNoise> episode_noise_;
  Pose pose_;
  std::uint64_t episode_ = 0, t_ = 0;
};

// Greedy in the learnt Q at the nearest state.
class SarsaPolicy final : public Controller {
 public:
  SarsaPolicy(const std::vector<double>& q, const KdTree& tree, const std::vector<Twist>& actions)
      : q_(q), tree_(tree), actions_(actions) {}
  Twist act(const Pose& pose) override;

 private:
  const std::vector<double>& q_;
  const KdTree& tree_;
  const std::vector<Twist>& actions_;
};

}  // namespace cmdp
