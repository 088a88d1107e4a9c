#include "cmdp/mdp/persistence.hpp"

#include <algorithm>
#include <map>

#include "cmdp/eval/evaluate.hpp"
#include "cmdp/parallel.hpp"

namespace cmdp {

PersistenceRound find_traps(const Scene& scene, const NoiseModel& noise, const ExecutorFactory& make_executor,
                            SimPool& sims, const PersistenceOptions& opt) {
  const std::size_t trials = static_cast<std::size_t>(std::max(0, opt.trials));
  std::vector<std::unique_ptr<CompositeExecutor>> executors;
  for (int w = 0; w < sims.size(); ++w) executors.push_back(make_executor());
  // Per trial: its simulator calls, whether it failed, then its decisions in order.
  const std::vector<std::vector<double>> found =
      share_items(opt.cluster, trials, sims.size(), [&](std::size_t i, int worker, std::vector<double>& out) {
        const SimStats before = sims[worker].stats();
        std::vector<std::int64_t> d;
        executors[worker]->log_decisions(&d);
        const bool ok = rollout(scene, noise, *executors[worker], sims[worker], opt.seed, (opt.round << 32) | i,
                                nullptr, Stream::Persistence, /*robust=*/true)
                            .success;
        executors[worker]->log_decisions(nullptr);
        put_calls(out, sims[worker], before);
        out.push_back(ok ? 0.0 : 1.0);
        for (std::int64_t r : d) out.push_back(static_cast<double>(r));  // rows are far below 2^53
      });
  PersistenceRound out;
  std::vector<std::vector<std::int64_t>> decided(trials);
  std::vector<char> failed(trials, 0);
  for (std::size_t i = 0; i < trials; ++i) {
    add_calls(found[i], out.stats);
    failed[i] = found[i][kCallValues] != 0.0;
    for (std::size_t j = kCallValues + 1; j < found[i].size(); ++j) decided[i].push_back(static_cast<std::int64_t>(found[i][j]));
  }
  // Counted in trial order: the same for any thread count.
  std::map<std::int64_t, TrappedRow> rows;
  for (std::size_t i = 0; i < trials; ++i) {
    std::vector<std::int64_t> used = decided[i];
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    for (std::int64_t r : used) ++rows[r].uses;
    if (!failed[i]) continue;
    ++out.failures;
    const std::vector<std::int64_t>& d = decided[i];
    std::vector<std::int64_t> tail(d.end() - static_cast<std::ptrdiff_t>(std::min(opt.tail, d.size())), d.end());
    std::sort(tail.begin(), tail.end());
    for (std::size_t k = 0; k < tail.size();) {  // each run of one row
      std::size_t j = k;
      while (j < tail.size() && tail[j] == tail[k]) ++j;
      if (j - k >= 2) ++rows[tail[k]].traps;
      k = j;
    }
  }
  for (const auto& [r, t] : rows) {
    if (t.traps == 0) continue;
    TrappedRow row = t;
    row.row = static_cast<std::uint64_t>(r);
    out.trapped.push_back(row);
  }
  return out;
}

void scale_trapped_rows(const std::vector<TrappedRow>& trapped, Mdp& mdp, std::vector<StateRows>& rows) {
  std::size_t s = 0;
  for (const TrappedRow& t : trapped) {
    while (mdp.state_rows[s + 1] <= t.row) ++s;  // the state the row belongs to (rows ascend)
    StateRows& sr = rows[s];
    const std::size_t local = t.row - mdp.state_rows[s];
    std::size_t first = 0;
    for (std::size_t j = 0; j < local; ++j) first += sr.count[j];
    // (uses - traps + 1) / (uses + 1): the share not trapped, kept above 0 for a row seen rarely.
    const float keep = static_cast<float>(static_cast<double>(t.uses - t.traps + 1) / (t.uses + 1));
    for (std::size_t k = first; k < first + sr.count[local]; ++k) sr.prob[k] *= keep;
    for (std::uint64_t k = mdp.row_outcomes[t.row]; k < mdp.row_outcomes[t.row + 1]; ++k) mdp.prob[k] *= keep;
  }
}

}  // namespace cmdp
