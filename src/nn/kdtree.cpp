#include "cmdp/nn/kdtree.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cmdp {
namespace {

// nanoflann's view of the contiguous point array.
struct PointAdaptor {
  const std::vector<double>* points;
  std::size_t dim;
  std::size_t kdtree_get_point_count() const { return points->size() / dim; }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*points)[i * dim + d]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

// The index with the dimension fixed at compile time where it is common (faster distance loops).
struct AnyIndex {
  virtual ~AnyIndex() = default;
  virtual void knn(const double* q, std::size_t k, std::uint32_t* idx, double* d2, std::size_t& n) const = 0;
  virtual void within(const double* q, double r2, std::vector<Neighbour>& out) const = 0;
};

template <int DIM>
struct FixedIndex final : AnyIndex {
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointAdaptor>, PointAdaptor,
                                                   DIM, std::uint32_t>;
  Tree tree;
  FixedIndex(const PointAdaptor& a, int dim) : tree(dim, a, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
  void knn(const double* q, std::size_t k, std::uint32_t* idx, double* d2, std::size_t& n) const override {
    n = tree.knnSearch(q, k, idx, d2);
  }
  void within(const double* q, double r2, std::vector<Neighbour>& out) const override {
    out.clear();
    tree.radiusSearch(q, r2, out, nanoflann::SearchParams(32, 0.0f, false));
  }
};

}  // namespace

struct KdTree::Impl {
  std::vector<double> points;
  PointAdaptor adaptor;
  std::unique_ptr<AnyIndex> index;
  Impl(std::vector<double> p, int dim) : points(std::move(p)), adaptor{&points, static_cast<std::size_t>(dim)} {
    switch (dim) {
      case 2: index = std::make_unique<FixedIndex<2>>(adaptor, dim); break;
      case 3: index = std::make_unique<FixedIndex<3>>(adaptor, dim); break;
      case 6: index = std::make_unique<FixedIndex<6>>(adaptor, dim); break;
      default: index = std::make_unique<FixedIndex<-1>>(adaptor, dim); break;
    }
  }
};

namespace {
std::vector<double> embed_all(const std::vector<Pose>& states, const StateSpace& space) {
  const int n = space.embedding_dim();
  if (n < 1 || n > kMaxCoords) throw std::invalid_argument("KdTree: embedding dimension out of range");
  std::vector<double> out(states.size() * static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < states.size(); ++i) space.embed(states[i], &out[i * static_cast<std::size_t>(n)]);
  return out;
}
}  // namespace

const double* KdTree::point(std::size_t i) const { return &impl_->points[i * static_cast<std::size_t>(dim_)]; }

KdTree::KdTree(std::vector<double> points, int dim) : dim_(dim) {
  if (dim < 1 || points.size() % static_cast<std::size_t>(dim) != 0)
    throw std::invalid_argument("KdTree: the point array is not a whole number of points of that dimension");
  impl_ = std::make_unique<Impl>(std::move(points), dim);
}

KdTree::KdTree(const std::vector<Pose>& states, SpacePtr space)
    : KdTree(embed_all(states, *space), space->embedding_dim()) {
  space_ = std::move(space);
}

KdTree::~KdTree() = default;

void KdTree::not_made_from_poses() {
  throw std::logic_error("KdTree: a pose query on a tree that was not made from poses");
}

std::size_t KdTree::size() const { return impl_->adaptor.kdtree_get_point_count(); }

std::uint32_t KdTree::nearest(const double* q, double* distance) const {
  std::uint32_t idx = 0;
  double d2 = 0.0;
  std::size_t n = 0;
  impl_->index->knn(q, 1, &idx, &d2, n);
  if (distance) *distance = std::sqrt(d2);
  return idx;
}

std::size_t KdTree::knn(const double* q, std::size_t k, std::uint32_t* index, double* distance) const {
  std::size_t n = 0;
  impl_->index->knn(q, k, index, distance, n);
  for (std::size_t i = 0; i < n; ++i) distance[i] = std::sqrt(distance[i]);
  return n;
}

void KdTree::within(const double* q, double radius, std::vector<Neighbour>& out) const {
  impl_->index->within(q, radius * radius, out);
  for (auto& f : out) f.second = std::sqrt(f.second);
}

std::uint32_t KdTree::nearest(const Pose& q, double* distance) const {
  double pt[kMaxCoords];
  embed(q, pt);
  return nearest(pt, distance);
}

std::vector<Neighbour> KdTree::knn(const Pose& q, std::size_t k) const {
  double pt[kMaxCoords];
  embed(q, pt);
  std::vector<std::uint32_t> idx(k);
  std::vector<double> d(k);
  const std::size_t n = knn(pt, k, idx.data(), d.data());
  std::vector<Neighbour> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {idx[i], d[i]};
  return out;
}

std::vector<Neighbour> KdTree::within(const Pose& q, double radius) const {
  double pt[kMaxCoords];
  embed(q, pt);
  std::vector<Neighbour> found;
  within(pt, radius, found);
  std::sort(found.begin(), found.end(), [](const Neighbour& a, const Neighbour& b) {
    return a.second != b.second ? a.second < b.second : a.first < b.first;
  });
  return found;
}

}  // namespace cmdp
