#pragma once
// The planning pipelines end to end: sample states, index them, build transitions, solve.
#include <cstdint>
#include <memory>

#include "cmdp/mdp/mdp.hpp"
#include "cmdp/mdp/value_iteration.hpp"
#include "cmdp/nn/kdtree.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/sim/simulator.hpp"
#include "cmdp/sim/box2d_simulator.hpp"

namespace cmdp {

struct PlanOptions {
  std::size_t samples = 25000;       // sampled states (goal states come on top)
  std::size_t goal_samples = 50;     // explicit states per goal region
  int action_resolution = 1;         // 26 primitive actions
  int samples_per_action = 24;       // M, Monte Carlo outcomes per (state, action)
  std::uint64_t seed = 0;
  int threads = 1;
  SimOptions sim;
  bool progress = false;             // progress bars on stderr
  double tolerance = 1e-7;           // value iteration stopping threshold
  int max_iterations = 20000;
};

struct PlanTiming {
  double sampling_s = 0.0;
  double transitions_s = 0.0;  // includes building the KD-tree
  double solve_s = 0.0;
  double plan_s = 0.0;
};

// Not movable: the tree indexes mdp.states in place.
struct Plan {
  Mdp mdp;
  std::unique_ptr<KdTree> tree;
  Solution solution;
  PlanTiming timing;
  SimStats stats;                   // simulator calls made while planning
  std::uint64_t candidates = 0;     // random poses drawn while sampling
  Plan() = default;
  Plan(const Plan&) = delete;
  Plan& operator=(const Plan&) = delete;
};

// The full MDP (paper Section II).
std::unique_ptr<Plan> plan_full(const Scene& scene, const PlanOptions& opt);

}  // namespace cmdp
