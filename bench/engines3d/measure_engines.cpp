// Measures the 3D engines on the tasks issue 14 names, under the SE2 simulator's quasi-static
// velocity-controlled scheme (probe.hpp), and prints the tables of docs/engines-3d.md:
//  1. a box pushed into a plane at angle phi from the normal: the tangential speed, as a fraction of
//     the commanded speed, against Coulomb's 0 inside the cone and sin(phi) - mu cos(phi) outside;
//  2. a square peg pressed into a hole's edge: sliding on the plate's top at sin - mu cos, then down
//     the hole's wall at cos - mu sin, with its penetration and tilt;
//  3. penetration (the deepest body corner inside a static box) over both;
//  4. bit-identical repeats: a fresh world each call, one world reused, and two threads at once;
//  5. the cost of one step (10 substeps) in free space and in contact.
//     build/bench/engines3d/cmdp_measure_engines
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "probe.hpp"

namespace engines3d {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 0.1;  // one MDP step
constexpr int kSubsteps = 10;
constexpr double kMu = 0.5;

void step(Probe& p, const Vec3& v, const Vec3& w = {0, 0, 0}) {
  for (int i = 0; i < kSubsteps; ++i) p.substep(v, w, kDt / kSubsteps);
}

// Rotates body-frame `a` by unit quaternion q.
Vec3 rotate(const Quat& q, const Vec3& a) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  return {R[0][0] * a[0] + R[0][1] * a[1] + R[0][2] * a[2], R[1][0] * a[0] + R[1][1] * a[1] + R[1][2] * a[2],
          R[2][0] * a[0] + R[2][1] * a[1] + R[2][2] * a[2]};
}

// The deepest of the body's corners inside a static box (0: none inside).
double penetration(const World3& w, const Probe& p) {
  Vec3 c;
  Quat q;
  p.pose(c, q);
  double deepest = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 local{(k & 1 ? 1 : -1) * w.body_half[0], (k & 2 ? 1 : -1) * w.body_half[1], (k & 4 ? 1 : -1) * w.body_half[2]};
    const Vec3 r = rotate(q, local);
    const Vec3 corner{c[0] + r[0], c[1] + r[1], c[2] + r[2]};
    for (const StaticBox& s : w.statics) {
      double depth = 1e300;
      for (int i = 0; i < 3; ++i) depth = std::min(depth, s.half[i] - std::abs(corner[i] - s.centre[i]));
      deepest = std::max(deepest, depth);
    }
  }
  return deepest;
}

// Angle (degrees) between the body's z axis and the world's.
double tilt(const Probe& p) {
  Vec3 c;
  Quat q;
  p.pose(c, q);
  const Vec3 z = rotate(q, {0, 0, 1});
  return std::acos(std::min(1.0, std::abs(z[2]))) * 180.0 / kPi;
}

World3 plane_world() {
  World3 w;
  w.statics = {{{0, 0, -0.5}, {5, 5, 0.5}}};  // top face at z = 0
  w.body_half = {0.1, 0.1, 0.1};
  w.mu = kMu;
  return w;
}

// A plate 0.5 thick (top at z = 0) with a square hole 0.55 wide: 0.025 of play per side around the
// 0.5 x 0.5 x 1.0 peg.
World3 hole_world() {
  World3 w;
  const double a = 0.275, e = 2.0, t = 0.25;
  w.statics = {{{(a + e) / 2, 0, -t}, {(e - a) / 2, e, t}},
               {{-(a + e) / 2, 0, -t}, {(e - a) / 2, e, t}},
               {{0, (a + e) / 2, -t}, {a, (e - a) / 2, t}},
               {{0, -(a + e) / 2, -t}, {a, (e - a) / 2, t}}};
  w.body_half = {0.25, 0.25, 0.5};
  w.mu = kMu;
  return w;
}

struct ConeRow {
  double phi_deg, expected, measured, penetration;
};

// The box resting on the plane, pressed at phi for 3 steps; the speed over the last one.
ConeRow push(const ProbeMaker& maker, double phi_deg, std::unique_ptr<Probe>* reuse = nullptr) {
  const World3 w = plane_world();
  std::unique_ptr<Probe> own;
  if (!reuse || !*reuse) own = maker.make(w);
  Probe& p = reuse && *reuse ? **reuse : *own;
  p.place({0, 0, 0.1}, {1, 0, 0, 0});
  const double phi = phi_deg * kPi / 180.0;
  const Vec3 v{std::sin(phi), 0, -std::cos(phi)};
  double pen = 0.0;
  Vec3 before, after;
  Quat q;
  for (int s = 0; s < 3; ++s) {
    p.pose(before, q);
    step(p, v);
    p.pose(after, q);
    pen = std::max(pen, penetration(w, p));
  }
  if (reuse && !*reuse) *reuse = std::move(own);
  return {phi_deg, std::max(0.0, std::sin(phi) - kMu * std::cos(phi)), (after[0] - before[0]) / kDt, pen};
}

struct PegResult {
  double top_speed = 0;        // while its bottom face slides on the plate (Coulomb: 0.2)
  int steps_to_enter = -1;     // steps until its bottom is 0.05 below the plate's top
  double penetration = 0, tilt = 0;  // the worst over the run
  Vec3 end{};
  double end_tilt = 0;
};

// The peg standing on the plate beside the hole (its bottom face fully supported, 0.025 from the
// hole's +x edge), pressed towards the hole and down, v = (-0.6, 0, -0.8) (37 deg outside the cone):
// Coulomb has it slide on the top at 0.6 - 0.5 * 0.8 = 0.2 until it overhangs the edge, then tip
// in (nothing holds its orientation: the grasp is compliant, as in SE2).
PegResult peg(const ProbeMaker& maker) {
  const World3 w = hole_world();
  auto p = maker.make(w);
  p->place({0.55, 0, 0.5}, {1, 0, 0, 0});
  const Vec3 v{-0.6, 0, -0.8};
  PegResult r;
  Vec3 a, b;
  Quat q;
  for (int s = 1; s <= 40; ++s) {
    p->pose(a, q);
    step(*p, v);
    p->pose(b, q);
    r.penetration = std::max(r.penetration, penetration(w, *p));
    r.tilt = std::max(r.tilt, tilt(*p));
    if (s == 2) r.top_speed = -(b[0] - a[0]) / kDt;
    if (r.steps_to_enter < 0 && b[2] - 0.5 < -0.05) r.steps_to_enter = s;
  }
  r.end = b;
  r.end_tilt = tilt(*p);
  return r;
}

// Every number the tasks produce, for the bit-identity checks.
std::vector<double> fingerprint(const ProbeMaker& maker, bool reuse_world) {
  std::vector<double> out;
  std::unique_ptr<Probe> reused;
  for (double phi : {0.0, 20.0, 30.0, 45.0, 60.0, 80.0}) {
    const ConeRow c = push(maker, phi, reuse_world ? &reused : nullptr);
    out.insert(out.end(), {c.measured, c.penetration});
  }
  const PegResult pr = peg(maker);
  out.insert(out.end(), {pr.end[0], pr.end[1], pr.end[2], pr.end_tilt, pr.penetration});
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// fresh: a new world for every step, as a Simulator whose calls depend on their arguments only
// must make one where the engine keeps caches between steps (Bullet's contact manifolds).
double us_per_step(const ProbeMaker& maker, bool contact, bool fresh) {
  const World3 w = plane_world();
  auto p = maker.make(w);
  p->place({0, 0, contact ? 0.1 : 3.0}, {1, 0, 0, 0});
  const Vec3 v = contact ? Vec3{0.7071, 0, -0.7071} : Vec3{0.7071, 0.7071, 0};
  const int n = 300;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    if (fresh) p = maker.make(w);
    if (fresh || (contact && i % 10 == 0)) p->place({0, 0, contact ? 0.1 : 3.0}, {1, 0, 0, 0});  // stay on the plane
    step(*p, v);
  }
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n;
}

}  // namespace
}  // namespace engines3d

int main() {
  using namespace engines3d;
  const auto makers = probes();
  std::printf("## 1. Box on a plane, pushed at phi from the normal (mu %.1f, dt %.1f, %d substeps)\n\n", kMu, kDt, kSubsteps);
  std::printf("tangential speed / commanded speed (deepest penetration in brackets); Coulomb: 0 inside the cone (phi <= %.1f deg), sin phi - mu cos phi outside\n\n",
              std::atan(kMu) * 180 / kPi);
  std::printf("| phi (deg) | Coulomb |");
  for (const auto& m : makers) std::printf(" %s |", m.name.c_str());
  std::printf("\n|---|---|");
  for (std::size_t i = 0; i < makers.size(); ++i) std::printf("---|");
  std::printf("\n");
  const double phis[] = {0, 10, 20, 25, 30, 35, 45, 60, 75, 85};
  std::vector<double> worst_pen(makers.size(), 0.0), worst_err(makers.size(), 0.0);
  for (double phi : phis) {
    std::printf("| %.0f | %.4f |", phi, std::max(0.0, std::sin(phi * kPi / 180) - kMu * std::cos(phi * kPi / 180)));
    for (std::size_t i = 0; i < makers.size(); ++i) {
      const ConeRow r = push(makers[i], phi);
      worst_pen[i] = std::max(worst_pen[i], r.penetration);
      worst_err[i] = std::max(worst_err[i], std::abs(r.measured - r.expected));
      std::printf(" %.4f (%.4f) |", r.measured, r.penetration);
    }
    std::printf("\n");
  }
  std::printf("| largest error | |");
  for (double e : worst_err) std::printf(" %.4f |", e);
  std::printf("\n| deepest penetration | |");
  for (double p : worst_pen) std::printf(" %.5f |", p);

  std::printf("\n\n## 2. Peg 0.5 x 0.5 x 1.0 beside a hole 0.55 wide, pressed towards it, v = (-0.6, 0, -0.8), 40 steps\n\n");
  std::printf("Coulomb: slides on the top at 0.2, then overhangs the edge and tips in\n\n");
  std::printf("| engine | speed on the top | steps to enter | end (x, z) | end tilt (deg) | deepest penetration |\n|---|---|---|---|---|---|\n");
  for (const auto& m : makers) {
    const PegResult r = peg(m);
    std::printf("| %s | %.4f | %d | (%.4f, %.4f) | %.1f | %.5f |\n", m.name.c_str(), r.top_speed, r.steps_to_enter,
                r.end[0], r.end[2], r.end_tilt, r.penetration);
  }

  std::printf("\n## 3. Bit-identical repeats (both tasks' numbers)\n\n| engine | fresh world, twice | one world reused | two threads at once |\n|---|---|---|---|\n");
  for (const auto& m : makers) {
    const auto a = fingerprint(m, false), b = fingerprint(m, false), reused = fingerprint(m, true);
    // Two threads in a child process: an engine that is not thread-safe may abort.
    std::fflush(stdout);
    const pid_t child = fork();
    if (child == 0) {
      std::vector<double> t1, t2;
      std::thread x([&] { t1 = fingerprint(m, false); }), y([&] { t2 = fingerprint(m, false); });
      x.join();
      y.join();
      std::_Exit(same_bits(a, t1) && same_bits(a, t2) ? 0 : 1);
    }
    int status = 0;
    waitpid(child, &status, 0);
    const char* threads = WIFEXITED(status) ? (WEXITSTATUS(status) == 0 ? "identical" : "DIFFERENT") : "ABORTS";
    std::printf("| %s | %s | %s | %s |\n", m.name.c_str(), same_bits(a, b) ? "identical" : "DIFFERENT",
                same_bits(a, reused) ? "identical" : "DIFFERENT", threads);
  }

  std::printf("\n## 4. Cost of one step (%d substeps), microseconds\n\n| engine | free space | in contact | in contact, a new world each step |\n|---|---|---|---|\n", kSubsteps);
  for (const auto& m : makers)
    std::printf("| %s | %.1f | %.1f | %.1f |\n", m.name.c_str(), us_per_step(m, false, false), us_per_step(m, true, false),
                us_per_step(m, true, true));
  return 0;
}
