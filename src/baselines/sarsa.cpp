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
  std::vector<char> episode_success;
  while (res.steps < opt.budget) {
    CounterRng rng(opt.seed, Stream::Learning, res.episodes);
    std::uint32_t s = env.reset(res.episodes);
    std::uint32_t a = epsilon_greedy(res.q, s, A, opt.epsilon, rng);
    bool success = false;
    for (int t = 0; t < opt.max_episode_steps && res.steps < opt.budget; ++t) {
      const Environment::Step st = env.step(a);
      ++res.steps;
      double& qsa = res.q[static_cast<std::size_t>(s) * A + a];
      if (st.terminal) {
        qsa += opt.alpha * (st.reward - qsa);
        success = st.reward > 0;
        break;
      }
      const std::uint32_t a2 = epsilon_greedy(res.q, st.state, A, opt.epsilon, rng);
      qsa += opt.alpha * (st.reward + opt.gamma * res.q[static_cast<std::size_t>(st.state) * A + a2] - qsa);
      s = st.state;
      a = a2;
    }
    ++res.episodes;
    res.successes += success ? 1 : 0;
    episode_success.push_back(success ? 1 : 0);
  }
  const int points = std::max(1, opt.curve_points);
  for (int p = 0; p < points; ++p) {
    const std::size_t b = episode_success.size() * p / points, e = episode_success.size() * (p + 1) / points;
    double k = 0;
    for (std::size_t i = b; i < e; ++i) k += episode_success[i];
    res.curve.push_back(e > b ? k / (e - b) : 0.0);
  }
  return res;
}

SceneEnvironment::SceneEnvironment(const Scene& scene, const Engine& engine, const std::vector<Pose>& states,
                                   const KdTree& tree, const std::vector<Twist>& actions, std::uint64_t seed)
    : scene_(scene), states_(states), tree_(tree), actions_(actions), seed_(seed), sim_(engine.make_simulator()),
      noise_(make_noise_model(scene)) {}

std::uint32_t SceneEnvironment::reset(std::uint64_t episode) {
  episode_ = episode;
  t_ = 0;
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
  pose_ = sim_->propagate(pose_, u, noise_->sample(pose_, u, rng), scene_.physics.dt);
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
