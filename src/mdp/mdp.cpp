#include "cmdp/mdp/mdp.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace cmdp {

namespace {
template <class T>
std::size_t bytes_of(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
}  // namespace

std::size_t Mdp::num_goal_states() const {
  return static_cast<std::size_t>(std::count_if(goal.begin(), goal.end(), [](std::int32_t g) { return g >= 0; }));
}

std::size_t Mdp::bytes() const {
  return bytes_of(states) + bytes_of(goal) + bytes_of(actions) + bytes_of(option_target) + bytes_of(state_rows) +
         bytes_of(row_action) + bytes_of(row_outcomes) + bytes_of(next) + bytes_of(prob) + bytes_of(tau);
}

std::string Mdp::check(bool partial_rows) const {
  std::ostringstream why;
  const std::size_t S = states.size();
  if (goal.size() != S) return "goal flags do not match the state count";
  if (state_rows.size() != S + 1 || state_rows.front() != 0) return "state_rows must have S + 1 entries from 0";
  if (state_rows.back() != row_action.size()) return "state_rows does not end at the row count";
  if (row_outcomes.size() != row_action.size() + 1 || row_outcomes.front() != 0)
    return "row_outcomes must have R + 1 entries from 0";
  if (row_outcomes.back() != next.size() || prob.size() != next.size() || tau.size() != next.size())
    return "outcome arrays have different lengths";
  for (std::size_t s = 0; s < S; ++s)
    if (state_rows[s] > state_rows[s + 1]) {
      why << "state_rows decreases at state " << s;
      return why.str();
    }
  // Every offset first (a later one beyond the arrays must not be read through by an earlier row).
  for (std::size_t r = 0; r < row_action.size(); ++r)
    if (row_outcomes[r] >= row_outcomes[r + 1]) {
      why << "row " << r << " has no outcomes";
      return why.str();
    }
  for (std::size_t r = 0; r < row_action.size(); ++r) {
    const std::int32_t a = row_action[r];
    if ((a >= 0 && static_cast<std::size_t>(a) >= actions.size()) ||
        (a < 0 && static_cast<std::size_t>(-a - 1) >= option_target.size())) {
      why << "row " << r << " names action " << a << ", which does not exist";
      return why.str();
    }
    double sum = 0.0;
    for (std::uint64_t k = row_outcomes[r]; k < row_outcomes[r + 1]; ++k) {
      if (next[k] >= S) {
        why << "row " << r << " leads to state " << next[k] << " of " << S;
        return why.str();
      }
      if (!(prob[k] > 0.0f && prob[k] <= 1.0f) || !(tau[k] >= 0.0f) || !std::isfinite(tau[k])) {
        why << "row " << r << " has probability " << prob[k] << " or duration " << tau[k] << " out of range";
        return why.str();
      }
      sum += prob[k];
    }
    if (partial_rows ? sum > 1.0 + 1e-4 : std::abs(sum - 1.0) > 1e-4) {
      why << "probabilities of row " << r << " sum to " << sum;
      return why.str();
    }
  }
  return "";
}

void StateRows::add_row(std::int32_t action_id, std::vector<std::uint32_t>& outcomes,
                        const std::vector<float>* durations, const std::vector<float>* weights) {
  // Sort outcome indices (and their durations) by next state, then merge runs.
  std::vector<std::size_t> order(outcomes.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return outcomes[a] != outcomes[b] ? outcomes[a] < outcomes[b] : a < b;
  });
  const auto mass = [&](std::size_t k) { return weights ? static_cast<double>((*weights)[k]) : 1.0; };
  double total = 0.0;
  for (std::size_t k = 0; k < outcomes.size(); ++k) total += mass(k);
  std::uint32_t rows = 0;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    double m = 0.0, tau_sum = 0.0;
    while (j < order.size() && outcomes[order[j]] == outcomes[order[i]]) {
      m += mass(order[j]);
      tau_sum += mass(order[j]) * (durations ? (*durations)[order[j]] : 1.0);
      ++j;
    }
    next.push_back(outcomes[order[i]]);
    // Unweighted: (1 / n) * count in float, as before weights existed (same bits, same plans).
    prob.push_back(weights ? static_cast<float>(m / total)
                           : 1.0f / static_cast<float>(outcomes.size()) * static_cast<float>(j - i));
    tau.push_back(static_cast<float>(tau_sum / m));  // unweighted: the plain mean
    ++rows;
    i = j;
  }
  action.push_back(action_id);
  count.push_back(rows);
}

void append(Mdp& mdp, const StateRows& rows) {
  if (mdp.state_rows.empty()) mdp.state_rows.push_back(0);
  if (mdp.row_outcomes.empty()) mdp.row_outcomes.push_back(0);
  const auto base = static_cast<std::int32_t>(mdp.option_target.size());
  mdp.option_target.insert(mdp.option_target.end(), rows.option_targets.begin(), rows.option_targets.end());
  for (std::size_t r = 0; r < rows.action.size(); ++r) {
    mdp.row_action.push_back(rows.action[r] >= 0 ? rows.action[r] : rows.action[r] - base);
    mdp.row_outcomes.push_back(mdp.row_outcomes.back() + rows.count[r]);
  }
  mdp.next.insert(mdp.next.end(), rows.next.begin(), rows.next.end());
  mdp.prob.insert(mdp.prob.end(), rows.prob.begin(), rows.prob.end());
  mdp.tau.insert(mdp.tau.end(), rows.tau.begin(), rows.tau.end());
  mdp.state_rows.push_back(mdp.row_action.size());
}

void assemble(Mdp& mdp, std::vector<StateRows>& rows, bool keep) {
  mdp.state_rows.assign(1, 0);
  mdp.row_outcomes.assign(1, 0);
  mdp.row_action.clear();
  mdp.next.clear();
  mdp.prob.clear();
  mdp.tau.clear();
  mdp.option_target.clear();
  for (auto& r : rows) {
    append(mdp, r);
    if (!keep) r = StateRows{};
  }
}

}  // namespace cmdp
