#pragma once
// State sampling (paper II-C): uniform rejection sampling of valid poses, invalid ones coerced into
// valid space by the engine, plus explicit goal states. The batch machinery is shared with the
// composite MDP's contact-likely sampler.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "cmdp/plan_options.hpp"
#include "cmdp/cluster.hpp"
#include "cmdp/pose.hpp"
#include "cmdp/progress.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/engine/sim_pool.hpp"

namespace cmdp {

struct SampledStates {
  std::vector<Pose> states;         // one contiguous array
  std::vector<std::int32_t> goal;   // goal region per state, -1 for none
  std::uint64_t candidates = 0;     // random poses drawn
};

struct SamplerOptions {
  std::size_t samples = kFullSamples;  // states besides the explicit goal states
  std::size_t goal_samples = PlanOptions{}.goal_samples;  // explicit states per goal region
  int coerce_iterations = 5;
  std::uint64_t seed = 0;
  int threads = 1;
  Cluster* cluster = nullptr;        // spreads each batch of candidates over its processes
};

// A candidate's verdict: accepted (with a label for the caller's counts, such as how it was
// accepted) or not.
struct Verdict {
  Verdict(std::nullopt_t) {}
  Verdict(const Pose& p, int l = 0) : pose(p), label(l) {}
  std::optional<Pose> pose;
  int label = 0;
};

// Candidate c (0, 1, 2, ...) -> its verdict; called in parallel, one worker per thread.
using Acceptor = std::function<Verdict(std::uint64_t candidate, int worker)>;

// Sequential filter over accepted candidates, in candidate order (e.g. decimation as we go).
using Keeper = std::function<bool(const Pose&)>;

// The first `count` accepted (and kept) candidates in candidate order: the same for any thread
// count, and any number of processes in `cluster` (each batch of candidates is spread over them).
// label_counts[l]: candidates with label l accepted before the last one used, kept or not. Throws
// InputError if fewer than `count` are found in `max_candidates` (or, with allow_fewer, returns
// those found).
std::vector<Pose> collect_samples(std::size_t count, std::uint64_t max_candidates, int threads, const Acceptor& accept,
                                  Progress* progress, std::uint64_t* candidates_used, const Keeper& keep = nullptr,
                                  Cluster* cluster = nullptr, std::vector<std::uint64_t>* label_counts = nullptr,
                                  bool allow_fewer = false);

// A uniform pose in a region, from candidate c of `stream_id` (independent per id).
Pose random_pose(const StateSpace& space, const Region& r, std::uint64_t seed, std::uint64_t stream_id,
                 std::uint64_t c);

// Adds `goal_samples` valid states inside every goal region, tagged with the region (ticking
// `progress` once per state). Drawn uniformly over the region and settled by zero-command steps;
// where the region leaves the body little room (a tight hole: few of its poses are valid), drawn
// about its centre and then about the valid states found. An InputError naming the region when
// none is found.
void add_goal_states(const Scene& scene, const SamplerOptions& opt, SimPool& sims, SampledStates& out,
                     Progress* progress = nullptr);

// The full MDP's states: uniform over the workspace, coerced when invalid, plus goal states.
SampledStates sample_uniform(const Scene& scene, const SamplerOptions& opt, SimPool& sims, Progress* progress);

}  // namespace cmdp
