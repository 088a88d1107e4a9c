#pragma once
// A second state space and a second engine, to prove the seam between the pipeline and SE2/Box2D:
// a point robot in the plane (R^2, Euclidean metric, the 8 compass directions as actions) inside a
// convex room whose walls are half-planes n . p <= c, with an analytic quasi-static engine: the
// point moves by (u + w) dt and is then projected back onto the room (frictionless walls, so
// motion into a wall becomes sliding along it; the projection is exact for the axis-aligned rooms
// these tests use). Nothing here knows about Box2D or SE2.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "cmdp/engine/simulator.hpp"
#include "cmdp/mdp/actions.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/space/state_space.hpp"

namespace cmdp_test {

class PlaneSpace final : public cmdp::StateSpace {
 public:
  std::string name() const override { return "r2"; }
  int dim() const override { return 2; }
  int twist_dim() const override { return 2; }
  int length_axes() const override { return 2; }
  const char* axis_name(int i) const override { return i == 0 ? "x" : "y"; }
  const char* twist_name(int i) const override { return i == 0 ? "vx" : "vy"; }
  double distance(const cmdp::Pose& a, const cmdp::Pose& b) const override { return std::hypot(a[0] - b[0], a[1] - b[1]); }
  int embedding_dim() const override { return 2; }
  void embed(const cmdp::Pose& p, double* out) const override {
    out[0] = p[0];
    out[1] = p[1];
  }
  void displacement(const cmdp::Pose& from, const cmdp::Pose& to, double* out) const override {
    out[0] = to[0] - from[0];
    out[1] = to[1] - from[1];
  }
  cmdp::Twist feedback(const cmdp::Pose& from, const cmdp::Pose& to) const override {
    const double d = distance(from, to);
    if (d < 1e-12) return {};
    return {(to[0] - from[0]) / d, (to[1] - from[1]) / d};
  }
  double command_distance(const cmdp::Pose& a, const cmdp::Pose& b) const override { return distance(a, b); }
  double command_distance(const cmdp::Region& r, const cmdp::Pose& p) const override {
    const auto gap = [](const cmdp::Interval& i, double v) { return v < i.lo ? i.lo - v : v > i.hi ? v - i.hi : 0.0; };
    return std::hypot(gap(r.axis[0], p[0]), gap(r.axis[1], p[1]));
  }
  cmdp::Pose interpolate(const cmdp::Pose& a, const cmdp::Pose& b, double t) const override {
    return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
  }
  double sweep_bound(const cmdp::Pose& a, const cmdp::Pose& b, double) const override { return distance(a, b); }
  cmdp::Pose integrate(const cmdp::Pose& p, const cmdp::Twist& v, double dt) const override {
    return {p[0] + v[0] * dt, p[1] + v[1] * dt};
  }
  cmdp::Pose sample(const cmdp::Region& r, cmdp::CounterRng& rng) const override {
    const double x = rng.uniform(r.axis[0].lo, r.axis[0].hi);
    const double y = rng.uniform(r.axis[1].lo, r.axis[1].hi);
    return {x, y};
  }
  std::vector<cmdp::Twist> actions(int resolution) const override { return cmdp::lattice_directions(2, resolution); }
  std::vector<cmdp::Twist> translations() const override { return actions(1); }
};

struct HalfPlane {
  double nx, ny, c;  // the room is where nx x + ny y <= c
};

class RoomSimulator final : public cmdp::Simulator {
 public:
  explicit RoomSimulator(std::vector<HalfPlane> walls) : walls_(std::move(walls)) {}
  bool is_valid(const cmdp::Pose& p) const override { return clearance(p) >= 0.0; }
  double clearance(const cmdp::Pose& p) const override {
    double c = INFINITY;
    for (const HalfPlane& h : walls_) c = std::min(c, h.c - (h.nx * p[0] + h.ny * p[1]));
    return c;
  }
  cmdp::Pose propagate(const cmdp::Pose& p, const cmdp::Twist& u, const cmdp::Twist& w, double dt) override {
    ++stats_.calls;
    ++stats_.engine_calls;
    return project({p[0] + (u[0] + w[0]) * dt, p[1] + (u[1] + w[1]) * dt});
  }
  cmdp::CoerceResult coerce(const cmdp::Pose& p, int max_iterations) override {
    cmdp::CoerceResult r{p, is_valid(p), 0};
    if (!r.ok && max_iterations > 0) {
      ++stats_.calls;
      r.pose = project(p);
      r.iterations = 1;
      r.ok = is_valid(r.pose);
    }
    return r;
  }

 private:
  cmdp::Pose project(cmdp::Pose p) const {
    for (const HalfPlane& h : walls_) {
      const double over = h.nx * p[0] + h.ny * p[1] - h.c;  // unit normals
      if (over > 0.0) {
        p[0] -= over * h.nx;
        p[1] -= over * h.ny;
      }
    }
    return p;
  }
  std::vector<HalfPlane> walls_;
};

class RoomEngine final : public cmdp::Engine {
 public:
  explicit RoomEngine(std::vector<HalfPlane> walls) : walls_(std::move(walls)) {}
  std::unique_ptr<cmdp::Simulator> make_simulator() const override { return std::make_unique<RoomSimulator>(walls_); }
  std::unique_ptr<cmdp::GeometryChecker> make_checker() const override { return make_simulator(); }
  cmdp::EngineInfo info() const override { return {"half_planes", {{"walls", double(walls_.size())}}}; }
  bool analytic_free_space() const override { return true; }

 private:
  std::vector<HalfPlane> walls_;
};

// The unit room [0, 1]^2: its four walls.
inline std::vector<HalfPlane> unit_room() { return {{-1, 0, 0}, {1, 0, 1}, {0, -1, 0}, {0, 1, 1}}; }

inline cmdp::Region box(const cmdp::StateSpace& space, const std::string& name, cmdp::Interval x, cmdp::Interval y) {
  cmdp::Region r = space.region(name);
  r.axis[0] = x;
  r.axis[1] = y;
  return r;
}

// The point robot's task in the unit room: reach the strip x >= 0.9 from the left wall's side.
inline cmdp::Scene strip_scene(double sigma) {
  cmdp::Scene s;
  s.name = "point_robot_strip";
  s.source = "point_robot.hpp";
  s.space = std::make_shared<PlaneSpace>();
  s.workspace = box(*s.space, "workspace", {0, 1}, {0, 1});
  s.goals = {box(*s.space, "strip", {0.9, 1}, {0, 1})};
  s.start = box(*s.space, "start", {0.05, 0.15}, {0.1, 0.9});
  s.noise.sigma = {sigma, sigma};
  s.physics.dt = 0.1;
  s.gamma = 0.98;
  s.step_budget = 40;
  return s;
}

}  // namespace cmdp_test
