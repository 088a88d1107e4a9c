#include "cmdp/space/state_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cmdp {

Twist random_direction(const StateSpace& space, CounterRng& rng, double length) {
  Twist a;
  for (int i = 0; i < space.twist_dim(); ++i) a[i] = rng.normal();
  const double n = a.norm();
  for (int i = 0; i < space.twist_dim(); ++i) a[i] = length * a[i] / n;
  return a;
}

double StateSpace::coordinate_limit(int) const { return 1000.0; }

namespace {
// What a space without fixture motions (fixture_motions(): none) answers to every fixture call.
[[noreturn]] void no_fixture_motion(const StateSpace& space) {
  throw std::invalid_argument("the " + space.name() + " space cannot move a scene's fixture");
}
}  // namespace

Pose StateSpace::fixture_pose(const Pose&, double, double, double) const { no_fixture_motion(*this); }
Pose StateSpace::to_fixture_frame(const Pose&, const Pose&) const { no_fixture_motion(*this); }
Twist StateSpace::from_fixture_frame(const Pose&, const Twist&) const { no_fixture_motion(*this); }
void StateSpace::move_fixture(SceneGeometry&, std::vector<Region>&, const Pose&, double, double, double) const {
  no_fixture_motion(*this);
}

namespace {
double norm(const Vec2& v) { return std::hypot(v.x, v.y); }
double norm(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
Vec2 scaled(const Vec2& v, double k) { return {v.x * k, v.y * k}; }
Vec3 scaled(const Vec3& v, double k) { return {v.x * k, v.y * k, v.z * k}; }
std::optional<std::string> problem(const Polygon& p) { return polygon_problem(p); }
std::optional<std::string> problem(const Solid&) { return std::nullopt; }
}  // namespace

std::optional<std::string> StateSpace::scale_body(SceneGeometry& parts, double k) const {
  return std::visit(
      [k](auto& g) -> std::optional<std::string> {
        for (auto& shape : g.body) {
          for (auto& v : shape) v = scaled(v, k);
          if (auto why = problem(shape)) return why;
        }
        return std::nullopt;
      },
      parts);
}

bool StateSpace::collides(const SceneGeometry&, const Pose&) const {
  throw std::logic_error("the " + name() + " space has no collision test for a scene's parts");
}

double StateSpace::body_radius(const SceneGeometry& parts) const {
  return std::visit(
      [](const auto& g) {
        double r = 0.0;
        for (const auto& shape : g.body)
          for (const auto& v : shape) r = std::max(r, norm(v));
        return r;
      },
      parts);
}

}  // namespace cmdp
