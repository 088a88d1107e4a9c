// Whether a solved plan has a way into the goal (mdp/goal_reach.hpp), against the ground truth: the
// states from which the goal is reachable in the transition graph (a search backwards from it).
#include "cmdp/mdp/goal_reach.hpp"

#include <gtest/gtest.h>

#include <deque>

#include "cmdp/rng.hpp"

using namespace cmdp;

namespace {

// S states at x = s; the first `closed` states lead only among themselves (a class cut off from
// the goal), the rest anywhere; the last `goals` states are goal states. Outcomes into a goal are
// rare, so that reaching it takes several steps.
Mdp cut_off_mdp(int S, int closed, int goals, std::uint64_t seed) {
  CounterRng rng(seed, Stream::Validation);
  Mdp m;
  m.states.resize(S);
  m.goal.assign(S, -1);
  for (int s = 0; s < S; ++s) m.states[s][0] = s;
  for (int g = 0; g < goals; ++g) m.goal[S - 1 - g] = 0;
  m.actions.assign(2, Twist{1, 0, 0});
  for (int s = 0; s < S; ++s) {
    StateRows rows;
    if (m.goal[s] < 0)
      for (int a = 0; a < 2; ++a) {
        std::vector<std::uint32_t> out;
        for (int k = 0; k < 3; ++k) {
          const int range = s < closed ? closed : S - goals;
          std::uint32_t n = static_cast<std::uint32_t>(rng.uniform() * range);
          if (s >= closed && rng.uniform() < 0.05) n = static_cast<std::uint32_t>(S - 1);  // into the goal
          out.push_back(n);
        }
        rows.add_row(a, out, nullptr);
      }
    append(m, rows);
  }
  return m;
}

std::vector<bool> reachable_backwards(const Mdp& m) {
  const std::size_t S = m.num_states();
  std::vector<std::vector<std::uint32_t>> into(S);
  for (std::size_t s = 0; s < S; ++s)
    for (std::uint64_t r = m.state_rows[s]; r < m.state_rows[s + 1]; ++r)
      for (std::uint64_t k = m.row_outcomes[r]; k < m.row_outcomes[r + 1]; ++k)
        if (m.prob[k] > 0) into[m.next[k]].push_back(static_cast<std::uint32_t>(s));
  std::vector<bool> seen(S, false);
  std::deque<std::uint32_t> queue;
  for (std::size_t s = 0; s < S; ++s)
    if (m.is_goal(s)) queue.push_back(static_cast<std::uint32_t>(s));
  while (!queue.empty()) {
    const std::uint32_t n = queue.front();
    queue.pop_front();
    for (std::uint32_t s : into[n])
      if (!seen[s] && !m.is_goal(s)) {
        seen[s] = true;
        queue.push_back(s);
      }
  }
  return seen;
}

Region interval(double lo, double hi) {
  Region r;
  r.dim = 1;
  r.axis[0] = {lo, hi};
  return r;
}

}  // namespace

TEST(GoalReach, PositiveValuesAreTheStatesThatCanReachTheGoal) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Mdp m = cut_off_mdp(300, 40, 3, seed);
    ASSERT_EQ(m.check(), "");
    SolveOptions opt;
    opt.gamma = 0.98;
    const Solution sol = value_iteration(m, opt);
    const std::vector<bool> truth = reachable_backwards(m);
    std::size_t want = 0;
    for (std::size_t s = 0; s < m.num_states(); ++s) want += truth[s];
    const GoalReach all = goal_reach(m, sol, interval(0, 299));
    EXPECT_EQ(all.goal_states, 3u);
    EXPECT_EQ(all.other_states, 297u);
    EXPECT_EQ(all.reaching, want) << "seed " << seed;
    EXPECT_LE(all.reaching, 297u - 40u);  // the closed class never reaches
    EXPECT_EQ(all.start_states, 300u);
    EXPECT_TRUE(reach_warnings(all).empty());

    // A start region over the closed class alone: every start is cut off, and the plan says so.
    const GoalReach cut = goal_reach(m, sol, interval(0, 39));
    EXPECT_EQ(cut.start_states, 40u);
    EXPECT_EQ(cut.start_reaching, 0u);
    const auto w = reach_warnings(cut);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("none of the 40 states in the start region"), std::string::npos) << w[0];
  }
}

// Value iteration "converges" at once (residual 0) on a plan with no row into the goal: the
// warning is what tells the user.
TEST(GoalReach, APlanWithoutAWayInWarnsThoughValueIterationConverged) {
  Mdp m = cut_off_mdp(100, 97, 3, 9);  // every non-goal state in the closed class
  const Solution sol = value_iteration(m, SolveOptions{});
  EXPECT_EQ(sol.status, SolveStatus::Converged);
  EXPECT_EQ(sol.residual, 0.0);
  const GoalReach r = goal_reach(m, sol, interval(-1, -1));
  EXPECT_EQ(r.reaching, 0u);
  const auto w = reach_warnings(r);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("no state outside the goal has a way into it"), std::string::npos) << w[0];

  m.goal.assign(m.num_states(), -1);  // no goal state at all
  EXPECT_NE(reach_warnings(goal_reach(m, value_iteration(m, SolveOptions{}), interval(0, 1)))[0].find(
                "no state of the plan lies in a goal region"),
            std::string::npos);
}
