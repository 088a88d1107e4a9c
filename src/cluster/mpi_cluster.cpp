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

#include "cluster/dealing.hpp"
#include "cluster/row_codec.hpp"
#include "cluster/transport.hpp"
#include "cmdp/interrupt.hpp"
#include "cmdp/parallel.hpp"

namespace cmdp {
using namespace cluster;

namespace {
bool env_set(const char* name) { return std::getenv(name) != nullptr; }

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
