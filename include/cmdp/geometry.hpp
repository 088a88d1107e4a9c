#pragma once
// Planar convex polygons: validation before Box2D sees them, placement, and overlap depth; and
// whether two convex solids (SE3) overlap.
#include <optional>
#include <string>
#include <vector>

#include "cmdp/pose.hpp"

namespace cmdp {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

using Polygon = std::vector<Vec2>;  // convex, counter-clockwise once validated

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// A convex solid of an SE3 scene: the convex hull of its points (boxes and prisms become theirs).
using Solid = std::vector<Vec3>;

// Limits that keep polygons inside what Box2D 2.4.1 handles without asserting or degenerating.
constexpr int kMaxPolygonVertices = 8;     // b2_maxPolygonVertices
constexpr double kMinPolygonEdge = 0.02;   // 2 x b2_polygonRadius: shorter edges are mostly skin
constexpr double kMinPolygonArea = 1e-3;

double signed_area(const Polygon& p);  // > 0 for counter-clockwise

// Why p cannot be used as a convex polygon, or nothing if it can. Either winding is accepted.
std::optional<std::string> polygon_problem(const Polygon& p);

// Counter-clockwise copy of a polygon that passed polygon_problem().
Polygon counter_clockwise(Polygon p);

// Body-frame polygon placed at a pose.
Polygon place(const Polygon& local, const Pose& pose);
// The same into `out`, reusing its storage (no allocation once it has the capacity): for hot loops.
void place_into(const Polygon& local, const Pose& pose, Polygon& out);

// Largest separation of two convex counter-clockwise polygons along the edge normals of either
// (separating-axis theorem). Negative = overlap, and then -value is the exact penetration depth;
// positive = separated, and then it is a lower bound of the distance.
double sat_separation(const Polygon& a, const Polygon& b);

// Whether the convex hulls of two point sets overlap: GJK (Gilbert, Johnson, Keerthi 1988) on their
// Minkowski difference, answering as soon as a separating direction or an enclosing tetrahedron is
// found. Hulls that only touch count as apart (either answer is within rounding of the other).
bool solids_overlap(const Solid& a, const Solid& b);

}  // namespace cmdp
