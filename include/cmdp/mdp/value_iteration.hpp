#pragma once
// Value iteration with gamma^tau discounting (paper II-F, eq. 3-4, and III-D, eq. 8-9):
//   Q(s, a) = sum_s' T(s, a, s') gamma^tau(s, a, s') (R(s') + V(s')),  V(s) = max_a Q(s, a),
// R(s') = 1 when s' is a goal state; goal states are absorbing with V = 0.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cmdp/mdp/mdp.hpp"

namespace cmdp {

enum class SolveStatus { Converged, IterationLimit };
const char* to_string(SolveStatus status);
std::optional<SolveStatus> parse_solve_status(const std::string& name);  // as to_string writes it

struct SolveOptions {
  double gamma = 0.98;
  double tolerance = 1e-7;   // stop when no value changes by more than this
  int max_iterations = 20000;
  int threads = 1;
  // Start from these values (one per state) instead of 0: a robust plan's persistence rounds only
  // lower probabilities, so the last round's values are an upper bound the sweeps come down from.
  const std::vector<double>* initial = nullptr;
};

struct Solution {
  std::vector<double> value;          // per state
  std::vector<std::int64_t> policy;   // best row per state, -1 for goal states and states without rows
  SolveStatus status = SolveStatus::IterationLimit;
  int iterations = 0;
  double residual = 0.0;              // largest change in the last iteration
};

// Synchronous (Jacobi) sweeps, parallel over states: the result does not depend on thread count.
Solution value_iteration(const Mdp& mdp, const SolveOptions& opt);

// Expected discounted return of row r under values v.
double row_value(const Mdp& mdp, std::uint64_t row, const std::vector<double>& v, double gamma);

}  // namespace cmdp
