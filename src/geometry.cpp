#include "cmdp/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "cmdp/space/se2.hpp"

namespace cmdp {

using se2::kTheta;  // SE2 coordinates of poses and twists (x, y, theta), (vx, vy, omega)
using se2::kX;
using se2::kY;
namespace {

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Proper or touching intersection of segments pq and rs.
bool segments_intersect(const Vec2& p, const Vec2& q, const Vec2& r, const Vec2& s) {
  const double d1 = cross(r, s, p), d2 = cross(r, s, q), d3 = cross(p, q, r), d4 = cross(p, q, s);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on_segment = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
           c.y <= std::max(a.y, b.y);
  };
  return (d1 == 0 && on_segment(r, s, p)) || (d2 == 0 && on_segment(r, s, q)) ||
         (d3 == 0 && on_segment(p, q, r)) || (d4 == 0 && on_segment(p, q, s));
}

// Max over a's edges of the min over b's vertices of the signed distance to that edge's line.
double max_edge_separation(const Polygon& a, const Polygon& b) {
  double best = -std::numeric_limits<double>::infinity();
  const size_t n = a.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = a[i];
    const Vec2& q = a[(i + 1) % n];
    double nx = q.y - p.y, ny = p.x - q.x;  // outward normal of a counter-clockwise polygon
    const double len = std::hypot(nx, ny);
    nx /= len;
    ny /= len;
    double worst = std::numeric_limits<double>::infinity();
    for (const Vec2& v : b) worst = std::min(worst, nx * (v.x - p.x) + ny * (v.y - p.y));
    best = std::max(best, worst);
  }
  return best;
}

}  // namespace

double signed_area(const Polygon& p) {
  double a = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return 0.5 * a;
}

std::optional<std::string> polygon_problem(const Polygon& p) {
  std::ostringstream why;
  const int n = static_cast<int>(p.size());
  if (n < 3) {
    why << "has " << n << " vertices; a polygon needs at least 3";
    return why.str();
  }
  if (n > kMaxPolygonVertices) {
    why << "has " << n << " vertices; Box2D allows at most " << kMaxPolygonVertices
        << " (split it into convex pieces)";
    return why.str();
  }
  for (int i = 0; i < n; ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len < kMinPolygonEdge) {
      why << "is too small for Box2D: edge from vertex " << i + 1 << " to vertex " << (i + 1) % n + 1 << " is "
          << len << " long, the minimum is " << kMinPolygonEdge;
      return why.str();
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segments_intersect(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) {
        why << "is self-intersecting: edge " << i + 1 << " crosses edge " << j + 1;
        return why.str();
      }
    }
  }
  const double area = signed_area(p);
  const double orientation = area > 0 ? 1.0 : -1.0;
  for (int i = 0; i < n; ++i) {
    const double turn = orientation * cross(p[(i + n - 1) % n], p[i], p[(i + 1) % n]);
    const double scale = 1e-9 * (1.0 + std::abs(area));
    if (std::abs(turn) <= scale) {
      why << "has collinear vertices around vertex " << i + 1 << " (remove it)";
      return why.str();
    }
    if (turn < 0) {
      why << "is concave at vertex " << i + 1 << " (split it into convex pieces)";
      return why.str();
    }
  }
  if (std::abs(area) < kMinPolygonArea) {
    why << "is too small for Box2D: area " << std::abs(area) << ", the minimum is " << kMinPolygonArea;
    return why.str();
  }
  return std::nullopt;
}

Polygon counter_clockwise(Polygon p) {
  if (signed_area(p) < 0) std::reverse(p.begin(), p.end());
  return p;
}

void place_into(const Polygon& local, const Pose& pose, Polygon& out) {
  const double c = std::cos(pose[kTheta]), s = std::sin(pose[kTheta]);
  out.resize(local.size());
  for (size_t i = 0; i < local.size(); ++i) {
    const Vec2& v = local[i];
    out[i] = {pose[kX] + c * v.x - s * v.y, pose[kY] + s * v.x + c * v.y};
  }
}

Polygon place(const Polygon& local, const Pose& pose) {
  Polygon out;
  place_into(local, pose, out);
  return out;
}

double sat_separation(const Polygon& a, const Polygon& b) {
  return std::max(max_edge_separation(a, b), max_edge_separation(b, a));
}

}  // namespace cmdp
