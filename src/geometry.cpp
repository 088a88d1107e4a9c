#include "cmdp/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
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

namespace {

Vec3 negated(const Vec3& a) { return {-a.x, -a.y, -a.z}; }

const Vec3& farthest(const Solid& s, const Vec3& d) {
  std::size_t best = 0;
  double far = dot(s[0], d);
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double v = dot(s[i], d);
    if (v > far) far = v, best = i;
  }
  return s[best];
}

// The GJK simplex: points of the Minkowski difference a - b, the newest last. Each step keeps the
// feature nearest the origin and sets the next search direction towards it.
struct Simplex {
  Vec3 p[4];
  int n = 0;
  void set(std::initializer_list<Vec3> pts) {
    n = 0;
    for (const Vec3& q : pts) p[n++] = q;
  }
};

void edge_step(Simplex& s, Vec3& d) {  // s = [b, a]
  const Vec3 a = s.p[1], b = s.p[0], ab = sub(b, a), ao = negated(a);
  if (dot(ab, ao) > 0) d = cross(cross(ab, ao), ab);
  else s.set({a}), d = ao;
}

void triangle_step(Simplex& s, Vec3& d) {  // s = [c, b, a]
  const Vec3 a = s.p[2], b = s.p[1], c = s.p[0];
  const Vec3 ab = sub(b, a), ac = sub(c, a), ao = negated(a), abc = cross(ab, ac);
  if (dot(cross(abc, ac), ao) > 0) {  // beyond edge ac
    if (dot(ac, ao) > 0) s.set({c, a}), d = cross(cross(ac, ao), ac);
    else s.set({b, a}), edge_step(s, d);
  } else if (dot(cross(ab, abc), ao) > 0) {  // beyond edge ab
    s.set({b, a});
    edge_step(s, d);
  } else if (dot(abc, ao) > 0) {
    d = abc;
  } else {
    s.set({b, c, a});
    d = negated(abc);
  }
}

// s = [d, c, b, a]: true when the tetrahedron holds the origin; else the face it is beyond.
bool tetrahedron_step(Simplex& s, Vec3& d) {
  const Vec3 a = s.p[3], b = s.p[2], c = s.p[1], e = s.p[0], ao = negated(a);
  const Vec3 faces[3][3] = {{c, b, e}, {e, c, b}, {b, e, c}};  // (p, q, opposite): the faces through a
  for (const auto& f : faces) {
    Vec3 n = cross(sub(f[0], a), sub(f[1], a));
    if (dot(n, sub(f[2], a)) > 0) n = negated(n);  // outward
    if (dot(n, ao) > 0) {
      s.set({f[0], f[1], a});
      triangle_step(s, d);
      return false;
    }
  }
  return true;
}

}  // namespace

bool solids_overlap(const Solid& a, const Solid& b) {
  if (a.empty() || b.empty()) return false;
  const auto support = [&](const Vec3& d) { return sub(farthest(a, d), farthest(b, negated(d))); };
  double scale = 0.0;  // for the tolerance of "no progress"
  for (const Solid* s : {&a, &b})
    for (const Vec3& p : *s) scale = std::max(scale, std::abs(p.x) + std::abs(p.y) + std::abs(p.z));
  const double eps = 1e-12 * std::max(scale, 1.0);
  Vec3 d = sub(a[0], b[0]);
  if (dot(d, d) == 0.0) d = {1.0, 0.0, 0.0};
  Simplex s;
  s.set({support(d)});
  d = negated(s.p[0]);
  for (int iteration = 0; iteration < 128; ++iteration) {
    const double len = std::sqrt(dot(d, d));
    if (len <= eps) return true;  // the origin is on the simplex: touching at most by rounding
    const Vec3 p = support(d);
    if (dot(p, d) <= eps * len) return false;  // d separates
    s.p[s.n++] = p;
    if (s.n == 2) edge_step(s, d);
    else if (s.n == 3) triangle_step(s, d);
    else if (tetrahedron_step(s, d)) return true;
  }
  return false;  // cycling between support points: the origin on the boundary, touching
}

}  // namespace cmdp
