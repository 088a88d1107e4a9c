#include "cmdp/mdp/contact_sampler.hpp"

#include <mutex>
#include <cmath>
#include <stdexcept>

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

std::int64_t DecimationGrid::key(std::int64_t i, std::int64_t j, std::int64_t k) const {
  return (i & 0x1FFFFF) | ((j & 0x1FFFFF) << 21) | ((k & 0x1FFFFF) << 42);
}

int DecimationGrid::count_within(const Pose& p) const {
  const auto ci = static_cast<std::int64_t>(std::floor(p.x / r_));
  const auto cj = static_cast<std::int64_t>(std::floor(p.y / r_));
  const auto ck = static_cast<std::int64_t>(std::floor(w_ * p.theta / r_));
  int n = 0;
  for (std::int64_t i = ci - 1; i <= ci + 1; ++i)
    for (std::int64_t j = cj - 1; j <= cj + 1; ++j)
      for (std::int64_t k = ck - 1; k <= ck + 1; ++k) {
        const auto it = cells_.find(key(i, j, k));
        if (it == cells_.end()) continue;
        for (const Pose& q : it->second) n += distance(p, q, w_) <= r_ ? 1 : 0;
      }
  return n;
}

void DecimationGrid::insert(const Pose& p) {
  cells_[key(static_cast<std::int64_t>(std::floor(p.x / r_)), static_cast<std::int64_t>(std::floor(p.y / r_)),
             static_cast<std::int64_t>(std::floor(w_ * p.theta / r_)))]
      .push_back(p);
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
    Simulator& sim = sims[worker];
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
  const bool decimating = opt.decimate_neighbours > 0 && opt.decimate_radius > 0;
  DecimationGrid grid(decimating ? opt.decimate_radius : 1.0, scene.angular_weight);
  const Keeper keep = [&](const Pose& p) {
    if (!decimating) return true;
    if (grid.count_within(p) > opt.decimate_neighbours) {
      ++out.decimated;
      return false;
    }
    grid.insert(p);
    return true;
  };
  out.sampled.states = collect_samples(opt.samples, 2000 * opt.samples + 10000, opt.base.threads, accept, progress,
                                       &out.sampled.candidates, keep);
  // Count the kinds of the accepted candidates (those below the last candidate used); decimated
  // ones count as accepted.
  for (const auto& [c, kind] : kinds) {
    if (c >= out.sampled.candidates) continue;
    (kind == 1 ? out.accepted_coerced : out.accepted_probe)++;
  }
  for (const Pose& p : out.sampled.states) out.sampled.goal.push_back(scene.goal_index(p));
  add_goal_states(scene, opt.base, sims, out.sampled);
  return out;
}

}  // namespace cmdp
