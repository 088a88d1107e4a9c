#include "cmdp/mdp/sampler.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>

#include "cmdp/error.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/rng.hpp"

namespace cmdp {
namespace {
constexpr std::uint64_t kWorkspaceStream = 0;
constexpr std::uint64_t kGoalStreamBase = 1000;  // + goal region index
// The later phases of a tight goal region's states (add_goal_states), + goal region index.
constexpr std::uint64_t kGoalCoreStreamBase = std::uint64_t{1} << 32, kGoalNearStreamBase = std::uint64_t{1} << 33;
}  // namespace

Pose random_pose(const StateSpace& space, const Region& r, std::uint64_t seed, std::uint64_t stream_id,
                 std::uint64_t c) {
  CounterRng rng(seed, Stream::Sampling, stream_id, c);
  return space.sample(r, rng);
}

namespace {
// One batch's verdicts, computed here or spread over the cluster's processes.
void judge(std::uint64_t begin, std::uint64_t n, int threads, const Acceptor& accept, Cluster* cluster,
           std::vector<Verdict>& out) {
  out.assign(n, std::nullopt);
  if (!cluster || cluster->size() < 2) {
    parallel_for(n, threads, [&](std::size_t i, int worker) { out[i] = accept(begin + i, worker); });
    return;
  }
  const auto found = share_items(cluster, n, threads, [&](std::size_t i, int worker, std::vector<double>& v) {
    const Verdict verdict = accept(begin + i, worker);
    if (!verdict.pose) return;
    v.push_back(verdict.label);
    for (int k = 0; k < kMaxCoords; ++k) v.push_back((*verdict.pose)[k]);
  });
  for (std::size_t i = 0; i < n; ++i) {
    if (found[i].empty()) continue;
    Pose p;
    for (int k = 0; k < kMaxCoords; ++k) p[k] = found[i][1 + static_cast<std::size_t>(k)];
    out[i] = Verdict(p, static_cast<int>(found[i][0]));
  }
}
}  // namespace

std::vector<Pose> collect_samples(std::size_t count, std::uint64_t max_candidates, int threads, const Acceptor& accept,
                                  Progress* progress, std::uint64_t* candidates_used, const Keeper& keep,
                                  Cluster* cluster, std::vector<std::uint64_t>* label_counts, bool allow_fewer) {
  std::vector<Pose> out;
  out.reserve(count);
  const std::uint64_t batch = std::max<std::uint64_t>(1024, count / 4);
  std::uint64_t begin = 0;
  std::vector<Verdict> results;
  while (out.size() < count) {
    if (begin >= max_candidates) {
      if (allow_fewer) {
        if (candidates_used) *candidates_used = begin;
        return out;
      }
      throw InputError("sampling", 0,
                       "only " + std::to_string(out.size()) + " of " + std::to_string(count) +
                           " states could be sampled in " + std::to_string(begin) +
                           " candidates; ask for fewer samples (or, for the composite MDP, a smaller decimation "
                           "radius or k, or a larger depth)");
    }
    const std::uint64_t n = std::min(batch, max_candidates - begin);
    judge(begin, n, threads, accept, cluster, results);
    for (std::uint64_t i = 0; i < n && out.size() < count; ++i) {
      if (!results[i].pose) continue;
      if (label_counts) {
        const auto l = static_cast<std::size_t>(std::max(0, results[i].label));
        if (label_counts->size() <= l) label_counts->resize(l + 1, 0);
        ++(*label_counts)[l];
      }
      if (keep && !keep(*results[i].pose)) continue;
      out.push_back(*results[i].pose);
      if (progress) progress->tick();
      if (out.size() == count && candidates_used) *candidates_used = begin + i + 1;
    }
    begin += n;
  }
  if (count == 0 && candidates_used) *candidates_used = 0;
  return out;
}

namespace {

// `r` shrunk about its centre to `fraction` of its width on every axis.
Region shrunk(const Region& r, double fraction) {
  Region out = r;
  for (int i = 0; i < r.dim; ++i) {
    const double half = 0.5 * fraction * r.axis[i].width();
    out.axis[i] = {r.axis[i].mid() - half, r.axis[i].mid() + half};
  }
  return out;
}

}  // namespace

void add_goal_states(const Scene& scene, const SamplerOptions& opt, SimPool& sims, SampledStates& out,
                     Progress* progress) {
  const std::size_t n = opt.goal_samples;
  for (std::size_t g = 0; g < scene.goals.size() && n > 0; ++g) {
    const Region& region = scene.goals[g];
    const auto at = scene.goal_lines.find(region.name);
    const int line = at == scene.goal_lines.end() ? 0 : at->second;
    const auto settled = [&](const Pose& p, int worker) -> Verdict {
      const CoerceResult r = sims[worker].coerce(p, opt.coerce_iterations);
      if (r.ok && region.contains(r.pose)) return r.pose;
      return std::nullopt;
    };
    std::uint64_t tried = 0, used = 0;
    // Up to `count` states from `draw(c)` (candidate c of this region's phase), settled.
    const auto collect = [&](std::size_t count, std::uint64_t max_candidates, const std::function<Pose(std::uint64_t)>& draw) {
      auto states = collect_samples(
          count, max_candidates, opt.threads, [&](std::uint64_t c, int w) { return settled(draw(c), w); }, progress, &used,
          nullptr, opt.cluster, nullptr, true);
      tried += used;
      return states;
    };
    // 1. Uniform over the region: enough where it leaves room (the built-in scenes need at most 1245
    //    candidates for 50 states, peg_in_hole_3d); a sliver of valid poses moves on to 3 sooner.
    std::vector<Pose> found = collect(n, 50 * n + 1000, [&](std::uint64_t c) {
      return random_pose(*scene.space, region, opt.seed, kGoalStreamBase + g, c);
    });
    // 2. About its centre, where a hole's valid poses are (x, y and the tilts near the axis).
    if (found.empty()) {
      const Region core = shrunk(region, 0.1);
      found = collect(n, 50 * n + 1000, [&](std::uint64_t c) {
        return random_pose(*scene.space, core, opt.seed, kGoalCoreStreamBase + g, c);
      });
    }
    if (found.empty())
      throw InputError(scene.source, line,
                       "goal region '" + region.name + "': none of " + std::to_string(tried) +
                           " poses drawn in it (uniformly, then about its centre) is valid inside it once settled; "
                           "it leaves the body no room: widen it (its angles too) or check the fixture's clearance");
    // 3. About the valid states found: a sliver of the region (a tight clearance) fills up.
    if (found.size() < n) {
      const std::size_t seeds = found.size();
      const std::vector<Pose> more = collect(n - seeds, 1000 * n + 10000, [&](std::uint64_t c) {
        CounterRng rng(opt.seed, Stream::Sampling, kGoalNearStreamBase + g, c);
        Pose p = found[c % seeds];
        for (int i = 0; i < region.dim; ++i) p[i] += 0.05 * region.axis[i].width() * (2.0 * rng.uniform() - 1.0);
        return p;
      });
      found.insert(found.end(), more.begin(), more.end());
      if (found.size() < n)
        throw InputError(scene.source, line,
                         "goal region '" + region.name + "': only " + std::to_string(found.size()) + " of " +
                             std::to_string(n) + " goal states found in " + std::to_string(tried) +
                             " poses; widen the region or ask for fewer (--goal-samples)");
    }
    for (const Pose& p : found) {
      out.states.push_back(p);
      out.goal.push_back(static_cast<std::int32_t>(g));
    }
  }
}

SampledStates sample_uniform(const Scene& scene, const SamplerOptions& opt, SimPool& sims, Progress* progress) {
  SampledStates out;
  const Acceptor accept = [&](std::uint64_t c, int worker) -> Verdict {
    const Pose p = random_pose(*scene.space, scene.workspace, opt.seed, kWorkspaceStream, c);
    Simulator& sim = sims[worker];
    if (sim.is_valid(p)) return p;
    const CoerceResult r = sim.coerce(p, opt.coerce_iterations);
    if (r.ok && scene.workspace.contains(r.pose)) return r.pose;  // now in contact: the samples that matter
    return std::nullopt;
  };
  out.states = collect_samples(opt.samples, 1000 * opt.samples + 10000, opt.threads, accept, progress, &out.candidates,
                               nullptr, opt.cluster);
  out.goal.resize(out.states.size());
  for (std::size_t i = 0; i < out.states.size(); ++i) out.goal[i] = scene.goal_index(out.states[i]);
  add_goal_states(scene, opt, sims, out, progress);
  return out;
}

}  // namespace cmdp
