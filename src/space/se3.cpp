#include "cmdp/space/se3.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "cmdp/mdp/actions.hpp"

namespace cmdp {
namespace se3 {

Quat quat_from_rotvec(const double r[3]) {
  const double theta = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  // sin(theta / 2) / theta, by its series where the quotient would lose digits.
  const double s = theta < 1e-4 ? 0.5 - theta * theta / 48.0 : std::sin(0.5 * theta) / theta;
  return {std::cos(0.5 * theta), s * r[0], s * r[1], s * r[2]};
}

void rotvec_from_quat(const Quat& q_in, double out[3]) {
  Quat q = q_in;
  if (q[0] < 0.0) q = {-q[0], -q[1], -q[2], -q[3]};  // the same rotation, angle in [0, pi]
  const double v = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  // theta = 2 atan2(v, w); theta / sin(theta / 2) = theta / v, by its series near 0.
  const double k = v < 1e-8 ? 2.0 / q[0] * (1.0 - v * v / (3.0 * q[0] * q[0])) : 2.0 * std::atan2(v, q[0]) / v;
  out[0] = k * q[1];
  out[1] = k * q[2];
  out[2] = k * q[3];
}

Quat quat_multiply(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

Quat quat_conjugate(const Quat& q) { return {q[0], -q[1], -q[2], -q[3]}; }

namespace {
Quat orientation(const Pose& p) { return quat_from_rotvec(&p.q[kRx]); }
}  // namespace

void relative_rotvec(const Pose& from, const Pose& to, double out[3]) {
  rotvec_from_quat(quat_multiply(orientation(to), quat_conjugate(orientation(from))), out);
}

Vec3 place(const Vec3& p, const Pose& pose) {
  const Quat q = orientation(pose);
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  // t = 2 (q_v x p); p' = p + w t + q_v x t
  const double tx = 2 * (y * p.z - z * p.y), ty = 2 * (z * p.x - x * p.z), tz = 2 * (x * p.y - y * p.x);
  return {p.x + w * tx + (y * tz - z * ty) + pose[kX], p.y + w * ty + (z * tx - x * tz) + pose[kY],
          p.z + w * tz + (x * ty - y * tx) + pose[kZ]};
}

}  // namespace se3

namespace {
using namespace se3;
double gap(const Interval& i, double v) { return v < i.lo ? i.lo - v : v > i.hi ? v - i.hi : 0.0; }
double norm3(const double* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
}  // namespace

Se3Space::Se3Space(double angular_weight) : w_(angular_weight) {
  if (!(angular_weight > 0.0) || !std::isfinite(angular_weight))
    throw std::invalid_argument("the angular weight must be positive and finite");
}

const char* Se3Space::axis_name(int i) const {
  static const char* const names[] = {"x", "y", "z", "rx", "ry", "rz"};
  return names[i];
}

const char* Se3Space::twist_name(int i) const {
  static const char* const names[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  return names[i];
}

void Se3Space::embed(const Pose& p, double* out) const {
  const Quat q = quat_from_rotvec(&p.q[kRx]);  // w >= 0 for angles up to pi
  out[0] = p[kX];
  out[1] = p[kY];
  out[2] = p[kZ];
  for (int i = 0; i < 4; ++i) out[3 + i] = 2.0 * w_ * q[i];
}

double Se3Space::distance(const Pose& a, const Pose& b) const {
  double ea[7], eb[7], s = 0.0;
  embed(a, ea);
  embed(b, eb);
  for (int i = 0; i < 7; ++i) s += (ea[i] - eb[i]) * (ea[i] - eb[i]);
  return std::sqrt(s);
}

void Se3Space::displacement(const Pose& from, const Pose& to, double* out) const {
  double ef[7];
  embed(from, ef);
  embed(to, out);
  for (int i = 0; i < 7; ++i) out[i] -= ef[i];
}

namespace {
// The twist that takes `from` to `to` in unit time: (to - from) in position, log(R_to R_from^T).
Twist difference(const Pose& from, const Pose& to) {
  double phi[3];
  relative_rotvec(from, to, phi);
  Twist d;
  for (int i = 0; i < 3; ++i) {
    d[i] = to[i] - from[i];
    d[3 + i] = phi[i];
  }
  return d;
}
}  // namespace

Twist Se3Space::feedback(const Pose& from, const Pose& to) const {
  Twist d = difference(from, to);
  const double n = d.norm();
  if (n < 1e-12) return {};
  for (int i = 0; i < 6; ++i) d[i] /= n;
  return d;
}

double Se3Space::command_distance(const Pose& a, const Pose& b) const { return difference(a, b).norm(); }

double Se3Space::command_distance(const Region& g, const Pose& p) const {
  const double dx = gap(g.axis[kX], p[kX]), dy = gap(g.axis[kY], p[kY]), dz = gap(g.axis[kZ], p[kZ]);
  // The rotation from p to any orientation r of the region turns by at least | |r| - |r_p| |
  // (the triangle inequality of SO(3)'s angle through the scene's frame): |r| over the box lies in
  // [nearest, farthest] of the box's points to the origin.
  double nearest2 = 0.0, farthest2 = 0.0;
  for (int i = kRx; i <= kRz; ++i) {
    const double g0 = gap(g.axis[i], 0.0), far = std::max(std::abs(g.axis[i].lo), std::abs(g.axis[i].hi));
    nearest2 += g0 * g0;
    farthest2 += far * far;
  }
  const double rp = norm3(&p.q[kRx]), lo = std::sqrt(nearest2), hi = std::sqrt(farthest2);
  const double dr = rp < lo ? lo - rp : rp > hi ? rp - hi : 0.0;
  return std::sqrt(dx * dx + dy * dy + dz * dz + dr * dr);
}

Pose Se3Space::interpolate(const Pose& from, const Pose& to, double t) const {
  return integrate(from, difference(from, to), t);
}

double Se3Space::sweep_bound(const Pose& from, const Pose& to, double radius) const {
  double phi[3];
  relative_rotvec(from, to, phi);
  const double dp[3] = {to[kX] - from[kX], to[kY] - from[kY], to[kZ] - from[kZ]};
  return norm3(dp) + radius * norm3(phi);
}

Pose Se3Space::integrate(const Pose& p, const Twist& v, double dt) const {
  const double turn[3] = {v[3] * dt, v[4] * dt, v[5] * dt};
  const Quat q = quat_multiply(quat_from_rotvec(turn), quat_from_rotvec(&p.q[kRx]));  // world-frame omega
  Pose out;
  for (int i = 0; i < 3; ++i) out[i] = p[i] + v[i] * dt;
  rotvec_from_quat(q, &out.q[kRx]);
  return out;
}

Pose Se3Space::sample(const Region& r, CounterRng& rng) const {
  Pose p;
  for (int i = kX; i <= kZ; ++i) p[i] = rng.uniform(r.axis[i].lo, r.axis[i].hi);
  // Rejection towards the Haar measure: its density in rotation vectors is 2 (1 - cos t) / t^2 (1 at
  // t = 0, at least 4 / pi^2 within pi), so fewer than three draws are needed on average.
  for (int attempt = 0;; ++attempt) {
    for (int i = kRx; i <= kRz; ++i) p[i] = rng.uniform(r.axis[i].lo, r.axis[i].hi);
    const double t = norm3(&p.q[kRx]);
    const double density = t < 1e-4 ? 1.0 - t * t / 12.0 : 2.0 * (1.0 - std::cos(t)) / (t * t);
    if (rng.uniform() < density || attempt == 1000) return p;  // 1000: (1 - 4 / pi^2)^1000, never
  }
}

std::vector<Twist> Se3Space::actions(int resolution) const {
  if (resolution < 1) throw std::invalid_argument("the action resolution must be at least 1");
  std::vector<Twist> out;
  for (const Twist& t : lattice_directions(3, resolution)) out.push_back({t[0], t[1], t[2], 0, 0, 0});
  if (resolution == 1) {
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : {1.0, -1.0}) {
        Twist w;
        w[3 + axis] = sign;
        out.push_back(w);
      }
  } else {
    for (const Twist& t : lattice_directions(3, 1)) out.push_back({0, 0, 0, t[0], t[1], t[2]});
  }
  return out;
}

std::vector<Twist> Se3Space::translations() const {
  std::vector<Twist> out;
  for (const Twist& t : lattice_directions(3, 1)) out.push_back({t[0], t[1], t[2], 0, 0, 0});
  return out;
}

double Se3Space::coordinate_limit(int axis) const { return axis >= se3::kRx ? se3::kMaxAngle : 1000.0; }

namespace {
void refuse_turn(double angle, const char* what) {
  if (angle != 0.0) throw std::invalid_argument(std::string(what) + ": an SE3 fixture is shifted, not turned");
}
}  // namespace

Pose Se3Space::fixture_pose(const Pose&, double dx, double dy, double angle) const {
  refuse_turn(angle, "fixture_pose");
  Pose f;
  f[se3::kX] = dx;
  f[se3::kY] = dy;
  return f;
}

Pose Se3Space::to_fixture_frame(const Pose& f, const Pose& pose) const {
  Pose q = pose;
  q[se3::kX] -= f[se3::kX];
  q[se3::kY] -= f[se3::kY];
  return q;
}

Twist Se3Space::from_fixture_frame(const Pose&, const Twist& command) const { return command; }  // shifted only

void Se3Space::move_fixture(SceneGeometry& parts, std::vector<Region>& goals, const Pose&, double dx, double dy,
                            double angle) const {
  refuse_turn(angle, "move_fixture");
  for (Solid& solid : std::get<SolidParts>(parts).obstacles)
    for (Vec3& v : solid) v = {v.x + dx, v.y + dy, v.z};
  for (Region& g : goals) {
    g.axis[se3::kX] = {g.axis[se3::kX].lo + dx, g.axis[se3::kX].hi + dx};
    g.axis[se3::kY] = {g.axis[se3::kY].lo + dy, g.axis[se3::kY].hi + dy};
  }
}

namespace {
struct Box3 {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  void add(const Vec3& p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  bool meets(const Box3& o) const {
    return lo.x <= o.hi.x && o.lo.x <= hi.x && lo.y <= o.hi.y && o.lo.y <= hi.y && lo.z <= o.hi.z && o.lo.z <= hi.z;
  }
};
}  // namespace

bool Se3Space::collides(const SceneGeometry& parts, const Pose& pose) const {
  const SolidParts& g = std::get<SolidParts>(parts);
  Solid placed;
  for (const Solid& local : g.body) {
    placed.clear();
    Box3 box;
    for (const Vec3& v : local) {
      placed.push_back(se3::place(v, pose));
      box.add(placed.back());
    }
    for (const Solid& obstacle : g.obstacles) {
      Box3 other;
      for (const Vec3& v : obstacle) other.add(v);
      if (box.meets(other) && solids_overlap(placed, obstacle)) return true;
    }
  }
  return false;
}

}  // namespace cmdp
