#pragma once
// Nearest-neighbour queries over points of any dimension in the Euclidean norm (nanoflann). The
// tree keeps its own contiguous copy of the points (N x dim doubles, row-major), which makes the
// distance loop a plain array walk; a state space supplies the points (its KD-tree embedding, e.g.
// (x, y, w * theta) for SE2). Concurrent const queries are safe.
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "cmdp/pose.hpp"
#include "cmdp/space/state_space.hpp"

namespace cmdp {

using Neighbour = std::pair<std::uint32_t, double>;  // (index, distance)

class KdTree {
 public:
  KdTree(std::vector<double> points, int dim);
  // SE2 states embedded as (x, y, w * theta).
  // States of a space, embedded by it (StateSpace::embed; for SE2 (x, y, w * theta)).
  KdTree(const std::vector<Pose>& states, SpacePtr space);
  ~KdTree();
  KdTree(const KdTree&) = delete;
  KdTree& operator=(const KdTree&) = delete;

  int dim() const { return dim_; }
  std::size_t size() const;
  // Point i as given (its dim() coordinates; for a tree made from poses, state i's embedding).
  const double* point(std::size_t i) const;

  // Index of the closest point; `distance` (optional) receives the distance.
  std::uint32_t nearest(const double* query, double* distance = nullptr) const;
  // The k closest points, nearest first, into index[0..n) and distance[0..n); returns n <= k.
  // No allocation: for the hot loops.
  std::size_t knn(const double* query, std::size_t k, std::uint32_t* index, double* distance) const;
  // Every point within `radius` into `out` (replaced), in no particular order.
  void within(const double* query, double radius, std::vector<Neighbour>& out) const;

  // The same for poses (embedded by the tree's space; only for a tree made from poses, else
  // std::logic_error); knn and within sort nearest first (ties to the lower index).
  std::uint32_t nearest(const Pose& query, double* distance = nullptr) const;
  std::vector<Neighbour> knn(const Pose& query, std::size_t k) const;
  std::vector<Neighbour> within(const Pose& query, double radius) const;
  const StateSpace* space() const { return space_.get(); }
  void embed(const Pose& p, double* out) const {
    if (!space_) not_made_from_poses();
    space_->embed(p, out);
  }

 private:
  [[noreturn]] static void not_made_from_poses();  // out of line: keeps embed() small in hot loops
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int dim_;
  SpacePtr space_;  // set when made from poses: the Pose overloads apply
};

}  // namespace cmdp
