#include "cmdp/nn/kdtree.hpp"

#include <nanoflann.hpp>

#include <cmath>

namespace cmdp {
namespace {

// nanoflann's view of the state array: point i is (x, y, w * theta).
struct StateAdaptor {
  const std::vector<Pose>* states;
  double w;
  std::size_t kdtree_get_point_count() const { return states->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const {
    const Pose& p = (*states)[i];
    return d == 0 ? p.x : d == 1 ? p.y : w * p.theta;
  }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, StateAdaptor>, StateAdaptor, 3,
                                                  std::uint32_t>;
}  // namespace

struct KdTree::Impl {
  StateAdaptor adaptor;
  Index index;
  Impl(const std::vector<Pose>& states, double w)
      : adaptor{&states, w}, index(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
};

KdTree::KdTree(const std::vector<Pose>& states, double angular_weight)
    : impl_(std::make_unique<Impl>(states, angular_weight)), angular_weight_(angular_weight) {}

KdTree::~KdTree() = default;

std::size_t KdTree::size() const { return impl_->adaptor.kdtree_get_point_count(); }

std::uint32_t KdTree::nearest(const Pose& q, double* distance) const {
  const double pt[3] = {q.x, q.y, angular_weight_ * q.theta};
  std::uint32_t idx = 0;
  double d2 = 0.0;
  impl_->index.knnSearch(pt, 1, &idx, &d2);
  if (distance) *distance = std::sqrt(d2);
  return idx;
}

std::vector<std::pair<std::uint32_t, double>> KdTree::knn(const Pose& q, std::size_t k) const {
  const double pt[3] = {q.x, q.y, angular_weight_ * q.theta};
  std::vector<std::uint32_t> idx(k);
  std::vector<double> d2(k);
  const std::size_t n = impl_->index.knnSearch(pt, k, idx.data(), d2.data());
  std::vector<std::pair<std::uint32_t, double>> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {idx[i], std::sqrt(d2[i])};
  return out;
}

std::vector<std::pair<std::uint32_t, double>> KdTree::within(const Pose& q, double radius) const {
  const double pt[3] = {q.x, q.y, angular_weight_ * q.theta};
  std::vector<std::pair<std::uint32_t, double>> found;
  impl_->index.radiusSearch(pt, radius * radius, found, nanoflann::SearchParams(32, 0.0f, true));
  for (auto& f : found) f.second = std::sqrt(f.second);
  return found;
}

}  // namespace cmdp
