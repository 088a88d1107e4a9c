#include "cmdp/geometry.hpp"

#include <gtest/gtest.h>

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
