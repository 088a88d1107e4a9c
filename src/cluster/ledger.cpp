#include "cluster/ledger.hpp"

#include "cmdp/parallel.hpp"

namespace cmdp::cluster {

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

Ledger::Ledger(std::vector<RowChunk> pending, std::function<void(RowChunk&)> done)
    : pending_(std::move(pending)), remaining_(pending_.size()), done_(std::move(done)) {
  for (std::size_t k = 0; k < pending_.size(); ++k) {
    remaining_[k] = pending_[k].end - pending_[k].begin;
    total_ += remaining_[k];
  }
  if (!pending_.empty()) next_ = pending_[0].begin;
}

Ledger::Piece Ledger::take(std::size_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  while (cursor_ < pending_.size() && next_ == pending_[cursor_].end)
    if (++cursor_ < pending_.size()) next_ = pending_[cursor_].begin;
  if (cursor_ == pending_.size()) return {};
  Piece p{cursor_, next_, std::min(next_ + std::max<std::size_t>(1, n), pending_[cursor_].end)};
  next_ = p.end;
  dealt_ += p.end - p.begin;
  return p;
}

void Ledger::complete(const Piece& p, const PieceCost& cost) {
  std::lock_guard<std::mutex> lock(mutex_);
  RowChunk& chunk = pending_[p.chunk];
  chunk.stats.calls += cost.stats.calls;
  chunk.stats.engine_calls += cost.stats.engine_calls;
  chunk.compute_s += cost.seconds;
  remaining_[p.chunk] -= p.end - p.begin;
  done_items_ += p.end - p.begin;
  if (remaining_[p.chunk] == 0 && done_) done_(chunk);
}

std::size_t Ledger::chunk_of(std::size_t i) const {
  const auto it = std::upper_bound(pending_.begin(), pending_.end(), i,
                                   [](std::size_t v, const RowChunk& c) { return v < c.begin; });
  return static_cast<std::size_t>(it - pending_.begin()) - 1;
}

}  // namespace cmdp::cluster
