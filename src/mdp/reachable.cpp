#include "cmdp/mdp/reachable.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace cmdp {
namespace {

struct Cone {
  double u[kMaxCoords];  // unit direction in the embedding
  double cosine;         // of its half-angle
};

// The cones accepted so far, for the question "does one of them hide direction u?". The narrow cones
// are filed by their axis's first three coordinates in grids over [-1, 1]^3: a cone hides u only if
// u is within its chord 2 sin(half-angle / 2) = sqrt(2 (1 - cosine)) of the axis, and then so are
// their first three coordinates (all of SE2's embedding; SE3's position part). A cone goes into every
// cell of the finest grid whose cells are at least its chord that the box of its chord about its
// axis touches (at most 3 x 3 x 3), so a direction needs to ask only the cones of its own cell;
// wider cones (the near states') go to a list. The answer is the same as asking every cone; the
// executor's search from free space asks thousands of directions against hundreds of cones.
class ConeGrid {
 public:
  explicit ConeGrid(int cells) : cells_(cells), size_(2.0 / cells), buckets_(static_cast<std::size_t>(cells) * cells * cells) {}
  double cell_size() const { return size_; }
  int cell(double v) const { return std::min(cells_ - 1, std::max(0, static_cast<int>((v + 1.0) / size_))); }
  std::size_t bucket(int x, int y, int z) const { return (static_cast<std::size_t>(x) * cells_ + y) * cells_ + z; }
  void add(const double* u, double chord, std::uint32_t cone) {
    // The margin covers the rounding of directions that are unit only to a few ulps.
    const double reach = chord + 1e-9;
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = cell(u[k] - reach);
      hi[k] = cell(u[k] + reach);
    }
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int z = lo[2]; z <= hi[2]; ++z) {
          const std::size_t b = bucket(x, y, z);
          if (buckets_[b].empty()) touched_.push_back(b);
          buckets_[b].push_back(cone);
        }
  }
  template <class Covers>
  bool any_in_cell(const double* u, const Covers& covers) const {
    if (touched_.empty()) return false;
    for (std::uint32_t c : buckets_[bucket(cell(u[0]), cell(u[1]), cell(u[2]))])
      if (covers(c)) return true;
    return false;
  }
  void clear() {
    for (std::size_t b : touched_) buckets_[b].clear();
    touched_.clear();
  }

 private:
  int cells_;
  double size_;
  std::vector<std::vector<std::uint32_t>> buckets_;
  std::vector<std::size_t> touched_;  // buckets to empty for the next search
};

template <int N>
class ConeSet {
 public:
  explicit ConeSet(int n) : n_(n) {}
  ~ConeSet() {
    for (ConeGrid& g : grids()) g.clear();
  }

  bool hides(const double* u) const {
    const auto covers = [&](std::uint32_t c) {
      const int n = N > 0 ? N : n_;
      double dot = 0.0;
      for (int k = 0; k < n; ++k) dot += u[k] * cones_[c].u[k];
      return dot > cones_[c].cosine;
    };
    for (std::uint32_t c : wide_)
      if (covers(c)) return true;
    for (const ConeGrid& g : grids())
      if (g.any_in_cell(u, covers)) return true;
    return false;
  }

  void add(const Cone& cone) {
    const auto index = static_cast<std::uint32_t>(cones_.size());
    cones_.push_back(cone);
    const double chord = std::sqrt(2.0 * (1.0 - cone.cosine));
    for (ConeGrid& g : grids())  // finest first
      if (chord <= g.cell_size()) {
        g.add(cone.u, chord, index);
        return;
      }
    wide_.push_back(index);
  }

 private:
  // Per thread, kept between searches (emptied after each): fine to coarse.
  static std::array<ConeGrid, 3>& grids() {
    thread_local std::array<ConeGrid, 3> g{ConeGrid(48), ConeGrid(12), ConeGrid(3)};
    return g;
  }

  int n_;
  std::vector<Cone> cones_;
  std::vector<std::uint32_t> wide_;
};

// N: the embedding's dimension when fixed at compile time (the common cases, unrolled), else -1.
// `embedded`: the states' embeddings (N x n, in index order) and s0's, for a space whose metric comes
// from them (StateSpace::metric_from_embedding), or null: the space computes each displacement.
template <int N>
std::vector<std::uint32_t> visit(const StateSpace& space, const std::vector<Pose>& states, const Pose& s0,
                                 const std::vector<std::pair<std::uint32_t, double>>& candidates,
                                 const ReachableOptions& opt, const double* embedded, const double* e0) {
  const int n = N > 0 ? N : space.embedding_dim();
  ConeSet<N> cones(n);
  std::vector<std::uint32_t> visible;
  const double r2 = opt.occlusion_radius * opt.occlusion_radius;
  for (const auto& [i, d] : candidates) {
    if (d <= 0.0) continue;
    if (d > opt.max_distance) break;
    Cone next;
    if (embedded) {
      const double* p = embedded + static_cast<std::size_t>(i) * n;
      for (int k = 0; k < n; ++k) next.u[k] = p[k] - e0[k];
    } else {
      space.displacement(s0, states[i], next.u);
    }
    for (int k = 0; k < n; ++k) next.u[k] /= d;
    if (cones.hides(next.u)) continue;
    next.cosine = d / std::sqrt(d * d + r2);
    cones.add(next);
    if (d > opt.min_distance) {
      visible.push_back(i);
      if (visible.size() >= opt.max_targets) break;
    }
  }
  return visible;
}

// LSD radix sort on the distances' bits (non-negative doubles order as their bit patterns), stable,
// so candidates given in index order come out as the comparator sort would order them (distance,
// then index), in a fifth of its time at the executor's 5656 candidates. Bytes that every key
// shares are skipped.
void sort_by_distance_stably(std::vector<std::pair<std::uint32_t, double>>& items) {
  const std::size_t n = items.size();
  if (n < 2) return;
  std::vector<std::uint64_t> keys(n), keys_out(n);
  std::vector<std::pair<std::uint32_t, double>> out(n);
  for (std::size_t i = 0; i < n; ++i) std::memcpy(&keys[i], &items[i].second, sizeof(double));
  for (int shift = 0; shift < 64; shift += 8) {
    std::size_t count[257] = {};
    for (std::uint64_t k : keys) ++count[((k >> shift) & 0xff) + 1];
    if (count[((keys[0] >> shift) & 0xff) + 1] == n) continue;  // all alike in this byte
    for (int b = 0; b < 256; ++b) count[b + 1] += count[b];
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = count[(keys[i] >> shift) & 0xff]++;
      keys_out[at] = keys[i];
      out[at] = items[i];
    }
    keys.swap(keys_out);
    items.swap(out);
  }
}

std::vector<std::uint32_t> reachable_sorted(const StateSpace& space, const std::vector<Pose>& states, const Pose& s0,
                                            std::vector<std::pair<std::uint32_t, double>> candidates,
                                            const ReachableOptions& opt, const double* embedded, const double* e0) {
  // Nearest first, ties to the lower index. (Taking them from a heap instead, in the hope that the
  // visit ends early, cost more: most visits see most candidates.)
  const bool by_index = std::is_sorted(candidates.begin(), candidates.end(),
                                       [](const auto& a, const auto& b) { return a.first < b.first; });
  if (by_index) sort_by_distance_stably(candidates);  // the executor's search over every state
  else
    std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
      return a.second != b.second ? a.second < b.second : a.first < b.first;
    });
  if (space.embedding_dim() == 3) return visit<3>(space, states, s0, candidates, opt, embedded, e0);
  if (space.embedding_dim() == 7) return visit<7>(space, states, s0, candidates, opt, embedded, e0);
  return visit<-1>(space, states, s0, candidates, opt, embedded, e0);
}

}  // namespace

std::vector<std::uint32_t> reachable_from(const StateSpace& space, const std::vector<Pose>& states, const Pose& s0,
                                          std::vector<std::pair<std::uint32_t, double>> candidates,
                                          const ReachableOptions& opt) {
  return reachable_sorted(space, states, s0, std::move(candidates), opt, nullptr, nullptr);
}

std::vector<std::uint32_t> reachable_states(const std::vector<Pose>& states, const KdTree& tree, const Pose& s0,
                                            const ReachableOptions& opt) {
  const StateSpace* space = tree.space();
  if (!space) throw std::logic_error("reachable_states: the tree was not made from poses");
  std::vector<std::pair<std::uint32_t, double>> candidates;
  double e0[kMaxCoords];
  tree.embed(s0, e0);
  // The tree's points are the states' embeddings: where the space's metric is computed from them,
  // they give its distances and displacements bit for bit, without embedding every state again.
  const bool cached = space->metric_from_embedding() && !states.empty() && tree.size() == states.size();
  if (std::isfinite(opt.max_distance)) {
    tree.within(e0, opt.max_distance, candidates);
  } else if (cached) {
    const int n = tree.dim();
    candidates.resize(states.size());
    for (std::uint32_t i = 0; i < states.size(); ++i) {
      const double* p = tree.point(i);
      double s = 0.0;
      for (int k = 0; k < n; ++k) s += (e0[k] - p[k]) * (e0[k] - p[k]);
      candidates[i] = {i, std::sqrt(s)};
    }
  } else {
    candidates.reserve(states.size());
    for (std::uint32_t i = 0; i < states.size(); ++i) candidates.emplace_back(i, space->distance(s0, states[i]));
  }
  return reachable_sorted(*space, states, s0, std::move(candidates), opt, cached ? tree.point(0) : nullptr, e0);
}

}  // namespace cmdp
