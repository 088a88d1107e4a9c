#include "cmdp/nn/kdtree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cmdp/rng.hpp"
#include "cmdp/space/se2.hpp"

using namespace cmdp;

namespace {
std::vector<Pose> random_states(std::size_t n, std::uint64_t seed) {
  CounterRng rng(seed, Stream::Validation);
  std::vector<Pose> s(n);
  for (auto& p : s) p = {rng.uniform(-2, 2), rng.uniform(0, 3), rng.uniform(-1, 1)};
  return s;
}
}  // namespace

TEST(KdTree, NearestMatchesBruteForceInTheWeightedMetric) {
  for (double w : {0.25, 1.0, 3.0}) {
    const auto states = random_states(3000, 1);
    const auto space = std::make_shared<Se2Space>(w);
    const KdTree tree(states, space);
    CounterRng rng(2, Stream::Validation);
    for (int q = 0; q < 500; ++q) {
      const Pose p{rng.uniform(-2.5, 2.5), rng.uniform(-0.5, 3.5), rng.uniform(-1.2, 1.2)};
      std::size_t best = 0;
      for (std::size_t i = 1; i < states.size(); ++i)
        if (space->distance(p, states[i]) < space->distance(p, states[best])) best = i;
      double d = -1;
      const std::uint32_t got = tree.nearest(p, &d);
      EXPECT_NEAR(space->distance(p, states[got]), space->distance(p, states[best]), 1e-12) << w;
      EXPECT_NEAR(d, space->distance(p, states[best]), 1e-9);
    }
  }
}

TEST(KdTree, KnnAndRadiusMatchBruteForce) {
  const auto states = random_states(2000, 3);
  const double w = 0.5;
  const auto space = std::make_shared<Se2Space>(w);
  const KdTree tree(states, space);
  CounterRng rng(4, Stream::Validation);
  for (int q = 0; q < 100; ++q) {
    const Pose p{rng.uniform(-2, 2), rng.uniform(0, 3), rng.uniform(-1, 1)};
    std::vector<double> all;
    for (const auto& s : states) all.push_back(space->distance(p, s));
    std::vector<double> sorted = all;
    std::sort(sorted.begin(), sorted.end());

    const auto knn = tree.knn(p, 7);
    ASSERT_EQ(knn.size(), 7u);
    for (std::size_t k = 0; k < knn.size(); ++k) EXPECT_NEAR(knn[k].second, sorted[k], 1e-9);

    const double r = 0.3;
    const auto within = tree.within(p, r);
    const auto expected = std::count_if(all.begin(), all.end(), [&](double d) { return d <= r; });
    EXPECT_EQ(static_cast<long>(within.size()), expected);
    for (std::size_t k = 1; k < within.size(); ++k) EXPECT_LE(within[k - 1].second, within[k].second);
    for (const auto& m : within) EXPECT_NEAR(m.second, all[m.first], 1e-9);
  }
}

// The tree is generic in the dimension (a state space supplies the points): 2, 6 (fixed at compile
// time) and 7 (dynamic) against brute force, and pose queries only on a tree made from poses.
TEST(KdTree, AnyDimensionMatchesBruteForce) {
  for (int dim : {2, 6, 7}) {
    CounterRng rng(10 + dim, Stream::Validation);
    const std::size_t n = 1500;
    std::vector<double> points(n * dim);
    for (double& v : points) v = rng.uniform(-1, 1);
    const KdTree tree(points, dim);
    ASSERT_EQ(tree.size(), n);
    std::vector<double> q(dim);
    for (int trial = 0; trial < 50; ++trial) {
      for (double& v : q) v = rng.uniform(-1.2, 1.2);
      std::vector<double> all(n);
      for (std::size_t i = 0; i < n; ++i) {
        double d2 = 0.0;
        for (int d = 0; d < dim; ++d) d2 += (q[d] - points[i * dim + d]) * (q[d] - points[i * dim + d]);
        all[i] = std::sqrt(d2);
      }
      std::vector<double> sorted = all;
      std::sort(sorted.begin(), sorted.end());
      std::uint32_t index[5];
      double dist[5];
      ASSERT_EQ(tree.knn(q.data(), 5, index, dist), 5u);
      for (int k = 0; k < 5; ++k) {
        EXPECT_NEAR(dist[k], sorted[k], 1e-12) << dim;
        EXPECT_NEAR(all[index[k]], sorted[k], 1e-12) << dim;
      }
      double d0 = 0.0;
      EXPECT_EQ(tree.nearest(q.data(), &d0), index[0]);
      std::vector<Neighbour> within;
      tree.within(q.data(), 0.5 * (sorted[9] + sorted[10]), within);
      EXPECT_EQ(within.size(), 10u) << dim;
    }
    EXPECT_THROW(tree.nearest(Pose{}), std::logic_error);
  }
  EXPECT_THROW(KdTree(std::vector<double>(7), 3), std::invalid_argument);
}
