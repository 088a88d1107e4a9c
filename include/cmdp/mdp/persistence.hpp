#pragma once
// Persistence rounds of a robust plan (issue 19; ours). Each Monte Carlo outcome of a robust
// transition draws its own world (engine/world.hpp), so value iteration sees the world drawn afresh
// at every step, while a robot's world stays what it is for a whole execution. A move that jams or
// rocks in place in some worlds then looks like a retry worth making, and in those worlds the policy
// repeats it until the budget ends. Persistence rounds find those moves by measurement: the solved
// policy is rolled out in persistent worlds (one per trial, drawn from the spread), the decisions a
// failed trial keeps repeating at its end are its traps, and each trapped row loses the share of
// the trials deciding it that it trapped (its probabilities scaled by about 1 - traps / uses: the
// mass lost, worth nothing). Then the MDP is solved again and rolled out again.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "cmdp/cluster.hpp"
#include "cmdp/engine/sim_pool.hpp"
#include "cmdp/mdp/mdp.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/policy/composite_executor.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

struct PersistenceOptions {
  int trials = 300;          // rollouts per round
  std::size_t tail = 20;     // a failed trial's last decisions searched for repeats
  std::uint64_t seed = 0;
  std::size_t round = 1;     // keys the rollouts' randomness (Stream::Persistence)
  Cluster* cluster = nullptr;  // spreads the rollouts over its processes (cmdp/cluster.hpp)
};

struct TrappedRow {
  std::uint64_t row = 0;  // global row index in the MDP the rollouts ran
  int uses = 0;           // trials that decided it at least once
  int traps = 0;          // failed trials that decided it twice or more among their last `tail` decisions
};

struct PersistenceRound {
  int failures = 0;                 // of the round's trials
  std::vector<TrappedRow> trapped;  // by row, ascending
  SimStats stats;                   // simulator calls of the rollouts, on every process
};

using ExecutorFactory = std::function<std::unique_ptr<CompositeExecutor>()>;

// Rolls the executors' policy out (trials in worlds drawn from scene.robust) and finds its traps.
PersistenceRound find_traps(const Scene& scene, const NoiseModel& noise, const ExecutorFactory& make_executor,
                            SimPool& sims, const PersistenceOptions& opt);

// Scales each trapped row's probabilities by (uses - traps + 1) / (uses + 1) -- the share of its
// trials it did not trap, kept above 0 for a row seen rarely -- in `mdp` and in `rows`, the
// per-state rows it was assembled from (assemble(mdp, rows, keep = true)).
void scale_trapped_rows(const std::vector<TrappedRow>& trapped, Mdp& mdp, std::vector<StateRows>& rows);

}  // namespace cmdp
