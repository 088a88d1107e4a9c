#include "cmdp/mdp/contact_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "cmdp/noise.hpp"
#include "cmdp/rng.hpp"

namespace cmdp {
namespace {
constexpr std::uint64_t kWorkspaceStream = 0;
constexpr std::uint64_t kProbeStream = 1;
constexpr std::uint64_t kWorldStream = 2;
}  // namespace

ContactTest parse_contact_test(const std::string& name) {
  if (name == "probe") return ContactTest::Probe;
  if (name == "clearance") return ContactTest::Clearance;
  throw std::invalid_argument("contact test must be probe or clearance, got '" + name + "'");
}

const char* to_string(ContactTest t) { return t == ContactTest::Probe ? "probe" : "clearance"; }

DecimationGrid::DecimationGrid(double radius, const StateSpace& space)
    : r_(radius), space_(&space), n_(space.embedding_dim()), bits_(63 / std::max(3, n_)) {}

std::int64_t DecimationGrid::key(const std::int64_t* cell) const {
  const std::int64_t mask = (std::int64_t{1} << bits_) - 1;
  std::int64_t k = 0;
  for (int i = 0; i < n_; ++i) k |= (cell[i] & mask) << (bits_ * i);
  return k;
}

void DecimationGrid::cell_of(const Pose& p, std::int64_t* cell) const {
  double e[kMaxCoords];
  space_->embed(p, e);
  for (int i = 0; i < n_; ++i) cell[i] = static_cast<std::int64_t>(std::floor(e[i] / r_));
}

int DecimationGrid::count_within(const Pose& p) const {
  std::int64_t centre[kMaxCoords], cell[kMaxCoords];
  cell_of(p, centre);
  for (int i = 0; i < n_; ++i) cell[i] = centre[i] - 1;
  int n = 0;
  for (;;) {  // the 3^n cells around the centre, odometer order
    const auto it = cells_.find(key(cell));
    if (it != cells_.end())
      for (const Pose& q : it->second) n += space_->distance(p, q) <= r_ ? 1 : 0;
    int i = n_ - 1;
    while (i >= 0 && cell[i] == centre[i] + 1) {
      cell[i] = centre[i] - 1;
      --i;
    }
    if (i < 0) break;
    ++cell[i];
  }
  return n;
}

void DecimationGrid::insert(const Pose& p) {
  std::int64_t cell[kMaxCoords];
  cell_of(p, cell);
  cells_[key(cell)].push_back(p);
}

ContactSamples sample_contact_likely(const Scene& scene, const ContactSamplerOptions& opt, SimPool& sims,
                                     Progress* progress) {
  const double sigma = make_noise_model(scene)->scale();
  const double scale = 1.0 + opt.depth * sigma;
  const double dt = scene.physics.dt;
  constexpr int kCoerced = 1, kProbe = 2;  // the verdicts' labels
  const Acceptor accept = [&](std::uint64_t c, int worker) -> Verdict {
    const Pose p = random_pose(*scene.space, scene.workspace, opt.base.seed, kWorkspaceStream, c);
    Simulator& sim = sims[worker];
    // A robust plan's contacts are where the fixture may be: each candidate in its own world.
    CounterRng world_rng(opt.base.seed, Stream::Sampling, kWorldStream, c);
    const WorldScope in(sim, draw_world(scene, scene.robust, world_rng));
    if (!sim.is_valid(p)) {
      const CoerceResult r = sim.coerce(p, opt.base.coerce_iterations);
      if (!r.ok || !scene.workspace.contains(r.pose)) return std::nullopt;
      return Verdict(r.pose, kCoerced);
    }
    if (opt.test == ContactTest::Clearance) {
      if (sim.clearance(p) > opt.probe_steps * scale * dt) return std::nullopt;
      return Verdict(p, kProbe);
    }
    CounterRng rng(opt.base.seed, Stream::Sampling, kProbeStream, c);
    for (int j = 0; j < opt.probe_actions; ++j) {
      const Twist a = random_direction(*scene.space, rng, scale);
      Pose q = p;
      for (int k = 0; k < opt.probe_steps; ++k) {
        q = sim.propagate(q, a, Twist{}, dt);
        if (sim.in_contact(q)) return Verdict(p, kProbe);
      }
    }
    return std::nullopt;
  };

  ContactSamples out;
  const bool decimating = opt.decimate_neighbours > 0 && opt.decimate_radius > 0;
  DecimationGrid grid(decimating ? opt.decimate_radius : 1.0, *scene.space);
  const Keeper keep = [&](const Pose& p) {
    if (!decimating) return true;
    if (grid.count_within(p) > opt.decimate_neighbours) {
      ++out.decimated;
      return false;
    }
    grid.insert(p);
    return true;
  };
  std::vector<std::uint64_t> kinds(3, 0);  // decimated candidates count as accepted
  out.sampled.states = collect_samples(opt.samples, 2000 * opt.samples + 10000, opt.base.threads, accept, progress,
                                       &out.sampled.candidates, keep, opt.base.cluster, &kinds);
  out.accepted_coerced = kinds[kCoerced];
  out.accepted_probe = kinds[kProbe];
  for (const Pose& p : out.sampled.states) out.sampled.goal.push_back(scene.goal_index(p));
  add_goal_states(scene, opt.base, sims, out.sampled, progress);
  return out;
}

}  // namespace cmdp
