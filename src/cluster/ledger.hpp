#pragma once
// The bookkeeping of a distributed job, apart from MPI (tested without it, tests/cluster): what a
// piece of work cost, one job as its items' callbacks (Work), the rank's own share computed with
// its threads, and rank 0's ledger of which items are dealt out and which chunks are complete.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <vector>

#include "cluster/row_codec.hpp"
#include "cmdp/engine/sim_pool.hpp"
#include "cmdp/mdp/row_builder.hpp"
#include "cmdp/progress.hpp"

namespace cmdp::cluster {

struct PieceCost {
  SimStats stats;
  double seconds = 0.0;
  PieceCost& operator+=(const PieceCost& o) {
    stats.calls += o.stats.calls;
    stats.engine_calls += o.stats.engine_calls;
    seconds += o.seconds;
    return *this;
  }
};

// One job dealt out from rank 0's queue: the items [first, end) (a build's states, a batch of
// sampling candidates or of rollouts), item i made by compute(i, worker) on whichever rank is
// dealt it. A worker sends a piece's results to rank 0 (put; get reads them there), then lets
// them go (drop).
struct Work {
  std::size_t first = 0, end = 0;
  std::function<PieceCost(std::size_t item, int worker)> compute;
  std::function<void(cluster::ByteWriter&, std::size_t item)> put;
  std::function<void(cluster::ByteReader&, std::size_t item)> get;
  std::function<void(std::size_t item)> drop;
  // Items in a piece for a worker with `threads` threads when `left` items are not dealt out yet.
  std::function<std::size_t(std::size_t left, std::size_t threads)> grain;
  std::size_t local_grain = 1;  // items rank 0's own threads take at a time
  const std::atomic<bool>* stop = nullptr;
  Progress* progress = nullptr;
};

// Items [begin, end) with the rank's threads; the costs summed in item order, whatever the schedule.
PieceCost compute(std::size_t begin, std::size_t end, int threads, const Work& work);

// Rank 0's view of one job: its chunks (a build's chunks still to simulate; a batch of items is
// one), dealt out in order; done(chunk) runs once the chunk's last piece is in.
class Ledger {
 public:
  Ledger(std::vector<RowChunk> pending, std::function<void(RowChunk&)> done);

  struct Piece {
    std::size_t chunk = 0, begin = 0, end = 0;
    bool empty() const { return begin == end; }
  };

  // Up to n (at least 1) items of one chunk, the next in order (empty when all are dealt out).
  Piece take(std::size_t n);

  // Records a piece as computed (its results are in place already).
  void complete(const Piece& p, const PieceCost& cost);

  // Which chunk holds item i (pieces never straddle chunks).
  std::size_t chunk_of(std::size_t i) const;

  bool all_done() {
    std::lock_guard<std::mutex> lock(mutex_);
    return done_items_ == total_;
  }
  std::size_t left() {
    std::lock_guard<std::mutex> lock(mutex_);
    return total_ - dealt_;
  }
  std::size_t total() const { return total_; }
  const std::vector<RowChunk>& chunks() const { return pending_; }

 private:
  std::vector<RowChunk> pending_;
  std::vector<std::size_t> remaining_;
  std::function<void(RowChunk&)> done_;
  std::size_t cursor_ = 0, next_ = 0, dealt_ = 0, done_items_ = 0, total_ = 0;
  std::mutex mutex_;
};

}  // namespace cmdp::cluster
