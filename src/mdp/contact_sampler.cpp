#include "cmdp/mdp/contact_sampler.hpp"

#include <mutex>
#include <stdexcept>

#include "cmdp/nn/kdtree.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/rng.hpp"

namespace cmdp {
namespace {
constexpr std::uint64_t kWorkspaceStream = 0;
constexpr std::uint64_t kProbeStream = 1;
}  // namespace

ContactTest parse_contact_test(const std::string& name) {
  if (name == "probe") return ContactTest::Probe;
  if (name == "clearance") return ContactTest::Clearance;
  throw std::invalid_argument("contact test must be probe or clearance, got '" + name + "'");
}

const char* to_string(ContactTest t) { return t == ContactTest::Probe ? "probe" : "clearance"; }

std::vector<std::uint32_t> decimate(const std::vector<Pose>& states, double angular_weight, double radius,
                                    int max_neighbours) {
  std::vector<std::uint32_t> kept_index;
  if (max_neighbours <= 0 || radius <= 0) {
    for (std::uint32_t i = 0; i < states.size(); ++i) kept_index.push_back(i);
    return kept_index;
  }
  const KdTree tree(states, angular_weight);
  std::vector<char> kept(states.size(), 0);
  for (std::uint32_t i = 0; i < states.size(); ++i) {
    int neighbours = 0;
    for (const auto& [j, d] : tree.within(states[i], radius))
      if (j < i && kept[j]) ++neighbours;  // only states already kept count
    if (neighbours > max_neighbours) continue;
    kept[i] = 1;
    kept_index.push_back(i);
  }
  return kept_index;
}

ContactSamples sample_contact_likely(const Scene& scene, const ContactSamplerOptions& opt, SimPool& sims,
                                     Progress* progress) {
  const double sigma = make_noise_model(scene)->scale();
  const double scale = 1.0 + opt.depth * sigma;
  const double dt = scene.physics.dt;
  // kind[c]: 1 coerced, 2 probe; written by index so counting is deterministic.
  std::vector<std::pair<std::uint64_t, char>> kinds;
  std::mutex kinds_mutex;
  const Acceptor accept = [&](std::uint64_t c, int worker) -> std::optional<Pose> {
    const Pose p = random_pose(scene.workspace, opt.base.seed, kWorkspaceStream, c);
    Box2DSimulator& sim = sims[worker];
    auto tag = [&](char kind) {
      std::lock_guard<std::mutex> lock(kinds_mutex);
      kinds.emplace_back(c, kind);
    };
    if (!sim.is_valid(p)) {
      const CoerceResult r = sim.coerce(p, opt.base.coerce_iterations);
      if (!r.ok || !scene.workspace.contains(r.pose)) return std::nullopt;
      tag(1);
      return r.pose;
    }
    if (opt.test == ContactTest::Clearance) {
      if (sim.clearance(p) > opt.probe_steps * scale * dt) return std::nullopt;
      tag(2);
      return p;
    }
    CounterRng rng(opt.base.seed, Stream::Sampling, kProbeStream, c);
    for (int j = 0; j < opt.probe_actions; ++j) {
      Twist a{rng.normal(), rng.normal(), rng.normal()};
      const double n = a.norm();
      a = {scale * a.vx / n, scale * a.vy / n, scale * a.omega / n};
      Pose q = p;
      for (int k = 0; k < opt.probe_steps; ++k) {
        q = sim.propagate(q, a, Twist{}, dt);
        if (sim.in_contact(q)) {
          tag(2);
          return p;
        }
      }
    }
    return std::nullopt;
  };

  ContactSamples out;
  std::vector<Pose> raw = collect_samples(opt.samples, 2000 * opt.samples + 10000, opt.base.threads, accept, progress,
                                          &out.sampled.candidates);
  // Count the kinds of the accepted candidates (those below the last candidate used).
  for (const auto& [c, kind] : kinds) {
    if (c >= out.sampled.candidates) continue;
    (kind == 1 ? out.accepted_coerced : out.accepted_probe)++;
  }
  const auto kept = decimate(raw, scene.angular_weight, opt.decimate_radius, opt.decimate_neighbours);
  out.decimated = raw.size() - kept.size();
  for (std::uint32_t i : kept) {
    out.sampled.states.push_back(raw[i]);
    out.sampled.goal.push_back(scene.goal_index(raw[i]));
  }
  add_goal_states(scene, opt.base, sims, out.sampled);
  return out;
}

}  // namespace cmdp
