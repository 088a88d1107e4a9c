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

// Messages. A worker asks for states (kAsk: its thread count); rank 0 answers each ask with a
// piece (kPiece: begin, end; begin == end when none is left). The worker asks for its next piece
// before it computes the one it holds, so that the answer comes while it works, and sends the rows
// of each piece (kResult) without waiting for rank 0 to take them. Once every chunk is in, rank 0
// tells each worker the size of the broadcast that follows (kDone). A worker that was asked to stop
// says so (kStopped).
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

// Computes states [begin, end) with the rank's threads into rows[s - first].
PieceCost compute(std::size_t begin, std::size_t end, std::size_t first, SimPool& sims, int threads,
                  const StateRowFiller& fill, std::vector<StateRows>& rows, const std::atomic<bool>* stop) {
  std::vector<PieceCost> per(end - begin);
  parallel_for(
      end - begin, threads,
      [&](std::size_t i, int worker) {
        if (stop && stop->load()) return;
        per[i] = fill_one(fill, sims, begin + i, worker, rows[begin + i - first]);
      },
      1);
  PieceCost total;
  for (const PieceCost& c : per) total += c;  // in state order, whatever the schedule
  return total;
}

// Rank 0's view of one build: the chunks still to simulate, dealt out in state order.
class Ledger {
 public:
  Ledger(std::vector<RowChunk> pending, std::size_t first, const RowBuildOptions& opt, std::vector<StateRows>& rows,
         std::size_t saved)
      : pending_(std::move(pending)), remaining_(pending_.size()), first_(first), opt_(opt), rows_(rows), saved_(saved) {
    for (std::size_t k = 0; k < pending_.size(); ++k) {
      remaining_[k] = pending_[k].end - pending_[k].begin;
      total_states_ += remaining_[k];
    }
    if (!pending_.empty()) next_ = pending_[0].begin;
  }

  struct Piece {
    std::size_t chunk = 0, begin = 0, end = 0;
    bool empty() const { return begin == end; }
  };

  // Up to n states of one chunk, the next in order (empty when all are dealt out).
  Piece take(std::size_t n) {
    std::lock_guard<std::mutex> lock(mutex_);
    while (cursor_ < pending_.size() && next_ == pending_[cursor_].end)
      if (++cursor_ < pending_.size()) next_ = pending_[cursor_].begin;
    if (cursor_ == pending_.size()) return {};
    Piece p{cursor_, next_, std::min(next_ + n, pending_[cursor_].end)};
    next_ = p.end;
    return p;
  }

  // Records a piece's rows as computed (they are in rows_ already); saves its chunk once complete.
  void complete(const Piece& p, const PieceCost& cost) {
    std::lock_guard<std::mutex> lock(mutex_);
    RowChunk& chunk = pending_[p.chunk];
    chunk.stats.calls += cost.stats.calls;
    chunk.stats.engine_calls += cost.stats.engine_calls;
    chunk.compute_s += cost.seconds;
    remaining_[p.chunk] -= p.end - p.begin;
    done_states_ += p.end - p.begin;
    if (remaining_[p.chunk] != 0) return;
    if (opt_.journal) {
      chunk.rows.assign(rows_.begin() + (chunk.begin - first_), rows_.begin() + (chunk.end - first_));
      opt_.journal->save(chunk);
      chunk.rows = {};
    }
    ++saved_;
  }

  // Which chunk holds state s (pieces never straddle chunks).
  std::size_t chunk_of(std::size_t s) const {
    const auto it = std::upper_bound(pending_.begin(), pending_.end(), s,
                                     [](std::size_t v, const RowChunk& c) { return v < c.begin; });
    return static_cast<std::size_t>(it - pending_.begin()) - 1;
  }

  bool all_done() {
    std::lock_guard<std::mutex> lock(mutex_);
    return done_states_ == total_states_;
  }
  std::size_t total_states() const { return total_states_; }
  std::size_t saved() {
    std::lock_guard<std::mutex> lock(mutex_);
    return saved_;
  }
  const std::vector<RowChunk>& chunks() const { return pending_; }

 private:
  std::vector<RowChunk> pending_;
  std::vector<std::size_t> remaining_;
  std::size_t first_;
  const RowBuildOptions& opt_;
  std::vector<StateRows>& rows_;
  std::size_t saved_;
  std::size_t cursor_ = 0, next_ = 0, done_states_ = 0, total_states_ = 0;
  std::mutex mutex_;
};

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
    return gather_items(n, threads, fn);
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

std::vector<std::vector<double>> MpiCluster::gather_items(std::size_t n, int threads, const ItemFn& fn) {
  const std::size_t K = static_cast<std::size_t>(size_), me = static_cast<std::size_t>(rank_);
  std::vector<std::size_t> mine;
  for (std::size_t i = me; i < n; i += K) mine.push_back(i);
  std::vector<std::vector<double>> out(n);
  parallel_for(mine.size(), std::max(1, threads), [&](std::size_t k, int worker) { fn(mine[k], worker, out[mine[k]]); }, 1);
  cluster::ByteWriter w;
  for (std::size_t i : mine) w.put_array(out[i]);
  const Gathered g = gather_all(w.bytes);
  for (std::size_t r = 0; r < K; ++r) {
    cluster::ByteReader reader(g.all.data() + g.offsets[r], static_cast<std::size_t>(g.sizes[r]));
    for (std::size_t i = r; i < n; i += K) reader.get_array(out[i]);
    if (!reader.done()) throw std::runtime_error("cluster message: longer than its contents");
  }
  return out;
}

void MpiCluster::gather_rows(std::vector<StateRows>& rows, std::size_t n, int threads, const RowsFn& fn) {
  const std::size_t K = static_cast<std::size_t>(size_), me = static_cast<std::size_t>(rank_);
  std::vector<std::size_t> mine;
  for (std::size_t i = me; i < n; i += K) mine.push_back(i);
  parallel_for(mine.size(), std::max(1, threads), [&](std::size_t k, int worker) { fn(mine[k], worker, rows[mine[k]]); }, 16);
  cluster::ByteWriter w;
  for (std::size_t i : mine) cluster::put_rows(w, rows[i]);
  const Gathered g = gather_all(w.bytes);
  for (std::size_t r = 0; r < K; ++r) {
    if (r == me) continue;
    cluster::ByteReader reader(g.all.data() + g.offsets[r], static_cast<std::size_t>(g.sizes[r]));
    for (std::size_t i = r; i < n; i += K) cluster::get_rows(reader, rows[i]);
    if (!reader.done()) throw std::runtime_error("cluster message: longer than its contents");
  }
}

std::string MpiCluster::report() const {
  char text[256];
  std::snprintf(text, sizeof text,
                "%d ranks; %llu pieces of states from the other ranks (%.1f MB of rows), %llu builds broadcast "
                "(%.1f MB), %.1f MB of candidates, rollouts and reassigned rows gathered",
                size_, static_cast<unsigned long long>(pieces_), piece_bytes_ / 1e6,
                static_cast<unsigned long long>(builds_), broadcast_bytes_ / 1e6, gathered_bytes_ / 1e6);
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
  Ledger ledger(std::move(pending), first, opt, out.rows, out.loaded_chunks);
  started_ = true;  // what interrupted() reports
  saved_ = out.loaded_chunks;
  chunks_ = out.chunks;
  stage_ = opt.stage;

  // Rank 0's own threads.
  std::atomic<bool> halt{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const int threads = std::max(1, std::min(opt.threads, sims.size()));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      try {
        for (;;) {
          const Ledger::Piece p = ledger.take(kLocalGrain);
          if (p.empty()) return;
          PieceCost cost;
          for (std::size_t s = p.begin; s < p.end; ++s) {
            if (halt.load() || (opt.stop && opt.stop->load())) return;
            cost += fill_one(fill, sims, s, t, out.rows[s - first]);
            if (opt.progress) opt.progress->tick();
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
    for (std::thread& th : pool) th.join();
    pool.clear();
  };

  // The main thread answers the workers until every state is in (or a stop).
  std::vector<bool> released(static_cast<std::size_t>(size_), false);  // told that no piece is left
  bool stopped = false;
  // Many ranks and few states (a refinement round's): pieces shrink so that every rank gets some.
  const std::size_t fair_grain =
      std::max<std::size_t>(1, ledger.total_states() / (kPiecesPerRank * static_cast<std::size_t>(size_)));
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
      answer(status.MPI_SOURCE, std::min(kWorkerGrain * std::max<std::uint32_t>(1, r.get<std::uint32_t>()), fair_grain));
      return;
    }
    if (status.MPI_TAG == kResult) {  // the rows of a piece
      Ledger::Piece p;
      p.begin = r.get<std::uint64_t>();
      p.end = r.get<std::uint64_t>();
      PieceCost cost;
      cost.stats.calls = r.get<std::uint64_t>();
      cost.stats.engine_calls = r.get<std::uint64_t>();
      cost.seconds = r.get<double>();
      if (p.begin < first || p.end > S || p.begin >= p.end) throw std::runtime_error("cluster message: a piece out of range");
      for (std::size_t s = p.begin; s < p.end; ++s) cluster::get_rows(r, out.rows[s - first]);
      ++pieces_;
      piece_bytes_ += bytes.size();
      p.chunk = ledger.chunk_of(p.begin);
      ledger.complete(p, cost);
      if (opt.progress) opt.progress->tick(p.end - p.begin);
      return;
    }
    throw std::runtime_error("cluster message: an unknown tag");
  };
  Backoff backoff;
  try {
    while (!ledger.all_done() && !stopped && !halt.load() && !(opt.stop && opt.stop->load())) {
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
    halt.store(true);
    join();
    saved_ = ledger.saved();
    throw;
  }
  halt.store(true);  // no-op unless stopping
  join();
  saved_ = ledger.saved();
  if (error) std::rethrow_exception(error);
  if (stopped || (opt.stop && opt.stop->load())) throw Stopped{};

  // Every worker hears that nothing is left (some may not have asked yet), then gets every row.
  for (int w = 1; w < size_; ++w) {
    while (!released[static_cast<std::size_t>(w)]) {
      handle(await(w, MPI_ANY_TAG));
      if (stopped) throw Stopped{};
    }
  }
  for (const RowChunk& chunk : ledger.chunks()) add_cost(out, chunk);
  cluster::ByteWriter all;
  all.put<std::uint64_t>(out.chunks);
  all.put<std::uint64_t>(out.loaded_chunks);
  all.put<std::uint64_t>(out.stats.calls);
  all.put<std::uint64_t>(out.stats.engine_calls);
  all.put<double>(out.compute_s);
  for (const StateRows& rows : out.rows) cluster::put_rows(all, rows);
  cluster::ByteWriter size;
  size.put<std::uint64_t>(all.bytes.size());
  for (int w = 1; w < size_; ++w) send(size.bytes, w, kDone);
  broadcast(all.bytes);
  ++builds_;
  broadcast_bytes_ += all.bytes.size();
  return out;
}

RowBuildResult MpiCluster::follow(std::size_t S, SimPool& sims, const RowBuildOptions& opt,
                                  const StateRowFiller& fill) {
  const std::size_t first = std::min(opt.first_state, S);
  RowBuildResult out;
  out.rows.resize(S - first);
  cluster::ByteWriter ask;
  ask.put<std::uint32_t>(static_cast<std::uint32_t>(std::max(1, opt.threads)));
  // The rows of the piece last sent, kept until rank 0 has taken them.
  cluster::ByteWriter result;
  MPI_Request sending = MPI_REQUEST_NULL;
  send(ask.bytes, 0, kAsk);
  for (;;) {
    if (opt.stop && opt.stop->load()) throw Stopped{};
    const std::vector<char> bytes = receive(await(0, kPiece));
    cluster::ByteReader r(bytes.data(), bytes.size());
    const auto begin = r.get<std::uint64_t>(), end = r.get<std::uint64_t>();
    if (begin == end) break;  // that answered the last ask: none is outstanding
    if (begin < first || end > S || begin > end) throw std::runtime_error("cluster message: a piece out of range");
    send(ask.bytes, 0, kAsk);  // the next piece, answered while this one is computed
    const PieceCost cost = compute(begin, end, first, sims, std::max(1, opt.threads), fill, out.rows, opt.stop);
    if (opt.stop && opt.stop->load()) throw Stopped{};
    complete(sending);
    result = {};
    result.put<std::uint64_t>(begin);
    result.put<std::uint64_t>(end);
    result.put<std::uint64_t>(cost.stats.calls);
    result.put<std::uint64_t>(cost.stats.engine_calls);
    result.put<double>(cost.seconds);
    for (std::size_t s = begin; s < end; ++s) {
      cluster::put_rows(result, out.rows[s - first]);
      out.rows[s - first] = {};
    }
    check(MPI_Isend(result.bytes.data(), static_cast<int>(result.bytes.size()), MPI_BYTE, 0, kResult, MPI_COMM_WORLD,
                    &sending),
          "MPI_Isend");
  }
  complete(sending);
  const std::vector<char> size_bytes = receive(await(0, kDone));
  cluster::ByteReader size(size_bytes.data(), size_bytes.size());
  std::vector<char> all(static_cast<std::size_t>(size.get<std::uint64_t>()));
  broadcast(all);
  cluster::ByteReader r(all.data(), all.size());
  out.chunks = r.get<std::uint64_t>();
  out.loaded_chunks = r.get<std::uint64_t>();
  out.stats.calls = r.get<std::uint64_t>();
  out.stats.engine_calls = r.get<std::uint64_t>();
  out.compute_s = r.get<double>();
  for (StateRows& rows : out.rows) cluster::get_rows(r, rows);
  if (!r.done()) throw std::runtime_error("cluster message: longer than its contents");
  return out;
}

}  // namespace cmdp
