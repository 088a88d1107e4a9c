#include "cmdp/baselines/sarsa.hpp"

#include <algorithm>

#include "cmdp/eval/evaluate.hpp"
#include "cmdp/rng.hpp"

namespace cmdp {
namespace {

// The best action; ties (e.g. an unvisited state, all zero) are broken by `pick` in [0, 1), so that
// a tie does not always favour the first action.
std::uint32_t greedy(const std::vector<double>& q, std::uint32_t s, std::uint32_t A, double pick) {
  const double* row = q.data() + static_cast<std::size_t>(s) * A;
  const double best = *std::max_element(row, row + A);
  std::uint32_t ties = 0;
  for (std::uint32_t a = 0; a < A; ++a) ties += row[a] == best ? 1 : 0;
  auto k = std::min(static_cast<std::uint32_t>(pick * ties), ties - 1);
  for (std::uint32_t a = 0; a < A; ++a)
    if (row[a] == best && k-- == 0) return a;
  return 0;
}

std::uint32_t epsilon_greedy(const std::vector<double>& q, std::uint32_t s, std::uint32_t A, double eps,
                             CounterRng& rng) {
  const double u = rng.uniform(), pick = rng.uniform();
  return u < eps ? std::min(static_cast<std::uint32_t>(pick * A), A - 1) : greedy(q, s, A, pick);
}

}  // namespace

SarsaResult learn_sarsa(Environment& env, const SarsaOptions& opt) {
  const std::uint32_t S = env.num_states(), A = env.num_actions();
  SarsaResult res;
  res.q.assign(static_cast<std::size_t>(S) * A, opt.initial_q);
  std::vector<unsigned char> outcome;  // per episode: bit 0 reached the goal, bit 1 began in the start region
  // The episode's eligibility traces: (Q index, trace), replacing; traces below kDropTrace are dropped
  // (their updates would be below rounding of any Q that matters), so a step costs O(episode length).
  constexpr double kDropTrace = 1e-6;
  std::vector<std::pair<std::size_t, double>> trace;
  const double decay = opt.gamma * opt.lambda;
  while (res.steps < opt.budget) {
    const double progress = static_cast<double>(res.steps) / static_cast<double>(opt.budget);
    const double eps = opt.epsilon_end + (opt.epsilon - opt.epsilon_end) * (1.0 - progress);
    CounterRng rng(opt.seed, Stream::Learning, res.episodes);
    // Drawn from its own counter, so that plain SARSA's draws are the same with or without it.
    const bool exploring = opt.explore > 0 && CounterRng(opt.seed, Stream::Learning, res.episodes, 3).uniform() < opt.explore;
    std::uint32_t s = env.reset(res.episodes, exploring);
    std::uint32_t a = epsilon_greedy(res.q, s, A, eps, rng);
    bool success = false;
    trace.clear();
    for (int t = 0; t < opt.max_episode_steps && res.steps < opt.budget; ++t) {
      const Environment::Step st = env.step(a);
      ++res.steps;
      const std::size_t at = static_cast<std::size_t>(s) * A + a;
      std::uint32_t a2 = 0;
      double target = st.reward;
      if (!st.terminal) {
        a2 = epsilon_greedy(res.q, st.state, A, eps, rng);
        target = st.reward + opt.gamma * res.q[static_cast<std::size_t>(st.state) * A + a2];
      }
      if (opt.lambda <= 0) {
        res.q[at] += opt.alpha * (target - res.q[at]);
      } else {
        const double delta = target - res.q[at];
        auto it = std::find_if(trace.begin(), trace.end(), [at](const auto& e) { return e.first == at; });
        if (it == trace.end()) trace.emplace_back(at, 1.0);
        else it->second = 1.0;
        std::size_t kept = 0;
        for (auto& [i, e] : trace) {
          res.q[i] += opt.alpha * delta * e;
          e *= decay;
          if (e >= kDropTrace) trace[kept++] = {i, e};
        }
        trace.resize(kept);
      }
      if (st.terminal) {
        success = st.reward > 0;
        break;
      }
      s = st.state;
      a = a2;
    }
    ++res.episodes;
    res.successes += success ? 1 : 0;
    res.start_episodes += exploring ? 0 : 1;
    res.start_successes += success && !exploring ? 1 : 0;
    outcome.push_back(static_cast<unsigned char>((success ? 1 : 0) | (exploring ? 0 : 2)));
  }
  const int blocks = std::max(1, opt.curve_points);
  for (int p = 0; p < blocks; ++p) {
    const std::size_t b = outcome.size() * p / blocks, e = outcome.size() * (p + 1) / blocks;
    LearningBlock blk;
    for (std::size_t i = b; i < e; ++i) {
      const bool ok = outcome[i] & 1, from_start = outcome[i] & 2;
      ++blk.episodes;
      blk.successes += ok;
      blk.start_episodes += from_start;
      blk.start_successes += ok && from_start;
    }
    res.curve.push_back(blk);
  }
  return res;
}

SceneEnvironment::SceneEnvironment(const Scene& scene, const Engine& engine, const std::vector<Pose>& states,
                                   const KdTree& tree, const std::vector<Twist>& actions, std::uint64_t seed)
    : scene_(scene), states_(states), tree_(tree), actions_(actions), seed_(seed), sim_(engine.make_simulator()),
      noise_(make_noise_model(scene)) {}

std::uint32_t SceneEnvironment::reset(std::uint64_t episode, bool exploring) {
  episode_ = episode;
  t_ = 0;
  CounterRng bias_rng(seed_, Stream::Learning, episode, 5);
  episode_noise_.emplace(*noise_, bias_rng);
  if (exploring) {
    // A sampled state (valid by construction) outside the goal regions, drawn uniformly (a state
    // set inside the goals, which no scene has, falls back to the start region).
    CounterRng rng(seed_, Stream::Learning, episode, 4);
    for (int tries = 0; tries < 1000 && !states_.empty(); ++tries) {
      const auto i = std::min(static_cast<std::size_t>(rng.uniform() * states_.size()), states_.size() - 1);
      if (scene_.goal_index(states_[i]) < 0) {
        pose_ = states_[i];
        return static_cast<std::uint32_t>(i);
      }
    }
  }
  // Learning episodes start like evaluation trials but from the Learning stream: SARSA never sees
  // the starts or the noise it is evaluated on.
  CounterRng rng(seed_, Stream::Learning, episode, 1);
  for (;;) {
    const Pose p = scene_.space->sample(scene_.start, rng);
    if (sim_->is_valid(p)) {
      pose_ = p;
      break;
    }
  }
  return tree_.nearest(pose_);
}

Environment::Step SceneEnvironment::step(std::uint32_t action) {
  CounterRng rng(seed_, Stream::Learning, episode_, 2, t_++);
  const Twist& u = actions_[action];
  pose_ = sim_->propagate(pose_, u, episode_noise_->sample(pose_, u, rng), scene_.physics.dt);
  Step st;
  st.state = tree_.nearest(pose_);
  if (scene_.goal_index(pose_) >= 0) {
    st.reward = 1.0;
    st.terminal = true;
  }
  return st;
}

Twist SarsaPolicy::act(const Pose& pose) {
  const auto A = static_cast<std::uint32_t>(actions_.size());
  const std::uint32_t s = tree_.nearest(pose);
  // Ties broken by a fixed hash of the state: the policy stays a function of the state.
  const double pick = static_cast<double>((static_cast<std::uint64_t>(s) * 2654435761u) % 1000003u) / 1000003.0;
  return actions_[greedy(q_, s, A, pick)];
}

}  // namespace cmdp
