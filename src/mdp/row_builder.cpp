#include "cmdp/mdp/row_builder.hpp"

#include <algorithm>
#include <chrono>
#include <mutex>

#include "cmdp/cluster.hpp"
#include "cmdp/parallel.hpp"

namespace cmdp {

std::vector<RowChunk> row_chunks(std::size_t S, const RowBuildOptions& opt) {
  const std::size_t size = std::max<std::size_t>(1, opt.chunk_states);
  const std::size_t first = std::min(opt.first_state, S);
  std::vector<RowChunk> chunks((S - first + size - 1) / size);
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    chunks[c].stage = opt.stage;
    chunks[c].index = c;
    chunks[c].begin = first + c * size;
    chunks[c].end = std::min(S, chunks[c].begin + size);
  }
  return chunks;
}

void add_cost(RowBuildResult& out, const RowChunk& chunk) {
  out.stats.calls += chunk.stats.calls;
  out.stats.engine_calls += chunk.stats.engine_calls;
  out.compute_s += chunk.compute_s;
}

bool load_saved_chunk(const RowBuildOptions& opt, std::size_t first, RowChunk& chunk, RowBuildResult& out) {
  if (!opt.journal || !opt.journal->load(chunk)) return false;
  std::move(chunk.rows.begin(), chunk.rows.end(), out.rows.begin() + (chunk.begin - first));
  chunk.rows = {};
  add_cost(out, chunk);
  ++out.loaded_chunks;
  if (opt.progress) opt.progress->tick(chunk.end - chunk.begin);
  return true;
}

RowBuildResult build_rows(std::size_t S, SimPool& sims, const RowBuildOptions& opt, const StateRowFiller& fill) {
  if (opt.cluster && opt.cluster->size() > 1) return opt.cluster->build_rows(S, sims, opt, fill);
  const std::size_t first = std::min(opt.first_state, S);
  RowBuildResult out;
  out.rows.resize(S - first);
  std::vector<RowChunk> pending;  // chunks still to simulate, in order
  for (RowChunk& chunk : row_chunks(S, opt)) {
    ++out.chunks;
    if (!load_saved_chunk(opt, first, chunk, out)) pending.push_back(std::move(chunk));
  }

  // Workers take states in order, a few at a time; whoever finishes a chunk's last state saves the
  // chunk. On a stop request, states not yet started are skipped: the chunks in flight are lost.
  std::vector<std::size_t> states, chunk_of;
  std::vector<std::atomic<std::size_t>> remaining(pending.size());
  for (std::size_t k = 0; k < pending.size(); ++k) {
    remaining[k].store(pending[k].end - pending[k].begin);
    for (std::size_t s = pending[k].begin; s < pending[k].end; ++s) {
      states.push_back(s);
      chunk_of.push_back(k);
    }
  }
  std::vector<SimStats> per_state(states.size());
  std::vector<double> seconds(states.size(), 0.0);
  std::mutex save_mutex;
  std::size_t saved = out.loaded_chunks;
  parallel_for(states.size(), std::max(1, opt.threads), [&](std::size_t i, int worker) {
    if (opt.stop && opt.stop->load()) return;
    const std::size_t s = states[i];
    const SimStats before = sims[worker].stats();
    const auto t0 = std::chrono::steady_clock::now();
    fill(s, worker, out.rows[s - first]);
    seconds[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const SimStats after = sims[worker].stats();
    per_state[i].calls = after.calls - before.calls;
    per_state[i].engine_calls = after.engine_calls - before.engine_calls;
    if (opt.progress) opt.progress->tick();
    RowChunk& chunk = pending[chunk_of[i]];
    if (remaining[chunk_of[i]].fetch_sub(1) != 1) return;
    const std::size_t head = i - (s - chunk.begin);  // position of the chunk's first state
    for (std::size_t j = head; j < head + (chunk.end - chunk.begin); ++j) {
      chunk.stats.calls += per_state[j].calls;
      chunk.stats.engine_calls += per_state[j].engine_calls;
      chunk.compute_s += seconds[j];
    }
    std::lock_guard<std::mutex> lock(save_mutex);
    if (opt.journal) {
      chunk.rows.assign(out.rows.begin() + (chunk.begin - first), out.rows.begin() + (chunk.end - first));
      opt.journal->save(chunk);
      chunk.rows = {};
    }
    ++saved;
  });
  if (opt.stop && opt.stop->load() && saved < out.chunks) throw BuildInterrupted(saved, out.chunks, opt.stage);
  for (const RowChunk& chunk : pending) add_cost(out, chunk);
  return out;
}

std::vector<std::vector<double>> share_items(Cluster* cluster, std::size_t n, int threads, const ItemFn& fn) {
  if (cluster && cluster->size() > 1) return cluster->share_items(n, threads, fn);
  std::vector<std::vector<double>> out(n);
  parallel_for(n, std::max(1, threads), [&](std::size_t i, int worker) { fn(i, worker, out[i]); }, 4);
  return out;
}

void put_calls(std::vector<double>& item, const Simulator& sim, const SimStats& before) {
  item.push_back(static_cast<double>(sim.stats().calls - before.calls));  // exact: far below 2^53
  item.push_back(static_cast<double>(sim.stats().engine_calls - before.engine_calls));
}

void add_calls(const std::vector<double>& item, SimStats& total) {
  total.calls += static_cast<std::uint64_t>(item[0]);
  total.engine_calls += static_cast<std::uint64_t>(item[1]);
}

void put_poses(std::vector<double>& item, const std::vector<Pose>& poses, int dim) {
  for (const Pose& p : poses)
    for (int k = 0; k < dim; ++k) item.push_back(p[k]);
}

void take_poses(const std::vector<double>& item, std::size_t from, int dim, std::vector<Pose>& to) {
  const auto d = static_cast<std::size_t>(dim);
  for (std::size_t j = from; j + d <= item.size(); j += d) {
    Pose p;
    for (std::size_t k = 0; k < d; ++k) p[static_cast<int>(k)] = item[j + k];
    to.push_back(p);
  }
}

void share_rows(Cluster* cluster, std::vector<StateRows>& rows, std::size_t n, int threads, const RowsFn& fn) {
  if (cluster && cluster->size() > 1) return cluster->share_rows(rows, n, threads, fn);
  parallel_for(n, std::max(1, threads), [&](std::size_t i, int worker) { fn(i, worker, rows[i]); }, 64);
}

}  // namespace cmdp
