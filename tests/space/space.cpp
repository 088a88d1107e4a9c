// The state-space interface's SE2 implementation and the action lattices.
#include <gtest/gtest.h>

#include <cmath>

#include "cmdp/mdp/actions.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/space/se2.hpp"

using namespace cmdp;
using namespace cmdp::se2;  // kX, kY, kTheta

namespace {
bool has(const std::vector<Twist>& a, Twist t) {
  const double n = t.norm();
  for (const auto& u : a) {
    bool same = true;
    for (int i = 0; i < kMaxCoords; ++i) same = same && std::abs(u[i] - t[i] / n) < 1e-12;
    if (same) return true;
  }
  return false;
}

Pose random_pose(CounterRng& rng) { return {rng.uniform(-2, 2), rng.uniform(0, 3), rng.uniform(-1, 1)}; }
}  // namespace

TEST(ActionLattice, Se2DefaultHasTranslationsRotationsAndCombinations) {
  const auto a = Se2Space(0.5).actions(1);
  ASSERT_EQ(a.size(), 26u);
  for (const auto& u : a) EXPECT_NEAR(u.norm(), 1.0, 1e-12);
  for (Twist t : {Twist{1, 0, 0}, Twist{-1, 0, 0}, Twist{0, 1, 0}, Twist{0, -1, 0}}) EXPECT_TRUE(has(a, t));
  EXPECT_TRUE(has(a, {0, 0, 1}));
  EXPECT_TRUE(has(a, {0, 0, -1}));
  EXPECT_TRUE(has(a, {1, -1, 0}));
  EXPECT_TRUE(has(a, {0, -1, 1}));
  EXPECT_TRUE(has(a, {-1, -1, 1}));
  for (const auto& u : a) EXPECT_TRUE(has(a, {-u[kX], -u[kY], -u[kTheta]})) << "symmetric";
}

TEST(ActionLattice, ResolutionAndDimensionSetTheCount) {
  EXPECT_EQ(lattice_directions(3, 2).size(), 98u);
  EXPECT_EQ(lattice_directions(3, 3).size(), 218u);
  EXPECT_EQ(lattice_directions(2, 1).size(), 8u);  // the compass directions
  EXPECT_EQ(lattice_directions(6, 1).size(), 728u);
  EXPECT_THROW(lattice_directions(3, 0), std::invalid_argument);
  EXPECT_THROW(lattice_directions(0, 1), std::invalid_argument);
}

// The order is part of every digest: lexicographic, first component slowest.
TEST(ActionLattice, OrderIsLexicographic) {
  const auto a = lattice_directions(3, 1);
  std::size_t k = 0;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int l = -1; l <= 1; ++l) {
        if (i == 0 && j == 0 && l == 0) continue;
        const double n = std::sqrt(double(i * i + j * j + l * l));
        ASSERT_LT(k, a.size());
        EXPECT_EQ(a[k][0], i / n);
        EXPECT_EQ(a[k][1], j / n);
        EXPECT_EQ(a[k][2], l / n);
        ++k;
      }
}

TEST(Se2Space, DistanceIsTheEmbeddingsEuclideanDistance) {
  const Se2Space space(0.5);
  CounterRng rng(1, Stream::Validation);
  for (int t = 0; t < 200; ++t) {
    const Pose a = random_pose(rng), b = random_pose(rng);
    double ea[kMaxCoords], eb[kMaxCoords], d[kMaxCoords];
    space.embed(a, ea);
    space.embed(b, eb);
    space.displacement(a, b, d);
    const double e = std::hypot(ea[0] - eb[0], ea[1] - eb[1], ea[2] - eb[2]);
    EXPECT_NEAR(space.distance(a, b), e, 1e-12);
    EXPECT_NEAR(std::hypot(d[0], d[1], d[2]), e, 1e-12);
    EXPECT_EQ(space.distance(a, b), space.distance(b, a));
    // The angle counts with weight w in the planning metric, fully in the command distance.
    EXPECT_NEAR(space.distance(a, b),
                std::sqrt(std::pow(a[kX] - b[kX], 2) + std::pow(a[kY] - b[kY], 2) + std::pow(0.5 * (a[kTheta] - b[kTheta]), 2)),
                1e-12);
    EXPECT_NEAR(space.command_distance(a, b),
                std::sqrt(std::pow(a[kX] - b[kX], 2) + std::pow(a[kY] - b[kY], 2) + std::pow(a[kTheta] - b[kTheta], 2)),
                1e-12);
  }
}

TEST(Se2Space, FeedbackIsTheUnitCommandAlongTheInterpolatedLine) {
  const Se2Space space(0.5);
  CounterRng rng(2, Stream::Validation);
  for (int t = 0; t < 200; ++t) {
    const Pose a = random_pose(rng), b = random_pose(rng);
    const Twist u = space.feedback(a, b);
    EXPECT_NEAR(u.norm(), 1.0, 1e-12);
    // Flying u for the command distance lands on b; halfway is the interpolation's midpoint.
    const double L = space.command_distance(a, b);
    const Pose end = space.integrate(a, u, L), mid = space.integrate(a, u, L / 2), half = space.interpolate(a, b, 0.5);
    EXPECT_LT(space.distance(end, b), 1e-12);
    EXPECT_LT(space.distance(mid, half), 1e-12);
    EXPECT_LT(space.distance(space.interpolate(a, b, 0.0), a), 1e-15);
    // No point of a body of radius r moves farther than the sweep bound.
    const double r = 0.3, c = std::cos(a[kTheta]) * r, s = std::sin(a[kTheta]) * r;
    const double cb = std::cos(b[kTheta]) * r, sb = std::sin(b[kTheta]) * r;
    EXPECT_LE(std::hypot(b[kX] + cb - a[kX] - c, b[kY] + sb - a[kY] - s), space.sweep_bound(a, b, r) + 1e-12);
  }
  EXPECT_EQ(space.feedback(Pose{1, 2, 3}, Pose{1, 2, 3}).norm(), 0.0);
}

TEST(Se2Space, SamplesStayInTheRegionAndRegionDistanceBoundsFromBelow) {
  const Se2Space space(0.5);
  Region r = space.region("box");
  r.axis[kX] = {-0.2, 0.1};
  r.axis[kY] = {1.0, 1.5};
  r.axis[kTheta] = {-0.1, 0.3};
  CounterRng rng(3, Stream::Validation);
  for (int t = 0; t < 500; ++t) {
    const Pose p = space.sample(r, rng);
    EXPECT_TRUE(r.contains(p));
    EXPECT_EQ(space.command_distance(r, p), 0.0);
    const Pose q = random_pose(rng);
    EXPECT_LE(space.command_distance(r, q), space.command_distance(q, p) + 1e-12);
  }
  EXPECT_THROW(Se2Space(0.0), std::invalid_argument);
  EXPECT_STREQ(space.axis_name(kTheta), "theta");
  EXPECT_STREQ(space.twist_name(kTheta), "omega");
}
