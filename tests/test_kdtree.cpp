#include "cmdp/nn/kdtree.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "cmdp/rng.hpp"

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
    const KdTree tree(states, w);
    CounterRng rng(2, Stream::Validation);
    for (int q = 0; q < 500; ++q) {
      const Pose p{rng.uniform(-2.5, 2.5), rng.uniform(-0.5, 3.5), rng.uniform(-1.2, 1.2)};
      std::size_t best = 0;
      for (std::size_t i = 1; i < states.size(); ++i)
        if (distance(p, states[i], w) < distance(p, states[best], w)) best = i;
      double d = -1;
      const std::uint32_t got = tree.nearest(p, &d);
      EXPECT_NEAR(distance(p, states[got], w), distance(p, states[best], w), 1e-12) << w;
      EXPECT_NEAR(d, distance(p, states[best], w), 1e-9);
    }
  }
}

TEST(KdTree, KnnAndRadiusMatchBruteForce) {
  const auto states = random_states(2000, 3);
  const double w = 0.5;
  const KdTree tree(states, w);
  CounterRng rng(4, Stream::Validation);
  for (int q = 0; q < 100; ++q) {
    const Pose p{rng.uniform(-2, 2), rng.uniform(0, 3), rng.uniform(-1, 1)};
    std::vector<double> all;
    for (const auto& s : states) all.push_back(distance(p, s, w));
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
