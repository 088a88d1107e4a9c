#pragma once
// Builds every state's rows in fixed chunks of consecutive states, so that a long transition build
// can be saved as it goes and resumed: completed chunks go to a RowJournal, chunks the journal
// already holds are loaded instead of simulated, and a stop request (SIGINT, SIGTERM) ends the build
// after the chunks in flight. Chunk boundaries do not depend on the thread count, and neither do
// the rows, so a resumed build is identical to an uninterrupted one.
#include <atomic>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <vector>

#include "cmdp/mdp/mdp.hpp"
#include "cmdp/progress.hpp"
#include "cmdp/engine/sim_pool.hpp"

namespace cmdp {

struct RowChunk {
  std::size_t stage = 0;             // 0: the sampled states; k: those added by refinement round k
  std::size_t index = 0;             // chunk number within the stage: its states [first + index * size, ...)
  std::size_t begin = 0, end = 0;    // its states
  std::vector<StateRows> rows;       // end - begin entries
  SimStats stats;                    // simulator calls spent on these states
  double compute_s = 0.0;            // thread-seconds spent on them (summed over the states)
};

// Where completed chunks are kept. load() is called from the thread that runs build_rows, save()
// from worker threads, one call at a time.
class RowJournal {
 public:
  virtual ~RowJournal() = default;
  // Fills `chunk` (index, begin, end set) and returns true if this chunk was saved before.
  virtual bool load(RowChunk& chunk) = 0;
  virtual void save(const RowChunk& chunk) = 0;
};

// Thrown when a stop was requested; every completed chunk has been saved.
class BuildInterrupted : public std::runtime_error {
 public:
  BuildInterrupted(std::size_t saved, std::size_t total, std::size_t stage)
      : std::runtime_error("transition build interrupted"), saved_chunks(saved), total_chunks(total), stage(stage) {}
  std::size_t saved_chunks, total_chunks;  // of this stage
  std::size_t stage;
};

class Cluster;  // cmdp/cluster.hpp

struct RowBuildOptions {
  std::size_t first_state = 0;                 // build the states [first_state, num_states)
  std::size_t stage = 0;                       // names the chunks (see RowChunk)
  std::size_t chunk_states = 256;
  int threads = 1;
  RowJournal* journal = nullptr;               // none: nothing saved, nothing resumed
  const std::atomic<bool>* stop = nullptr;     // checked before each state
  Progress* progress = nullptr;
  Cluster* cluster = nullptr;                  // several processes share the build (see Cluster)
};

struct RowBuildResult {
  std::vector<StateRows> rows;  // one per state built (rows[0] is first_state's)
  SimStats stats;               // calls of all chunks, including those loaded from the journal
  double compute_s = 0.0;       // thread-seconds of all chunks, including loaded ones (earlier sessions)
  std::size_t chunks = 0, loaded_chunks = 0;
};

// What a transition build cost, loaded chunks included: the same however often it was resumed.
struct BuildCost {
  SimStats stats;
  double compute_s = 0.0;  // thread-seconds
};

// fill(s, worker, rows) computes state s's rows with simulator sims[worker], for s in
// [opt.first_state, num_states).
using StateRowFiller = std::function<void(std::size_t state, int worker, StateRows& rows)>;
RowBuildResult build_rows(std::size_t num_states, SimPool& sims, const RowBuildOptions& opt, const StateRowFiller& fill);

// The pieces of build_rows that a Cluster shares: the chunks of [opt.first_state, num_states), and
// loading one from opt.journal into `out`, whose rows[0] is state `first`'s (false if the journal
// does not hold it).
std::vector<RowChunk> row_chunks(std::size_t num_states, const RowBuildOptions& opt);
bool load_saved_chunk(const RowBuildOptions& opt, std::size_t first, RowChunk& chunk, RowBuildResult& out);
// Adds a chunk's calls and thread-seconds to `out`.
void add_cost(RowBuildResult& out, const RowChunk& chunk);

}  // namespace cmdp
