#include "cluster/dealing.hpp"

#include <exception>
#include <mutex>
#include <thread>

#include "cluster/transport.hpp"

namespace cmdp::cluster {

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

}  // namespace cmdp::cluster
