#include "cmdp/geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace cmdp;

namespace {
Polygon square(double x0, double y0, double side) {
  return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
}
}  // namespace

TEST(Geometry, AcceptsConvexPolygonsOfEitherWinding) {
  Polygon ccw = square(0, 0, 1);
  Polygon cw(ccw.rbegin(), ccw.rend());
  EXPECT_FALSE(polygon_problem(ccw));
  EXPECT_FALSE(polygon_problem(cw));
  EXPECT_GT(signed_area(counter_clockwise(cw)), 0.0);
  EXPECT_DOUBLE_EQ(signed_area(counter_clockwise(cw)), 1.0);
}

TEST(Geometry, RejectsWhatBox2DCannotTake) {
  EXPECT_NE(polygon_problem({{0, 0}, {1, 0}})->find("at least 3"), std::string::npos);
  Polygon nine;
  for (int i = 0; i < 9; ++i) nine.push_back({std::cos(i * 2 * M_PI / 9), std::sin(i * 2 * M_PI / 9)});
  EXPECT_NE(polygon_problem(nine)->find("at most 8"), std::string::npos);
  EXPECT_NE(polygon_problem({{0, 0}, {2, 0}, {1, 0.5}, {2, 1}, {0, 1}})->find("concave"), std::string::npos);
  EXPECT_NE(polygon_problem({{0, 0}, {1, 1}, {1, 0}, {0, 1}})->find("self-intersecting"), std::string::npos);
  EXPECT_NE(polygon_problem(square(0, 0, 0.01))->find("too small"), std::string::npos);
  EXPECT_NE(polygon_problem({{0, 0}, {1, 0}, {2, 0}, {1, 1}})->find("collinear"), std::string::npos);
  // A pentagram turns the same way at every vertex: only the crossing test catches it.
  Polygon star;
  for (int i = 0; i < 5; ++i) star.push_back({std::cos(i * 4 * M_PI / 5), std::sin(i * 4 * M_PI / 5)});
  EXPECT_NE(polygon_problem(star)->find("self-intersecting"), std::string::npos);
}

TEST(Geometry, SeparationIsExactDepthWhenOverlappingAndBoundWhenApart) {
  EXPECT_NEAR(sat_separation(square(0, 0, 1), square(1.5, 0, 1)), 0.5, 1e-12);
  EXPECT_NEAR(sat_separation(square(0, 0, 1), square(0.9, 0.2, 1)), -0.1, 1e-12);
  EXPECT_NEAR(sat_separation(square(0, 0, 1), square(0.3, 0.3, 0.2)), -0.5, 1e-12);  // contained: out through the nearest side
  // Diagonal offset: the true distance is sqrt(0.5), the axis bound is 0.5.
  const double s = sat_separation(square(0, 0, 1), square(1.5, 1.5, 1));
  EXPECT_LE(s, std::sqrt(0.5) + 1e-12);
  EXPECT_GT(s, 0.0);
}

TEST(Geometry, PlaceRotatesAboutTheOrigin) {
  const Polygon p = place({{1, 0}, {0, 1}, {-1, 0}}, Pose{2, 3, M_PI / 2});
  EXPECT_NEAR(p[0].x, 2, 1e-12);
  EXPECT_NEAR(p[0].y, 4, 1e-12);
  EXPECT_NEAR(p[1].x, 1, 1e-12);
  EXPECT_NEAR(p[1].y, 3, 1e-12);
}

namespace {
Solid cuboid(Vec3 lo, Vec3 hi) {
  Solid s;
  for (int k = 0; k < 8; ++k) s.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
  return s;
}
}  // namespace

// Axis-aligned boxes overlap exactly when their intervals do on every axis: GJK must agree at every
// offset on a grid that crosses each face, edge and corner (touching offsets left out).
TEST(Geometry, SolidsOverlapAsAxisAlignedBoxesDo) {
  const Solid a = cuboid({-0.5, -0.3, -0.2}, {0.5, 0.3, 0.2});
  int overlapping = 0, apart = 0;
  for (double x = -1.3; x <= 1.3; x += 0.1)
    for (double y = -0.9; y <= 0.9; y += 0.1)
      for (double z = -0.7; z <= 0.7; z += 0.1) {
        const Vec3 h{0.25, 0.2, 0.15};
        const Vec3 lo{x - h.x, y - h.y, z - h.z}, hi{x + h.x, y + h.y, z + h.z};
        const auto gap = [](double l, double u, double L, double U) { return std::max(l - U, L - u); };
        const double g = std::max({gap(lo.x, hi.x, -0.5, 0.5), gap(lo.y, hi.y, -0.3, 0.3), gap(lo.z, hi.z, -0.2, 0.2)});
        if (std::abs(g) < 1e-6) continue;
        const bool expected = g < 0;
        EXPECT_EQ(solids_overlap(a, cuboid(lo, hi)), expected) << x << " " << y << " " << z;
        EXPECT_EQ(solids_overlap(cuboid(lo, hi), a), expected) << x << " " << y << " " << z;
        (expected ? overlapping : apart)++;
      }
  EXPECT_GT(overlapping, 800);
  EXPECT_GT(apart, 1000);
}

TEST(Geometry, SolidsOverlapForPointsTetrahedraAndContainment) {
  const Solid cube = cuboid({0, 0, 0}, {1, 1, 1});
  EXPECT_TRUE(solids_overlap(cube, {{0.5, 0.5, 0.5}}));   // a point inside
  EXPECT_FALSE(solids_overlap(cube, {{1.5, 0.5, 0.5}}));  // and outside
  EXPECT_TRUE(solids_overlap(cube, cuboid({0.4, 0.4, 0.4}, {0.6, 0.6, 0.6})));  // contained
  EXPECT_TRUE(solids_overlap(cuboid({-5, -5, -5}, {5, 5, 5}), cube));           // containing
  // A tetrahedron whose corner dips 0.01 through the cube's top face, then lifted 0.02 above it.
  const Solid tip = {{0.5, 0.5, 0.99}, {0.0, 0.0, 2.0}, {1.5, 0.0, 2.0}, {0.5, 1.5, 2.0}};
  EXPECT_TRUE(solids_overlap(cube, tip));
  Solid lifted = tip;
  for (Vec3& p : lifted) p.z += 0.02;
  EXPECT_FALSE(solids_overlap(cube, lifted));
  // Edge against edge: two long bars crossing at right angles, 0.01 apart and then 0.01 into each other.
  const Solid bar = cuboid({-2, -0.05, -0.05}, {2, 0.05, 0.05});
  const auto crossing = [](double dz) {
    Solid s;
    for (const Vec3& p : cuboid({-0.05, -2, -0.05}, {0.05, 2, 0.05})) {
      const double r = std::sqrt(0.5);  // turned 45 degrees about y: an edge meets the bar's top edge
      s.push_back({r * (p.x + p.z), p.y, r * (p.z - p.x) + 0.05 + 0.05 * std::sqrt(2.0) + dz});
    }
    return s;
  };
  EXPECT_FALSE(solids_overlap(bar, crossing(0.01)));
  EXPECT_TRUE(solids_overlap(bar, crossing(-0.01)));
  EXPECT_FALSE(solids_overlap(cube, {}));
}
