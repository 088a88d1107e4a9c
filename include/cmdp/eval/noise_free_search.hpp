#pragma once
// A ground truth for noise-free execution: the shortest sequence of primitive actions that takes a
// pose into a goal region in the real engine without noise, found by beam search. Each depth
// expands every kept pose by every action, merges poses that fall into the same small (x, y,
// theta) cell, and keeps the `beam` poses with the smallest depth + lower bound (the straight-line
// gap to the nearest goal region over the fastest action's step). A beam that never prunes would be
// exact up to the merging; a pruned one gives a path length that an optimal noise-free policy
// cannot exceed -- what a policy's noise-free steps are compared with (cmdp corridor).
#include <cstdint>
#include <vector>

#include "cmdp/pose.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/engine/simulator.hpp"

namespace cmdp {

struct BeamSearchOptions {
  std::size_t beam = 1000;  // poses kept per depth
  double cell = 0.004;      // merge poses closer than this in x, y and theta
  int max_steps = 0;        // 0: the scene's step budget
};

struct BeamSearchResult {
  int steps = -1;               // path length, -1: no goal within max_steps
  int goal = -1;                // the goal region it ends in
  std::vector<Pose> path;       // start to the first pose inside the goal
  std::uint64_t expansions = 0; // propagate() calls
};

BeamSearchResult noise_free_shortest_path(const Scene& scene, Simulator& sim, const Pose& start,
                                          const std::vector<Twist>& actions, const BeamSearchOptions& options = {});

}  // namespace cmdp
