#pragma once
// Nearest-neighbour queries over a state array in the scene metric (x, y, w * theta). The tree
// indexes the caller's array in place (nanoflann adaptor, no copy): keep the array alive and
// unchanged while the tree is used. Concurrent const queries are safe.
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "cmdp/pose.hpp"

namespace cmdp {

class KdTree {
 public:
  KdTree(const std::vector<Pose>& states, double angular_weight);
  ~KdTree();
  KdTree(const KdTree&) = delete;
  KdTree& operator=(const KdTree&) = delete;

  // Index of the closest state; `distance` (optional) receives the metric distance.
  std::uint32_t nearest(const Pose& query, double* distance = nullptr) const;
  // The k closest states, nearest first: (index, metric distance).
  std::vector<std::pair<std::uint32_t, double>> knn(const Pose& query, std::size_t k) const;
  // All states within metric distance `radius`, nearest first.
  std::vector<std::pair<std::uint32_t, double>> within(const Pose& query, double radius) const;
  std::size_t size() const;
  double angular_weight() const { return angular_weight_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double angular_weight_;
};

}  // namespace cmdp
