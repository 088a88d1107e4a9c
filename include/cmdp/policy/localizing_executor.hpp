#pragma once
// Finding the fixture by touch (issue 19): a plan believes the fixture is where its scene says; a
// camera may have put it a few millimetres off. This executor keeps a belief over a grid of
// candidate fixtures (the scene's `localize` ranges, engine/world.hpp) and runs the plan in the
// frame of the most likely one. After each step it asks, for every candidate, how likely the pose
// it now measures was given the pose and command before: K outcomes of that step simulated in the
// candidate's world, with the same K noise draws for every candidate (so free space, where every
// candidate predicts the same, says nothing, and contact -- the peg resting on a surface where one
// candidate has the hole -- tells them apart), scored by a Gaussian kernel as wide as a step's noise.
// A Bayes filter with that likelihood; the estimate moves only when another candidate is strictly
// more likely (ties keep it, then go to the nearest), so it starts, and stays, at the scene's fixture
// until contact says otherwise. The most likely candidate, not the posterior mean: a belief split
// between "left of the peg" and "right of it" has its mean where contact has ruled the hole out.
// K = 32: at sigma 0.5 the filter's own sampling noise moved the estimate by up to 0.04 with K = 16
// (92.0% in the world as planned against 97.7% without localizing; 93.3% with 32, 95.7% with 64,
// with twice and four times the simulations). Deterministic: the noise draws are keyed by the step's index.
#include <cstdint>
#include <memory>
#include <vector>

#include "cmdp/engine/simulator.hpp"
#include "cmdp/engine/world.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/policy/controller.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

class LocalizingExecutor final : public Controller {
 public:
  static constexpr int kOutcomes = 32;         // K: simulated outcomes per candidate and step
  static constexpr double kFloor = 1e-3;       // likelihood floor: one step costs a candidate at most log(1/kFloor)
  static constexpr double kDropped = 30.0;     // log-likelihood behind the best at which a candidate is dropped

  // `inner` acts in the scene's frame; `scene` must outlive this (the plan's, with its localize block).
  LocalizingExecutor(const Scene& scene, const Engine& engine, std::unique_ptr<Controller> inner);

  ~LocalizingExecutor() override;
  void reset() override;
  Twist act(const Pose& pose) override;
  std::uint64_t searches() const override { return inner_->searches(); }
  // Ahead: the K outcomes of each candidate for the step just commanded are simulated on a worker
  // thread while the robot moves, and act() scores the measurement against them (Controller).
  void run_ahead(bool on) override;
  void settle() override;

  const std::vector<FixtureCandidate>& candidates() const { return candidates_; }
  // The current estimate's index into candidates(), and each candidate's log-likelihood relative to
  // the best (0 for the best; -infinity once dropped).
  std::size_t estimate() const { return current_; }
  const std::vector<double>& log_weights() const { return log_w_; }
  // Steps whose likelihoods were simulated since reset().
  std::uint64_t updates() const { return updates_; }

 private:
  class Worker;
  void update(const Pose& measured);
  // The K outcomes of the last step in each candidate's world that `simulate_[i]` says.
  void simulate();

  const Scene& scene_;
  std::unique_ptr<Controller> inner_;
  std::unique_ptr<Simulator> sim_;
  std::unique_ptr<NoiseModel> noise_;
  std::vector<FixtureCandidate> candidates_;
  WorldSpread nuisance_;  // the robust spread's friction and sigma: what the likelihood averages over
  std::vector<double> log_w_;
  std::size_t nominal_ = 0, current_ = 0;
  double kernel_ = 0.0;  // the kernel's width: a step's noise, the model's largest sigma times dt
  bool has_last_ = false;
  Pose last_pose_;
  Twist last_command_;
  std::uint64_t updates_ = 0;
  std::vector<Pose> outcomes_;   // candidate i's outcome k at i * kOutcomes + k
  std::vector<char> simulate_;   // which candidates simulate() runs
  std::unique_ptr<Worker> worker_;  // run_ahead's (null: in act)
  bool pending_ = false;            // the worker holds this step's outcomes, or is making them
};

}  // namespace cmdp
