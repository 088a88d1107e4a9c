#include "cmdp/space/se2.hpp"

#include <cmath>
#include <stdexcept>

#include "cmdp/geometry.hpp"
#include "cmdp/mdp/actions.hpp"

namespace cmdp {
namespace {
double gap(const Interval& i, double v) { return v < i.lo ? i.lo - v : v > i.hi ? v - i.hi : 0.0; }
}  // namespace

using se2::kTheta;
using se2::kX;
using se2::kY;

Se2Space::Se2Space(double angular_weight) : w_(angular_weight) {
  if (!(angular_weight > 0.0) || !std::isfinite(angular_weight))
    throw std::invalid_argument("the angular weight must be positive and finite");
}

const char* Se2Space::axis_name(int i) const {
  static const char* const names[] = {"x", "y", "theta"};
  return names[i];
}

const char* Se2Space::twist_name(int i) const {
  static const char* const names[] = {"vx", "vy", "omega"};
  return names[i];
}

double Se2Space::distance(const Pose& a, const Pose& b) const {
  const double dx = a[kX] - b[kX], dy = a[kY] - b[kY], dt = w_ * (a[kTheta] - b[kTheta]);
  return std::sqrt(dx * dx + dy * dy + dt * dt);
}

void Se2Space::embed(const Pose& p, double* out) const {
  out[0] = p[kX];
  out[1] = p[kY];
  out[2] = w_ * p[kTheta];
}

void Se2Space::displacement(const Pose& from, const Pose& to, double* out) const {
  out[0] = to[kX] - from[kX];
  out[1] = to[kY] - from[kY];
  out[2] = w_ * (to[kTheta] - from[kTheta]);
}

Twist Se2Space::feedback(const Pose& from, const Pose& to) const {
  const Twist d{to[kX] - from[kX], to[kY] - from[kY], to[kTheta] - from[kTheta]};
  const double n = d.norm();
  if (n < 1e-12) return {};
  return {d[0] / n, d[1] / n, d[2] / n};
}

double Se2Space::command_distance(const Pose& a, const Pose& b) const {
  const double dx = a[kX] - b[kX], dy = a[kY] - b[kY], dt = a[kTheta] - b[kTheta];
  return std::sqrt(dx * dx + dy * dy + dt * dt);
}

double Se2Space::command_distance(const Region& g, const Pose& p) const {
  return std::hypot(gap(g.axis[kX], p[kX]), gap(g.axis[kY], p[kY]), gap(g.axis[kTheta], p[kTheta]));
}

Pose Se2Space::interpolate(const Pose& from, const Pose& to, double t) const {
  return {from[kX] + t * (to[kX] - from[kX]), from[kY] + t * (to[kY] - from[kY]),
          from[kTheta] + t * (to[kTheta] - from[kTheta])};
}

double Se2Space::sweep_bound(const Pose& from, const Pose& to, double radius) const {
  return std::hypot(to[kX] - from[kX], to[kY] - from[kY]) + radius * std::abs(to[kTheta] - from[kTheta]);
}

Pose Se2Space::integrate(const Pose& p, const Twist& v, double dt) const {
  return {p[kX] + v[0] * dt, p[kY] + v[1] * dt, p[kTheta] + v[2] * dt};
}

Pose Se2Space::sample(const Region& r, CounterRng& rng) const {
  const double x = rng.uniform(r.axis[kX].lo, r.axis[kX].hi);
  const double y = rng.uniform(r.axis[kY].lo, r.axis[kY].hi);
  const double t = rng.uniform(r.axis[kTheta].lo, r.axis[kTheta].hi);
  return {x, y, t};
}

std::vector<Twist> Se2Space::actions(int resolution) const { return lattice_directions(3, resolution); }

std::vector<Twist> Se2Space::translations() const {
  constexpr int kDirections = 72;
  std::vector<Twist> out;
  for (int k = 0; k < kDirections; ++k) {
    double c = std::cos(2 * M_PI * k / kDirections), s = std::sin(2 * M_PI * k / kDirections);
    if (k % (kDirections / 4) == 0) {  // the axes exactly (cos 90 degrees is 6e-17 in doubles)
      const int q = k / (kDirections / 4);
      c = q == 0 ? 1.0 : q == 2 ? -1.0 : 0.0;
      s = q == 1 ? 1.0 : q == 3 ? -1.0 : 0.0;
    }
    out.push_back({c, s, 0.0});
  }
  return out;
}

double Se2Space::coordinate_limit(int axis) const { return axis == kTheta ? 100.0 : 1000.0; }

Pose Se2Space::fixture_pose(const Pose& c, double dx, double dy, double angle) const {
  // Turned about c, then shifted: q -> R (q - c) + c + d.
  const double cs = std::cos(angle), sn = std::sin(angle);
  Pose f;
  f[kX] = c[kX] + dx - (cs * c[kX] - sn * c[kY]);
  f[kY] = c[kY] + dy - (sn * c[kX] + cs * c[kY]);
  f[kTheta] = angle;
  return f;
}

Pose Se2Space::to_fixture_frame(const Pose& f, const Pose& pose) const {
  // p in the world is R^T (p - f) in the scene's frame, its angle less the fixture's.
  Pose q = pose;
  const double c = std::cos(f[kTheta]), s = std::sin(f[kTheta]);
  const double dx = pose[kX] - f[kX], dy = pose[kY] - f[kY];
  q[kX] = c * dx + s * dy;
  q[kY] = -s * dx + c * dy;
  q[kTheta] = pose[kTheta] - f[kTheta];
  return q;
}

Twist Se2Space::from_fixture_frame(const Pose& f, const Twist& command) const {
  const double a = f[kTheta];
  if (a == 0.0) return command;
  const double c = std::cos(a), s = std::sin(a);
  Twist v = command;
  v[0] = c * command[0] - s * command[1];  // twists are (vx, vy, omega) in the world's axes
  v[1] = s * command[0] + c * command[1];
  return v;
}

namespace {
// p turned by (c, s) = (cos, sin) of an angle about `about`, then shifted; a shift alone is exact.
Vec2 turn(const Vec2& p, const Vec2& about, double c, double s, const Vec2& shift) {
  if (s == 0.0 && c == 1.0) return {p.x + shift.x, p.y + shift.y};
  const double dx = p.x - about.x, dy = p.y - about.y;
  return {about.x + c * dx - s * dy + shift.x, about.y + s * dx + c * dy + shift.y};
}
}  // namespace

void Se2Space::move_fixture(SceneGeometry& parts, std::vector<Region>& goals, const Pose& c0, double dx, double dy,
                            double angle) const {
  const Vec2 about{c0[kX], c0[kY]}, shift{dx, dy};
  const double c = std::cos(angle), sn = std::sin(angle);
  for (Polygon& poly : std::get<PlanarParts>(parts).obstacles)
    for (Vec2& v : poly) v = turn(v, about, c, sn, shift);
  for (Region& g : goals) {  // each goal's box moved with its centre, its heading turned
    Interval& x = g.axis[kX];
    Interval& y = g.axis[kY];
    const Vec2 gc{x.mid(), y.mid()}, moved = turn(gc, about, c, sn, shift);
    x = {x.lo + (moved.x - gc.x), x.hi + (moved.x - gc.x)};
    y = {y.lo + (moved.y - gc.y), y.hi + (moved.y - gc.y)};
    g.axis[kTheta] = {g.axis[kTheta].lo + angle, g.axis[kTheta].hi + angle};
  }
}

bool Se2Space::collides(const SceneGeometry& parts, const Pose& pose) const {
  const PlanarParts& g = std::get<PlanarParts>(parts);
  for (const auto& local : g.body) {
    const Polygon placed = place(local, pose);
    for (const auto& obstacle : g.obstacles)
      if (sat_separation(placed, obstacle) < 0.0) return true;
  }
  return false;
}

}  // namespace cmdp
