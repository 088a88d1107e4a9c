#include "cmdp/cluster/mpi_cluster.hpp"

#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "cluster/row_codec.hpp"
#include "cmdp/interrupt.hpp"
#include "cmdp/parallel.hpp"

namespace cmdp {
namespace {

// Messages. A worker asks for items (states, candidates, rollouts; kAsk: its thread count); rank 0
// answers each ask with a piece (kPiece: begin, end; begin == end when none is left). The worker
// asks for its next piece before it computes the one it holds, so that the answer comes while it
// works, and sends the results of each piece (kResult) without waiting for rank 0 to take them.
// Once every item is in, rank 0 tells each worker the size of the broadcast that follows (kDone). A
// worker that was asked to stop says so (kStopped).
constexpr int kAsk = 1, kPiece = 2, kDone = 3, kStopped = 4, kResult = 5;
constexpr std::size_t kWorkerGrain = 8;  // states per piece per thread of the asking rank, at most
constexpr std::size_t kPiecesPerRank = 4;  // and small enough that a build makes this many per rank
constexpr std::size_t kLocalGrain = 2;   // states rank 0's own threads take at a time
constexpr std::size_t kBcastBlock = std::size_t{1} << 30;  // MPI counts are ints

bool env_set(const char* name) { return std::getenv(name) != nullptr; }

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

// Polls instead of blocking in MPI (whose waits spin on a core that a worker thread needs): a
// message that comes at once is seen at once, a long wait costs a wake-up every half millisecond.
class Backoff {
 public:
  explicit Backoff(int max_us = 500) : max_us_(max_us) {}
  void wait() {
    std::this_thread::sleep_for(std::chrono::microseconds(us_));
    us_ = std::min(us_ * 2, max_us_);
  }
  void reset() { us_ = 20; }

 private:
  int us_ = 20, max_us_;
};

// A stop request (SIGINT, SIGTERM: the launcher's way of ending a job whose rank died) seen while
// waiting for another rank; the caller says what was saved.
struct Stopped {};

// Waits for a nonblocking operation without blocking inside MPI: a peer that died mid-transfer
// would hold a blocking call for ever, and the launcher kills a stuck rank a second after its
// SIGTERM, before it could say what is saved.
void complete(MPI_Request& request) {
  Backoff backoff(50);  // tight: collectives progress only while tested
  for (;;) {
    int done = 0;
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    if (stop_requested().load()) throw Stopped{};
    backoff.wait();
  }
}

// Waits for a message with `tag` from `source`.
MPI_Status await(int source, int tag) {
  Backoff backoff;
  for (;;) {
    int flag = 0;
    MPI_Status status;
    check(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
    if (flag) return status;
    if (stop_requested().load()) throw Stopped{};
    backoff.wait();
  }
}

std::vector<char> receive(const MPI_Status& status) {
  int n = 0;
  check(MPI_Get_count(&status, MPI_BYTE, &n), "MPI_Get_count");
  std::vector<char> bytes(static_cast<std::size_t>(n));
  MPI_Request request;
  check(MPI_Irecv(bytes.data(), n, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, &request), "MPI_Irecv");
  complete(request);
  return bytes;
}

void send(const std::vector<char>& bytes, int dest, int tag) {
  MPI_Request request;
  check(MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD, &request),
        "MPI_Isend");
  complete(request);
}

void broadcast(std::vector<char>& bytes) {
  for (std::size_t off = 0; off < bytes.size(); off += kBcastBlock) {
    MPI_Request request;
    check(MPI_Ibcast(bytes.data() + off, static_cast<int>(std::min(kBcastBlock, bytes.size() - off)), MPI_BYTE, 0,
                     MPI_COMM_WORLD, &request),
          "MPI_Ibcast");
    complete(request);
  }
}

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

// State s's rows with simulator `worker`, and what they cost it.
PieceCost fill_one(const StateRowFiller& fill, SimPool& sims, std::size_t s, int worker, StateRows& rows) {
  const SimStats before = sims[worker].stats();
  const auto t0 = std::chrono::steady_clock::now();
  fill(s, worker, rows);
  PieceCost c;
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  c.stats.calls = sims[worker].stats().calls - before.calls;
  c.stats.engine_calls = sims[worker].stats().engine_calls - before.engine_calls;
  return c;
}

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

// Items [begin, end) with the rank's threads.
PieceCost compute(std::size_t begin, std::size_t end, int threads, const Work& work) {
  std::vector<PieceCost> per(end - begin);
  parallel_for(
      end - begin, threads,
      [&](std::size_t i, int worker) {
        if (work.stop && work.stop->load()) return;
        per[i] = work.compute(begin + i, worker);
      },
      1);
  PieceCost total;
  for (const PieceCost& c : per) total += c;  // in item order, whatever the schedule
  return total;
}

// Rank 0's view of one job: its chunks (a build's chunks still to simulate; a batch of items is
// one), dealt out in order; done(chunk) runs once the chunk's last piece is in.
class Ledger {
 public:
  Ledger(std::vector<RowChunk> pending, std::function<void(RowChunk&)> done)
      : pending_(std::move(pending)), remaining_(pending_.size()), done_(std::move(done)) {
    for (std::size_t k = 0; k < pending_.size(); ++k) {
      remaining_[k] = pending_[k].end - pending_[k].begin;
      total_ += remaining_[k];
    }
    if (!pending_.empty()) next_ = pending_[0].begin;
  }

  struct Piece {
    std::size_t chunk = 0, begin = 0, end = 0;
    bool empty() const { return begin == end; }
  };

  // Up to n (at least 1) items of one chunk, the next in order (empty when all are dealt out).
  Piece take(std::size_t n) {
    std::lock_guard<std::mutex> lock(mutex_);
    while (cursor_ < pending_.size() && next_ == pending_[cursor_].end)
      if (++cursor_ < pending_.size()) next_ = pending_[cursor_].begin;
    if (cursor_ == pending_.size()) return {};
    Piece p{cursor_, next_, std::min(next_ + std::max<std::size_t>(1, n), pending_[cursor_].end)};
    next_ = p.end;
    dealt_ += p.end - p.begin;
    return p;
  }

  // Records a piece as computed (its results are in place already).
  void complete(const Piece& p, const PieceCost& cost) {
    std::lock_guard<std::mutex> lock(mutex_);
    RowChunk& chunk = pending_[p.chunk];
    chunk.stats.calls += cost.stats.calls;
    chunk.stats.engine_calls += cost.stats.engine_calls;
    chunk.compute_s += cost.seconds;
    remaining_[p.chunk] -= p.end - p.begin;
    done_items_ += p.end - p.begin;
    if (remaining_[p.chunk] == 0 && done_) done_(chunk);
  }

  // Which chunk holds item i (pieces never straddle chunks).
  std::size_t chunk_of(std::size_t i) const {
    const auto it = std::upper_bound(pending_.begin(), pending_.end(), i,
                                     [](std::size_t v, const RowChunk& c) { return v < c.begin; });
    return static_cast<std::size_t>(it - pending_.begin()) - 1;
  }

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

// What rank 0 received from the other ranks.
struct Traffic {
  std::uint64_t pieces = 0, bytes = 0;
};

// Rank 0: computes the ledger's items with its threads while its main thread deals pieces to
// the other ranks and takes in their results, until every item is in; then tells every worker
// that none is left. Throws Stopped on a stop request or when a worker stopped.
void lead_deal(int ranks, Ledger& ledger, const Work& work, int threads, Traffic& traffic) {
  std::atomic<bool> halt{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      try {
        for (;;) {
          const Ledger::Piece p = ledger.take(work.local_grain);
          if (p.empty()) return;
          PieceCost cost;
          for (std::size_t i = p.begin; i < p.end; ++i) {
            if (halt.load() || (work.stop && work.stop->load())) return;
            cost += work.compute(i, t);
            if (work.progress) work.progress->tick();
          }
          ledger.complete(p, cost);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        halt.store(true);
      }
    });
  }
  const auto join = [&] {
    halt.store(true);  // no-op unless stopping
    for (std::thread& th : pool) th.join();
    pool.clear();
  };

  std::vector<bool> released(static_cast<std::size_t>(ranks), false);  // told that no piece is left
  bool stopped = false;
  const auto answer = [&](int worker, std::size_t grain) {
    const Ledger::Piece p = ledger.take(grain);
    cluster::ByteWriter w;
    w.put<std::uint64_t>(p.begin);
    w.put<std::uint64_t>(p.end);
    send(w.bytes, worker, kPiece);
    if (p.empty()) released[static_cast<std::size_t>(worker)] = true;
  };
  const auto handle = [&](const MPI_Status& status) {
    const std::vector<char> bytes = receive(status);
    if (status.MPI_TAG == kStopped) {
      stopped = true;
      return;
    }
    cluster::ByteReader r(bytes.data(), bytes.size());
    if (status.MPI_TAG == kAsk) {
      const std::size_t asker = std::max<std::uint32_t>(1, r.get<std::uint32_t>());
      answer(status.MPI_SOURCE, work.grain(ledger.left(), asker));
      return;
    }
    if (status.MPI_TAG == kResult) {  // a piece's results
      Ledger::Piece p;
      p.begin = r.get<std::uint64_t>();
      p.end = r.get<std::uint64_t>();
      PieceCost cost;
      cost.stats.calls = r.get<std::uint64_t>();
      cost.stats.engine_calls = r.get<std::uint64_t>();
      cost.seconds = r.get<double>();
      if (p.begin < work.first || p.end > work.end || p.begin >= p.end)
        throw std::runtime_error("cluster message: a piece out of range");
      for (std::size_t i = p.begin; i < p.end; ++i) work.get(r, i);
      if (!r.done()) throw std::runtime_error("cluster message: longer than its contents");
      ++traffic.pieces;
      traffic.bytes += bytes.size();
      p.chunk = ledger.chunk_of(p.begin);
      ledger.complete(p, cost);
      if (work.progress) work.progress->tick(p.end - p.begin);
      return;
    }
    throw std::runtime_error("cluster message: an unknown tag");
  };
  Backoff backoff;
  try {
    while (!ledger.all_done() && !stopped && !halt.load() && !(work.stop && work.stop->load())) {
      int flag = 0;
      MPI_Status status;
      check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
      if (!flag) {
        backoff.wait();
        continue;
      }
      backoff.reset();
      handle(status);
    }
  } catch (...) {
    join();
    throw;
  }
  join();
  if (error) std::rethrow_exception(error);
  if (stopped || (work.stop && work.stop->load())) throw Stopped{};
  // Every worker hears that nothing is left (some may not have asked yet).
  for (int w = 1; w < ranks; ++w) {
    while (!released[static_cast<std::size_t>(w)]) {
      handle(await(w, MPI_ANY_TAG));
      if (stopped) throw Stopped{};
    }
  }
}

// A worker: asks rank 0 for pieces, computes each and sends its results, until none is left. It
// asks for the next piece before it computes the one it holds, so that the answer comes while it
// works, and sends without waiting for rank 0 to take them.
void follow_deal(const Work& work, int threads) {
  cluster::ByteWriter ask;
  ask.put<std::uint32_t>(static_cast<std::uint32_t>(threads));
  cluster::ByteWriter result;  // the piece last sent, kept until rank 0 has taken it
  MPI_Request sending = MPI_REQUEST_NULL;
  send(ask.bytes, 0, kAsk);
  for (;;) {
    if (work.stop && work.stop->load()) throw Stopped{};
    const std::vector<char> bytes = receive(await(0, kPiece));
    cluster::ByteReader r(bytes.data(), bytes.size());
    const auto begin = r.get<std::uint64_t>(), end = r.get<std::uint64_t>();
    if (begin == end) break;  // that answered the last ask: none is outstanding
    if (begin < work.first || end > work.end || begin > end)
      throw std::runtime_error("cluster message: a piece out of range");
    send(ask.bytes, 0, kAsk);
    const PieceCost cost = compute(begin, end, threads, work);
    if (work.stop && work.stop->load()) throw Stopped{};
    complete(sending);
    result = {};
    result.put<std::uint64_t>(begin);
    result.put<std::uint64_t>(end);
    result.put<std::uint64_t>(cost.stats.calls);
    result.put<std::uint64_t>(cost.stats.engine_calls);
    result.put<double>(cost.seconds);
    for (std::size_t i = begin; i < end; ++i) {
      work.put(result, i);
      if (work.drop) work.drop(i);
    }
    check(MPI_Isend(result.bytes.data(), static_cast<int>(result.bytes.size()), MPI_BYTE, 0, kResult, MPI_COMM_WORLD,
                    &sending),
          "MPI_Isend");
  }
  complete(sending);
}

// Rank 0's bytes to every rank: their size first (kDone, which also ends a worker's wait for
// pieces), then the bytes.
void publish(std::vector<char>& bytes, int ranks) {
  cluster::ByteWriter size;
  size.put<std::uint64_t>(bytes.size());
  for (int w = 1; w < ranks; ++w) send(size.bytes, w, kDone);
  broadcast(bytes);
}

std::vector<char> published() {
  const std::vector<char> size_bytes = receive(await(0, kDone));
  cluster::ByteReader size(size_bytes.data(), size_bytes.size());
  std::vector<char> all(static_cast<std::size_t>(size.get<std::uint64_t>()));
  broadcast(all);
  return all;
}

// A transition build's states as a Work: state s's rows go into rows[s - first].
Work row_work(std::size_t first, std::size_t S, SimPool& sims, const RowBuildOptions& opt, const StateRowFiller& fill,
              std::vector<StateRows>& rows) {
  Work w;
  w.first = first;
  w.end = S;
  w.compute = [&, first](std::size_t s, int worker) { return fill_one(fill, sims, s, worker, rows[s - first]); };
  w.put = [&, first](cluster::ByteWriter& b, std::size_t s) { cluster::put_rows(b, rows[s - first], cluster::Raw::kWith); };
  w.get = [&, first](cluster::ByteReader& r, std::size_t s) { cluster::get_rows(r, rows[s - first], cluster::Raw::kWith); };
  w.drop = [&, first](std::size_t s) { rows[s - first] = {}; };
  w.local_grain = kLocalGrain;
  w.stop = opt.stop;
  w.progress = opt.progress;
  return w;
}

}  // namespace

std::unique_ptr<MpiCluster> MpiCluster::join(int* argc, char*** argv) {
  if (!env_set("OMPI_COMM_WORLD_SIZE") && !env_set("PMIX_RANK") && !env_set("PMI_RANK")) return nullptr;
  int provided = 0;
  check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("MPI: this MPI library cannot be used beside threads (MPI_THREAD_FUNNELED)");
  }
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int local = 1;
  if (const char* v = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE")) local = std::max(1, std::atoi(v));
  return std::unique_ptr<MpiCluster>(new MpiCluster(rank, size, local));
}

MpiCluster::~MpiCluster() {
  if (!finished_) finish(0);
}

int MpiCluster::finish(int rc) {
  if (finished_) return rc;
  finished_ = true;
  std::fflush(stdout);
  std::fflush(stderr);
  if (rc == 0 || size_ == 1) {
    MPI_Finalize();
    return rc;
  }
  if (rank_ != 0 && rc == 130) {
    // Interrupted: rank 0 heard of it (kStopped) and ends the job once it has said what is saved;
    // leaving first would make the launcher kill rank 0 before it does.
    std::this_thread::sleep_for(std::chrono::seconds(10));
    std::_Exit(rc);
  }
  // Bad input fails every rank alike: if all of them get here soon, they end together and quietly.
  // Otherwise some rank is still at work (waiting for this one, say): end the job.
  MPI_Request request;
  if (rc == 2 && MPI_Ibarrier(MPI_COMM_WORLD, &request) == MPI_SUCCESS) {
    Backoff backoff;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    int done = 0;
    while (!done && std::chrono::steady_clock::now() < deadline) {
      MPI_Test(&request, &done, MPI_STATUS_IGNORE);
      if (!done) backoff.wait();
    }
    if (done) {
      MPI_Finalize();
      return rc;
    }
  }
  MPI_Abort(MPI_COMM_WORLD, rc);
  return rc;
}

// Every rank's bytes to every rank: all[offsets[r], offsets[r] + sizes[r]) is rank r's.
struct MpiCluster::Gathered {
  std::vector<char> all;
  std::vector<int> sizes, offsets;
};

MpiCluster::Gathered MpiCluster::gather_all(const std::vector<char>& mine) {
  if (mine.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("MPI: a rank's share exceeds 2 GiB");
  const int bytes = static_cast<int>(mine.size());
  Gathered g;
  g.sizes.resize(static_cast<std::size_t>(size_));
  g.offsets.resize(static_cast<std::size_t>(size_));
  MPI_Request request;
  check(MPI_Iallgather(&bytes, 1, MPI_INT, g.sizes.data(), 1, MPI_INT, MPI_COMM_WORLD, &request), "MPI_Iallgather");
  complete(request);
  std::size_t total = 0;
  for (int r = 0; r < size_; ++r) {
    g.offsets[static_cast<std::size_t>(r)] = static_cast<int>(total);
    total += static_cast<std::size_t>(g.sizes[static_cast<std::size_t>(r)]);
    if (total > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw std::runtime_error("MPI: the ranks' shares exceed 2 GiB");
  }
  gathered_bytes_ += total;
  g.all.resize(total);
  check(MPI_Iallgatherv(mine.data(), bytes, MPI_BYTE, g.all.data(), g.sizes.data(), g.offsets.data(), MPI_BYTE,
                        MPI_COMM_WORLD, &request),
        "MPI_Iallgatherv");
  complete(request);
  return g;
}

std::vector<std::vector<double>> MpiCluster::share_items(std::size_t n, int threads, const ItemFn& fn) {
  try {
    return deal_items(n, std::max(1, threads), fn);
  } catch (const Stopped&) {
    interrupted();
  }
}

void MpiCluster::share_rows(std::vector<StateRows>& rows, std::size_t n, int threads, const RowsFn& fn) {
  try {
    gather_rows(rows, n, threads, fn);
  } catch (const Stopped&) {
    interrupted();
  }
}

std::vector<std::vector<double>> MpiCluster::deal_items(std::size_t n, int threads, const ItemFn& fn) {
  std::vector<std::vector<double>> out(n);
  Work work;
  work.end = n;
  work.compute = [&](std::size_t i, int worker) {
    fn(i, worker, out[i]);
    return PieceCost{};  // the items count their own calls
  };
  work.put = [&](cluster::ByteWriter& w, std::size_t i) { w.put_array(out[i]); };
  work.get = [&](cluster::ByteReader& r, std::size_t i) { r.get_array(out[i]); };
  work.drop = [&](std::size_t i) { out[i] = {}; };
  // Guided: pieces shrink as the queue empties, so that items of unequal cost (rollouts) end together.
  const std::size_t K = static_cast<std::size_t>(size_);
  work.grain = [K](std::size_t left, std::size_t asker) { return std::max(asker, left / (4 * K)); };
  std::vector<char> all;
  if (rank_ == 0) {
    std::vector<RowChunk> batch;
    if (n > 0) batch.push_back(RowChunk{0, 0, 0, n, {}, {}, 0.0});
    Ledger ledger(std::move(batch), nullptr);
    Traffic traffic;
    lead_deal(size_, ledger, work, threads, traffic);
    gathered_bytes_ += traffic.bytes;
    cluster::ByteWriter w;
    for (const std::vector<double>& v : out) w.put_array(v);
    all = std::move(w.bytes);
    publish(all, size_);
    gathered_bytes_ += all.size();
    return out;
  }
  follow_deal(work, threads);
  all = published();
  cluster::ByteReader r(all.data(), all.size());
  for (std::vector<double>& v : out) r.get_array(v);
  if (!r.done()) throw std::runtime_error("cluster message: longer than its contents");
  return out;
}

void MpiCluster::gather_rows(std::vector<StateRows>& rows, std::size_t n, int threads, const RowsFn& fn) {
  const std::size_t K = static_cast<std::size_t>(size_), me = static_cast<std::size_t>(rank_);
  std::vector<std::size_t> mine;
  for (std::size_t i = me; i < n; i += K) mine.push_back(i);
  parallel_for(mine.size(), std::max(1, threads), [&](std::size_t k, int worker) { fn(mine[k], worker, rows[mine[k]]); }, 16);
  cluster::ByteWriter w;
  for (std::size_t i : mine) cluster::put_rows(w, rows[i], cluster::Raw::kWithout);  // the owner keeps them
  const Gathered g = gather_all(w.bytes);
  for (std::size_t r = 0; r < K; ++r) {
    if (r == me) continue;
    cluster::ByteReader reader(g.all.data() + g.offsets[r], static_cast<std::size_t>(g.sizes[r]));
    for (std::size_t i = r; i < n; i += K) cluster::get_rows(reader, rows[i], cluster::Raw::kWithout);
    if (!reader.done()) throw std::runtime_error("cluster message: longer than its contents");
  }
}

void MpiCluster::scatter_raw(std::vector<StateRows>& rows, std::size_t first) {
  const std::size_t K = static_cast<std::size_t>(size_), me = static_cast<std::size_t>(rank_);
  const std::size_t S = first + rows.size();
  const auto owner = [K](std::size_t s) { return s % K; };
  MPI_Request request;
  if (rank_ == 0) {
    std::vector<char> all;
    std::vector<int> sizes(K, 0), offsets(K, 0);
    for (std::size_t r = 1; r < K; ++r) {
      cluster::ByteWriter w;
      for (std::size_t s = first; s < S; ++s)
        if (owner(s) == r) {
          w.put_array(rows[s - first].raw);
          rows[s - first].raw = {};
        }
      if (all.size() + w.bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw std::runtime_error("MPI: the stored outcomes exceed 2 GiB");
      offsets[r] = static_cast<int>(all.size());
      sizes[r] = static_cast<int>(w.bytes.size());
      all.insert(all.end(), w.bytes.begin(), w.bytes.end());
    }
    check(MPI_Iscatter(sizes.data(), 1, MPI_INT, MPI_IN_PLACE, 1, MPI_INT, 0, MPI_COMM_WORLD, &request), "MPI_Iscatter");
    complete(request);
    check(MPI_Iscatterv(all.data(), sizes.data(), offsets.data(), MPI_BYTE, MPI_IN_PLACE, 0, MPI_BYTE, 0,
                        MPI_COMM_WORLD, &request),
          "MPI_Iscatterv");
    complete(request);
    raw_bytes_ += all.size();
    return;
  }
  int size = 0;
  check(MPI_Iscatter(nullptr, 1, MPI_INT, &size, 1, MPI_INT, 0, MPI_COMM_WORLD, &request), "MPI_Iscatter");
  complete(request);
  std::vector<char> mine(static_cast<std::size_t>(size));
  check(MPI_Iscatterv(nullptr, nullptr, nullptr, MPI_BYTE, mine.data(), size, MPI_BYTE, 0, MPI_COMM_WORLD, &request),
        "MPI_Iscatterv");
  complete(request);
  cluster::ByteReader r(mine.data(), mine.size());
  for (std::size_t s = first; s < S; ++s)
    if (owner(s) == me) r.get_array(rows[s - first].raw);
  if (!r.done()) throw std::runtime_error("cluster message: longer than its contents");
}

std::string MpiCluster::report() const {
  char text[320];
  std::snprintf(text, sizeof text,
                "%d ranks; %llu pieces of states from the other ranks (%.1f MB of rows), %llu builds broadcast "
                "(%.1f MB) and their stored outcomes sent to their owners (%.1f MB), %.1f MB of candidates, "
                "rollouts and reassigned rows gathered",
                size_, static_cast<unsigned long long>(pieces_), piece_bytes_ / 1e6,
                static_cast<unsigned long long>(builds_), broadcast_bytes_ / 1e6, raw_bytes_ / 1e6,
                gathered_bytes_ / 1e6);
  return text;
}

SimStats MpiCluster::sum(const SimStats& mine) {
  std::uint64_t in[2] = {mine.calls, mine.engine_calls}, out[2] = {0, 0};
  MPI_Request request;
  check(MPI_Iallreduce(in, out, 2, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD, &request), "MPI_Iallreduce");
  try {
    complete(request);
  } catch (const Stopped&) {
    interrupted();
  }
  return {out[0], out[1]};
}

RowBuildResult MpiCluster::build_rows(std::size_t S, SimPool& sims, const RowBuildOptions& opt,
                                      const StateRowFiller& fill) {
  try {
    return rank_ == 0 ? lead(S, sims, opt, fill) : follow(S, sims, opt, fill);
  } catch (const Stopped&) {
    interrupted();
  }
}

void MpiCluster::interrupted() {
  if (rank_ != 0) {
    // Tell rank 0, which says what is saved and ends the job (see finish). Zero bytes go eagerly.
    MPI_Send(nullptr, 0, MPI_BYTE, 0, kStopped, MPI_COMM_WORLD);
    throw BuildInterrupted(0, 0, 0);
  }
  if (!started_) throw std::runtime_error("interrupted before the transition build began: nothing is saved");
  throw BuildInterrupted(saved_, chunks_, stage_);
}

RowBuildResult MpiCluster::lead(std::size_t S, SimPool& sims, const RowBuildOptions& opt, const StateRowFiller& fill) {
  const std::size_t first = std::min(opt.first_state, S);
  RowBuildResult out;
  out.rows.resize(S - first);
  std::vector<RowChunk> pending;
  for (RowChunk& chunk : row_chunks(S, opt)) {
    ++out.chunks;
    if (!load_saved_chunk(opt, first, chunk, out)) pending.push_back(std::move(chunk));
  }
  started_ = true;  // what interrupted() reports
  saved_ = out.loaded_chunks;
  chunks_ = out.chunks;
  stage_ = opt.stage;
  Ledger ledger(std::move(pending), [&](RowChunk& chunk) {  // under the ledger's lock
    if (opt.journal) {
      chunk.rows.assign(out.rows.begin() + (chunk.begin - first), out.rows.begin() + (chunk.end - first));
      opt.journal->save(chunk);
      chunk.rows = {};
    }
    ++saved_;
  });
  Work work = row_work(first, S, sims, opt, fill, out.rows);
  // Many ranks and few states (a refinement round's): pieces shrink so that every rank gets some.
  const std::size_t fair = std::max<std::size_t>(1, ledger.total() / (kPiecesPerRank * static_cast<std::size_t>(size_)));
  work.grain = [fair](std::size_t, std::size_t asker) { return std::min(kWorkerGrain * asker, fair); };
  Traffic traffic;
  lead_deal(size_, ledger, work, std::max(1, std::min(opt.threads, sims.size())), traffic);
  pieces_ += traffic.pieces;
  piece_bytes_ += traffic.bytes;

  // Every state's rows to every rank, their stored outcomes to the rank that reassigns them.
  for (const RowChunk& chunk : ledger.chunks()) add_cost(out, chunk);
  bool raw = false;
  for (const StateRows& rows : out.rows) raw = raw || !rows.raw.empty();
  cluster::ByteWriter all;
  all.put<std::uint64_t>(out.chunks);
  all.put<std::uint64_t>(out.loaded_chunks);
  all.put<std::uint64_t>(out.stats.calls);
  all.put<std::uint64_t>(out.stats.engine_calls);
  all.put<double>(out.compute_s);
  all.put<std::uint8_t>(raw ? 1 : 0);
  for (const StateRows& rows : out.rows) cluster::put_rows(all, rows, cluster::Raw::kWithout);
  publish(all.bytes, size_);
  ++builds_;
  broadcast_bytes_ += all.bytes.size();
  if (raw) scatter_raw(out.rows, first);
  return out;
}

RowBuildResult MpiCluster::follow(std::size_t S, SimPool& sims, const RowBuildOptions& opt,
                                  const StateRowFiller& fill) {
  const std::size_t first = std::min(opt.first_state, S);
  RowBuildResult out;
  out.rows.resize(S - first);
  follow_deal(row_work(first, S, sims, opt, fill, out.rows), std::max(1, opt.threads));
  const std::vector<char> all = published();
  cluster::ByteReader r(all.data(), all.size());
  out.chunks = r.get<std::uint64_t>();
  out.loaded_chunks = r.get<std::uint64_t>();
  out.stats.calls = r.get<std::uint64_t>();
  out.stats.engine_calls = r.get<std::uint64_t>();
  out.compute_s = r.get<double>();
  const bool raw = r.get<std::uint8_t>() != 0;
  for (StateRows& rows : out.rows) cluster::get_rows(r, rows, cluster::Raw::kWithout);
  if (!r.done()) throw std::runtime_error("cluster message: longer than its contents");
  if (raw) scatter_raw(out.rows, first);
  return out;
}

}  // namespace cmdp
