#include "cmdp/mdp/value_iteration.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "cmdp/rng.hpp"

using namespace cmdp;

namespace {

// A random small MDP: states 0..S-1, the last `goals` are goal states, `A` actions with random
// sparse outcome distributions and durations tau.
Mdp random_mdp(int S, int goals, int A, std::uint64_t seed, bool options) {
  CounterRng rng(seed, Stream::Validation);
  Mdp m;
  m.states.resize(S);
  m.goal.assign(S, -1);
  for (int g = 0; g < goals; ++g) m.goal[S - 1 - g] = 0;
  m.actions.assign(A, Twist{1, 0, 0});
  for (int s = 0; s < S; ++s) {
    StateRows rows;
    if (m.goal[s] < 0) {
      for (int a = 0; a < A; ++a) {
        std::vector<std::uint32_t> out;
        std::vector<float> dur;
        const int n = 1 + static_cast<int>(rng.uniform() * 6);
        for (int k = 0; k < n; ++k) {
          out.push_back(static_cast<std::uint32_t>(rng.uniform() * S));
          dur.push_back(options ? static_cast<float>(1 + std::floor(rng.uniform() * 8)) : 1.0f);
        }
        if (options && a == A - 1) {  // the last action is a feedback option (towards state 0)
          rows.option_targets.push_back(0);
          rows.add_row(-static_cast<std::int32_t>(rows.option_targets.size()), out, &dur);
        } else {
          rows.add_row(a, out, &dur);
        }
      }
    }
    append(m, rows);
  }
  return m;
}

// Exact optimum by enumerating every deterministic policy and solving (I - P_d) v = r_d.
std::vector<double> exact_optimum(const Mdp& m, double gamma) {
  const int S = static_cast<int>(m.num_states());
  std::vector<int> choice(S, 0);
  std::vector<double> best(S, -1.0);
  for (;;) {
    Eigen::MatrixXd M = Eigen::MatrixXd::Identity(S, S);
    Eigen::VectorXd r = Eigen::VectorXd::Zero(S);
    for (int s = 0; s < S; ++s) {
      if (m.is_goal(s)) continue;
      const std::uint64_t row = m.state_rows[s] + choice[s];
      for (std::uint64_t k = m.row_outcomes[row]; k < m.row_outcomes[row + 1]; ++k) {
        const double d = m.prob[k] * std::pow(gamma, m.tau[k]);
        if (m.is_goal(m.next[k])) r[s] += d;
        else M(s, m.next[k]) -= d;
      }
    }
    const Eigen::VectorXd v = M.fullPivLu().solve(r);
    for (int s = 0; s < S; ++s) best[s] = std::max(best[s], v[s]);
    int s = 0;  // next policy, odometer style
    for (; s < S; ++s) {
      if (m.is_goal(s)) continue;
      const int A = static_cast<int>(m.state_rows[s + 1] - m.state_rows[s]);
      if (++choice[s] < A) break;
      choice[s] = 0;
    }
    if (s == S) break;
  }
  for (int s = 0; s < S; ++s)
    if (m.is_goal(s)) best[s] = 0.0;
  return best;
}

}  // namespace

TEST(ValueIteration, MatchesTheExactlySolvedSmallMdp) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Mdp m = random_mdp(7, 1, 3, seed, false);
    ASSERT_EQ(m.check(), "");
    SolveOptions opt;
    opt.gamma = 0.9;
    opt.tolerance = 1e-12;
    const Solution sol = value_iteration(m, opt);
    EXPECT_EQ(sol.status, SolveStatus::Converged);
    const auto exact = exact_optimum(m, opt.gamma);
    for (std::size_t s = 0; s < m.num_states(); ++s) EXPECT_NEAR(sol.value[s], exact[s], 1e-9) << seed << " " << s;
    // The greedy row attains the value.
    for (std::size_t s = 0; s < m.num_states(); ++s) {
      if (m.is_goal(s)) continue;
      EXPECT_NEAR(row_value(m, sol.policy[s], sol.value, opt.gamma), sol.value[s], 1e-9);
    }
  }
}

TEST(ValueIteration, GammaToTheTauMatchesTheExactlySolvedOptionMdp) {
  for (std::uint64_t seed = 11; seed <= 15; ++seed) {
    const Mdp m = random_mdp(6, 1, 3, seed, true);
    ASSERT_EQ(m.check(), "");
    SolveOptions opt;
    opt.gamma = 0.95;
    opt.tolerance = 1e-12;
    const Solution sol = value_iteration(m, opt);
    const auto exact = exact_optimum(m, opt.gamma);
    for (std::size_t s = 0; s < m.num_states(); ++s) EXPECT_NEAR(sol.value[s], exact[s], 1e-9) << seed << " " << s;
  }
}

TEST(ValueIteration, ChainValuesAreGammaToTheDistance) {
  // 0 -> 1 -> 2 -> 3 (goal), deterministic, one action: V(s) = gamma^(3 - s).
  Mdp m;
  m.states.resize(4);
  m.goal = {-1, -1, -1, 0};
  m.actions = {Twist{1, 0, 0}};
  for (std::uint32_t s = 0; s < 4; ++s) {
    StateRows rows;
    if (s < 3) {
      std::vector<std::uint32_t> out = {s + 1};
      rows.add_row(0, out, nullptr);
    }
    append(m, rows);
  }
  SolveOptions opt;
  opt.gamma = 0.9;
  const Solution sol = value_iteration(m, opt);
  EXPECT_NEAR(sol.value[0], 0.729, 1e-12);
  EXPECT_NEAR(sol.value[2], 0.9, 1e-12);
  EXPECT_EQ(sol.policy[3], -1);
  opt.max_iterations = 2;
  opt.tolerance = 0.0;
  const Solution cut = value_iteration(m, opt);
  EXPECT_EQ(cut.status, SolveStatus::IterationLimit);
  EXPECT_EQ(cut.iterations, 2);
}

TEST(StateRows, WeightedOutcomesAreNormalisedAndMerged) {
  StateRows rows;
  std::vector<std::uint32_t> out = {7, 3, 7, 5};
  const std::vector<float> masses = {0.5f, 0.25f, 1.0f, 0.25f};  // two samples' worth, not summing to 1
  const std::vector<float> durations = {1.0f, 2.0f, 4.0f, 1.0f};
  rows.add_row(2, out, &durations, &masses);
  ASSERT_EQ(rows.count.size(), 1u);
  ASSERT_EQ(rows.count[0], 3u);
  EXPECT_EQ(rows.next, (std::vector<std::uint32_t>{3, 5, 7}));
  EXPECT_FLOAT_EQ(rows.prob[0], 0.125f);
  EXPECT_FLOAT_EQ(rows.prob[1], 0.125f);
  EXPECT_FLOAT_EQ(rows.prob[2], 0.75f);
  EXPECT_FLOAT_EQ(rows.tau[2], 3.0f);  // (0.5 * 1 + 1.0 * 4) / 1.5
  // Without masses every entry counts once, as before.
  StateRows plain;
  std::vector<std::uint32_t> again = {7, 3, 7, 5};
  plain.add_row(2, again, &durations);
  EXPECT_FLOAT_EQ(plain.prob[2], 0.5f);
  EXPECT_FLOAT_EQ(plain.tau[2], 2.5f);
}
