#include "cmdp/policy/composite_executor.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace cmdp {

void CompositeExecutor::reset() {
  flying_ = false;
  flight_steps_ = 0;
  history_.clear();
}

bool CompositeExecutor::flight_is_free(const Pose& from, const Pose& to) const {
  // The noise-free feedback law flies the space's straight path (interpolate). Conservative advancement
  // along it: no body point moves farther than L over the whole line, so from a point of
  // clearance c the next c / L of the line is free.
  const StateSpace& space = *scene_.space;
  const double L = space.sweep_bound(from, to, body_radius_);
  if (L <= 0.0) return true;
  for (double t = 0.0; t < 1.0;) {
    const Pose p = space.interpolate(from, to, t);
    if (space.distance(p, to) <= options_.flight.close_radius) return true;
    const double c = geometry_->clearance(p);
    if (c < 1e-3) return false;  // contact before the target's neighbourhood
    t += c / L;
  }
  return true;
}

std::uint32_t CompositeExecutor::search(const Pose& pose) const {
  const auto candidates = reachable_states(mdp_.states, tree_, pose, options_.search);
  std::vector<std::pair<double, std::uint32_t>> ranked;  // (worth, state), best first
  ranked.reserve(candidates.size());
  for (std::uint32_t t : candidates) {
    const Pose& s = mdp_.states[t];
    const double d = scene_.space->command_distance(s, pose);
    ranked.push_back({std::pow(scene_.gamma, d / scene_.physics.dt) * (mdp_.is_goal(t) ? 1.0 : solution_.value[t]), t});
  }
  if (ranked.empty()) return tree_.nearest(pose);
  // Ties go to the lower state index: deterministic.
  std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  // gamma^(distance / dt) prices a flight through free space: a target whose straight flight would
  // run into an obstacle first (e.g. deep inside a corridor, past its entrance) is not worth that.
  // From a pose already in contact the check says nothing, and it is skipped.
  if (options_.free_flights_only && geometry_->clearance(pose) > 0.0)
    for (const auto& [worth, t] : ranked)
      if (flight_is_free(pose, mdp_.states[t])) return t;
  return ranked.front().second;
}

void CompositeExecutor::fly(std::uint32_t target, const Pose& origin) {
  flying_ = true;
  target_ = target;
  origin_ = origin;
  last_pose_ = origin;
  flight_steps_ = 0;
}

std::int64_t CompositeExecutor::best_primitive_row(std::uint32_t s, std::int64_t excluded) const {
  std::int64_t best = -1;
  double best_q = -1.0;
  for (std::uint64_t r = mdp_.state_rows[s]; r < mdp_.state_rows[s + 1]; ++r) {
    if (mdp_.row_action[r] < 0 || static_cast<std::int64_t>(r) == excluded) continue;
    const double q = row_value(mdp_, r, solution_.value, scene_.gamma);
    if (q > best_q) {
      best_q = q;
      best = static_cast<std::int64_t>(r);
    }
  }
  return best >= 0 ? best : solution_.policy[s];
}

// Without noise a nearest-state policy can loop. Take the best other primitive action instead of
// repeating the move of an earlier decision when: back at the pose of one or two decisions ago (a
// two-step cycle, or pushing into a wall); wedged (the same primitive action at the same state for
// the last kJam decisions, each moving less than a quarter of what it commands); or back at a state
// it left within the last kHistory decisions, about to repeat the same move (a longer cycle).
std::int64_t CompositeExecutor::looping_row(const Pose& pose, std::uint32_t s, std::int64_t row) const {
  const std::size_t n = history_.size();
  if (n == 0) return -1;
  const StateSpace& space = *scene_.space;
  const Decision& last = history_.back();
  if (last.row >= 0 && (space.distance(pose, last.pose) < kStuck || jammed(pose, s, row))) return last.row;
  for (std::size_t back = 2; back <= n; ++back) {
    const Decision& h = history_[n - back];
    if (h.row < 0) continue;
    if (back == 2 && space.distance(pose, h.pose) < kStuck) return h.row;
    if (h.state == s && h.row == row && last.state != s) return h.row;
  }
  return -1;
}

bool CompositeExecutor::jammed(const Pose& pose, std::uint32_t s, std::int64_t row) const {
  if (row < 0 || mdp_.row_action[row] < 0 || history_.size() + 1 < kJam) return false;
  const double step = mdp_.actions[mdp_.row_action[row]].norm() * scene_.physics.dt;
  Pose after = pose;
  for (std::size_t j = 1; j < kJam; ++j) {
    const Decision& d = history_[history_.size() - j];
    if (d.state != s || d.row != row || scene_.space->distance(after, d.pose) >= 0.25 * step) return false;
    after = d.pose;
  }
  return true;
}

Twist CompositeExecutor::act(const Pose& pose) {
  double d = 0.0;
  const std::uint32_t s = tree_.nearest(pose, &d);
  const double clearance = geometry_->clearance(pose);
  bool stuck = false;
  if (flying_) {
    // A flight pressed against an obstacle inside the friction cone does not move: it is over too
    // (otherwise it would wait for max_steps), and the state's best primitive action takes over.
    stuck = flight_steps_ > 0 && scene_.space->distance(pose, last_pose_) < kStuck;
    const bool over = stuck ||
                      flight_over(pose, origin_, mdp_.states[target_], mdp_.states[s], d, clearance, options_.flight,
                                  *scene_.space) ||
                      flight_steps_ >= options_.flight.max_steps;
    if (!over) {
      ++flight_steps_;
      last_pose_ = pose;
      return scene_.space->feedback(pose, mdp_.states[target_]);
    }
    flying_ = false;
  }
  std::int64_t row = solution_.policy[s];
  if (stuck) {
    row = best_primitive_row(s);
  } else {
    const std::int64_t looped = looping_row(pose, s, row);
    if (looped >= 0) row = best_primitive_row(s, looped);
  }
  history_.push_back({pose, row, s});
  if (log_ && row >= 0) log_->push_back(row);
  if (history_.size() > kHistory) history_.erase(history_.begin());
  const bool dead_end = !mdp_.is_goal(s) && (row < 0 || solution_.value[s] <= 0.0);
  if ((clearance > options_.flight.contact_depth && d > options_.flight.close_radius) || dead_end) {
    // In free space, away from the cloud (or at a state that knows no way to the goal): find
    // where to (re)join the cloud.
    ++searches_;
    fly(search(pose), pose);
    ++flight_steps_;
    return scene_.space->feedback(pose, mdp_.states[target_]);
  }
  if (row < 0) return scene_.space->feedback(pose, mdp_.states[s]);  // near a goal state: fly into it
  const std::int32_t a = mdp_.row_action[row];
  if (a >= 0) return mdp_.actions[a];
  fly(mdp_.option_target[-a - 1], mdp_.states[s]);
  last_pose_ = pose;
  ++flight_steps_;
  return scene_.space->feedback(pose, mdp_.states[target_]);
}

}  // namespace cmdp
