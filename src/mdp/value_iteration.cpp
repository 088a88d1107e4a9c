#include "cmdp/mdp/value_iteration.hpp"

#include <algorithm>
#include <cmath>

#include "cmdp/parallel.hpp"

namespace cmdp {

const char* to_string(SolveStatus status) {
  return status == SolveStatus::Converged ? "converged" : "iteration_limit";
}

std::optional<SolveStatus> parse_solve_status(const std::string& name) {
  for (SolveStatus s : {SolveStatus::Converged, SolveStatus::IterationLimit})
    if (name == to_string(s)) return s;
  return std::nullopt;
}

double row_value(const Mdp& mdp, std::uint64_t r, const std::vector<double>& v, double gamma) {
  double q = 0.0;
  for (std::uint64_t k = mdp.row_outcomes[r]; k < mdp.row_outcomes[r + 1]; ++k) {
    const std::uint32_t n = mdp.next[k];
    const double target = mdp.is_goal(n) ? 1.0 : v[n];
    q += mdp.prob[k] * std::pow(gamma, mdp.tau[k]) * target;
  }
  return q;
}

namespace {

// Same as row_value with the discount factors precomputed.
inline double row_q(const Mdp& mdp, const std::vector<double>& discount, const std::vector<double>& target,
                    std::uint64_t r) {
  double q = 0.0;
  for (std::uint64_t k = mdp.row_outcomes[r]; k < mdp.row_outcomes[r + 1]; ++k) q += discount[k] * target[mdp.next[k]];
  return q;
}

}  // namespace

Solution value_iteration(const Mdp& mdp, const SolveOptions& opt) {
  const std::size_t S = mdp.num_states();
  std::vector<double> discount(mdp.num_outcomes());
  for (std::size_t k = 0; k < discount.size(); ++k) discount[k] = mdp.prob[k] * std::pow(opt.gamma, mdp.tau[k]);

  // target[s] = R(s) + V(s): 1 for goal states (absorbing, V = 0), V(s) otherwise.
  std::vector<double> target(S, 0.0), fresh(S, 0.0), change(S, 0.0);
  for (std::size_t s = 0; s < S; ++s)
    target[s] = mdp.is_goal(s) ? 1.0 : (opt.initial && opt.initial->size() == S ? (*opt.initial)[s] : 0.0);

  Solution sol;
  for (sol.iterations = 1; sol.iterations <= opt.max_iterations; ++sol.iterations) {
    parallel_for(
        S, opt.threads,
        [&](std::size_t s, int) {
          if (mdp.is_goal(s)) {
            fresh[s] = 1.0;
            change[s] = 0.0;
            return;
          }
          double best = 0.0;
          for (std::uint64_t r = mdp.state_rows[s]; r < mdp.state_rows[s + 1]; ++r)
            best = std::max(best, row_q(mdp, discount, target, r));
          change[s] = std::abs(best - target[s]);
          fresh[s] = best;
        },
        1024);
    target.swap(fresh);
    sol.residual = S ? *std::max_element(change.begin(), change.end()) : 0.0;
    if (sol.residual <= opt.tolerance) {
      sol.status = SolveStatus::Converged;
      break;
    }
  }
  if (sol.iterations > opt.max_iterations) sol.iterations = opt.max_iterations;

  sol.value.assign(S, 0.0);
  sol.policy.assign(S, -1);
  for (std::size_t s = 0; s < S; ++s) {
    if (mdp.is_goal(s)) continue;
    sol.value[s] = target[s];
    double best = -1.0;
    for (std::uint64_t r = mdp.state_rows[s]; r < mdp.state_rows[s + 1]; ++r) {
      const double q = row_q(mdp, discount, target, r);
      if (q > best) {  // first best row wins ties: deterministic
        best = q;
        sol.policy[s] = static_cast<std::int64_t>(r);
      }
    }
  }
  return sol;
}

}  // namespace cmdp
