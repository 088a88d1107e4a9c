// The SE3 state space (issue 14): its rotations against Eigen's, the metric and its embedding, the
// feedback law's flights, interpolation, Haar sampling in orientation regions, the action set.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>

#include "cmdp/nn/kdtree.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/space/se3.hpp"

using namespace cmdp;
using namespace cmdp::se3;

namespace {

Eigen::Matrix3d rotation(const Pose& p) {
  const Eigen::Vector3d r(p[kRx], p[kRy], p[kRz]);
  if (r.norm() == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
}

// Angle of the rotation between two orientations (Eigen's, the ground truth).
double angle_between(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(rotation(b) * rotation(a).transpose()).angle();
}

// A pose within the space's scenes: position in a box, orientation within pi/2 of the frame.
Pose random_pose(CounterRng& rng) {
  Pose p;
  for (int i = 0; i < 3; ++i) p[i] = rng.uniform(-1, 1);
  double r[3], n = 0;
  for (double& c : r) {
    c = rng.normal();
    n += c * c;
  }
  const double angle = rng.uniform(0, kMaxAngle);
  for (int i = 0; i < 3; ++i) p[3 + i] = angle * r[i] / std::sqrt(n);
  return p;
}

}  // namespace

TEST(Se3Space, RotationsAgreeWithEigen) {
  CounterRng rng(1, Stream::Simulate);
  for (int k = 0; k < 200; ++k) {
    const Pose a = random_pose(rng), b = random_pose(rng);
    const Quat q = quat_from_rotvec(&a.q[kRx]);
    const Eigen::Quaterniond e(rotation(a));
    EXPECT_NEAR(std::abs(q[0] * e.w() + q[1] * e.x() + q[2] * e.y() + q[3] * e.z()), 1.0, 1e-12);
    double back[3];
    rotvec_from_quat(q, back);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], a[kRx + i], 1e-12);
    double phi[3];
    relative_rotvec(a, b, phi);
    const Eigen::AngleAxisd rel(rotation(b) * rotation(a).transpose());
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(phi[i], rel.angle() * rel.axis()[i], 1e-9);
  }
  // Tiny angles keep their digits (no 0/0, no cancellation).
  const double tiny[3] = {1e-12, -2e-12, 3e-12};
  double back[3];
  rotvec_from_quat(quat_from_rotvec(tiny), back);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], tiny[i], 1e-24);
}

TEST(Se3Space, MetricIsTheEmbeddingsAndTheWeightedAngle) {
  const Se3Space space(0.5);
  CounterRng rng(2, Stream::Simulate);
  for (int k = 0; k < 200; ++k) {
    const Pose a = random_pose(rng), b = random_pose(rng);
    double ea[7], eb[7], d[7], s = 0;
    space.embed(a, ea);
    space.embed(b, eb);
    space.displacement(a, b, d);
    for (int i = 0; i < 7; ++i) {
      s += (ea[i] - eb[i]) * (ea[i] - eb[i]);
      EXPECT_NEAR(d[i], eb[i] - ea[i], 1e-15);
    }
    EXPECT_NEAR(space.distance(a, b), std::sqrt(s), 1e-12);
    EXPECT_DOUBLE_EQ(space.distance(a, b), space.distance(b, a));
    // d^2 = |dp|^2 + (4 w sin(theta / 4))^2, and the rotation term is w theta within 2.6% up to pi/2
    // of difference (relative angles up to pi in the scenes' orientations).
    const double theta = angle_between(a, b);
    double dp2 = 0;
    for (int i = 0; i < 3; ++i) dp2 += (a[i] - b[i]) * (a[i] - b[i]);
    const double rot = 4 * 0.5 * std::sin(theta / 4);
    EXPECT_NEAR(space.distance(a, b), std::sqrt(dp2 + rot * rot), 1e-9);
    if (theta <= kMaxAngle) EXPECT_GE(rot, 0.5 * theta * (1 - 0.026));
  }
  EXPECT_EQ(space.distance(random_pose(rng), random_pose(rng)) > 0, true);
  const Pose p = random_pose(rng);
  EXPECT_EQ(space.distance(p, p), 0.0);
}

TEST(Se3Space, KdTreeFindsTheMetricsNearest) {
  const auto space = std::make_shared<Se3Space>(0.5);
  CounterRng rng(3, Stream::Simulate);
  std::vector<Pose> states;
  for (int k = 0; k < 2000; ++k) states.push_back(random_pose(rng));
  const KdTree tree(states, space);
  for (int k = 0; k < 200; ++k) {
    const Pose q = random_pose(rng);
    std::size_t best = 0;
    for (std::size_t s = 1; s < states.size(); ++s)
      if (space->distance(q, states[s]) < space->distance(q, states[best])) best = s;
    EXPECT_EQ(tree.nearest(q), best);
  }
}

TEST(Se3Space, FeedbackFlightsLandWhereTheyAimAlongTheInterpolation) {
  const Se3Space space(0.5);
  CounterRng rng(4, Stream::Simulate);
  for (int k = 0; k < 200; ++k) {
    const Pose a = random_pose(rng), b = random_pose(rng);
    const Twist u = space.feedback(a, b);
    EXPECT_NEAR(u.norm(), 1.0, 1e-12);
    const double T = space.command_distance(a, b);
    // A unit command for command_distance seconds: a straight line in position, the geodesic in
    // rotation, ending at b.
    const Pose end = space.integrate(a, u, T);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(end[i], b[i], 1e-9) << i;
    EXPECT_NEAR(angle_between(end, b), 0.0, 1e-7);
    for (double t : {0.0, 0.25, 0.5, 1.0}) {
      const Pose m = space.interpolate(a, b, t), f = space.integrate(a, u, t * T);
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(m[i], f[i], 1e-9);
      // Geodesic: the angle from a grows linearly.
      EXPECT_NEAR(angle_between(a, m), t * angle_between(a, b), 1e-9);
    }
    EXPECT_LE(space.sweep_bound(a, b, 0.0), T + 1e-12);
    // The region bound is a lower bound.
    Region g = space.region("g");
    for (int i = 0; i < 6; ++i) g.axis[i] = {b[i] - 0.05, b[i] + 0.05};
    EXPECT_LE(space.command_distance(g, a), T + 1e-12);
    EXPECT_EQ(space.command_distance(g, b), 0.0);
  }
  const Pose p = random_pose(rng);
  EXPECT_EQ(space.feedback(p, p).norm(), 0.0);
}

TEST(Se3Space, SamplesAreInTheRegionAndHaarUniformInOrientation) {
  const Se3Space space(0.5);
  Region r = space.region("r");
  r.axis[kX] = {-1, 1};
  r.axis[kY] = {0, 2};
  r.axis[kZ] = {0.5, 0.6};
  for (int i = kRx; i <= kRz; ++i) r.axis[i] = {-1.5, 1.5};  // wide, where Haar and plain differ most
  CounterRng rng(5, Stream::Sampling);
  const int n = 200000;
  int small = 0;
  for (int k = 0; k < n; ++k) {
    const Pose p = space.sample(r, rng);
    ASSERT_TRUE(r.contains(p));
    double t2 = 0;
    for (int i = kRx; i <= kRz; ++i) t2 += p[i] * p[i];
    small += std::sqrt(t2) < 1.0;
  }
  // The Haar measure's share of rotation angles below 1 within the box, by quadrature of its
  // density 2 (1 - cos t) / t^2 in rotation-vector coordinates; plain uniform rotation vectors would
  // give the ball's volume share instead.
  double in_ball = 0, total = 0, uniform_in_ball = 0, cells = 0;
  const int m = 60;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        const double x = -1.5 + 3.0 * (i + 0.5) / m, y = -1.5 + 3.0 * (j + 0.5) / m, z = -1.5 + 3.0 * (k + 0.5) / m;
        const double t = std::sqrt(x * x + y * y + z * z), dens = 2 * (1 - std::cos(t)) / (t * t);
        total += dens;
        cells += 1;
        if (t < 1.0) {
          in_ball += dens;
          uniform_in_ball += 1;
        }
      }
  const double expected = in_ball / total, plain = uniform_in_ball / cells, got = double(small) / n;
  const double sigma = std::sqrt(expected * (1 - expected) / n);
  EXPECT_NEAR(got, expected, 5 * sigma + 2e-3);
  EXPECT_GT(std::abs(got - plain), 10 * sigma) << "distinguishable from uniform rotation vectors";
  // Deterministic.
  CounterRng a(9, Stream::Sampling), b(9, Stream::Sampling);
  for (int k = 0; k < 100; ++k) {
    const Pose p = space.sample(r, a), q = space.sample(r, b);
    for (int i = 0; i < 6; ++i) ASSERT_EQ(p[i], q[i]);
  }
}

TEST(Se3Space, ActionsAreThirtyTwoUnitTwistsAndResolutionTwoIsLarger) {
  const Se3Space space(0.5);
  const auto a = space.actions(1);
  ASSERT_EQ(a.size(), 32u);
  int pure_rotations = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].norm(), 1.0, 1e-12);
    const bool turns = a[i][3] != 0 || a[i][4] != 0 || a[i][5] != 0;
    const bool moves = a[i][0] != 0 || a[i][1] != 0 || a[i][2] != 0;
    EXPECT_NE(turns, moves);
    pure_rotations += turns;
    for (std::size_t j = 0; j < i; ++j) {
      double d = 0;
      for (int c = 0; c < 6; ++c) d += std::abs(a[i][c] - a[j][c]);
      EXPECT_GT(d, 0.1) << "distinct";
    }
    bool opposite = false;  // symmetric: every action's reverse is an action
    for (const auto& b : a) {
      double d = 0;
      for (int c = 0; c < 6; ++c) d += std::abs(a[i][c] + b[c]);
      opposite = opposite || d < 1e-12;
    }
    EXPECT_TRUE(opposite);
  }
  EXPECT_EQ(pure_rotations, 6);
  EXPECT_EQ(space.actions(2).size(), 124u);
  EXPECT_EQ(space.translations().size(), 26u);
  EXPECT_THROW(space.actions(0), std::invalid_argument);
}

TEST(Se3Space, NamesItsAxes) {
  const Se3Space space(0.5);
  EXPECT_EQ(space.name(), "se3");
  EXPECT_STREQ(space.axis_name(kRz), "rz");
  EXPECT_STREQ(space.twist_name(3), "wx");
  EXPECT_THROW(Se3Space(0.0), std::invalid_argument);
}
