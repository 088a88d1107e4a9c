#pragma once
// SE2: the body's pose (x, y, theta) of its grasp pivot, the twist (vx, vy, omega). The angle is a
// plain coordinate (the workspace is a box in R^3, angles are not wrapped: scenes keep theta well
// inside (-pi, pi)). Planning metric: Euclidean on (x, y, w * theta), w = the scene's
// angular_weight. Actions: the directions of the integer points on the surface of the cube
// [-k, k]^3 (26 for k = 1).
#include "cmdp/space/state_space.hpp"

namespace cmdp {

namespace se2 {
// Coordinate indices, for the SE2-only modules (the scene's polygons, Box2D, the pictures).
inline constexpr int kX = 0, kY = 1, kTheta = 2;
}  // namespace se2

class Se2Space final : public StateSpace {
 public:
  explicit Se2Space(double angular_weight);
  double angular_weight() const { return w_; }

  std::string name() const override { return "se2"; }
  int dim() const override { return 3; }
  int twist_dim() const override { return 3; }
  int length_axes() const override { return 2; }
  const char* axis_name(int i) const override;
  const char* twist_name(int i) const override;
  double distance(const Pose& a, const Pose& b) const override;
  int embedding_dim() const override { return 3; }
  void embed(const Pose& p, double* out) const override;
  void displacement(const Pose& from, const Pose& to, double* out) const override;
  Twist feedback(const Pose& from, const Pose& to) const override;
  double command_distance(const Pose& a, const Pose& b) const override;
  double command_distance(const Region& region, const Pose& p) const override;
  Pose interpolate(const Pose& from, const Pose& to, double t) const override;
  double sweep_bound(const Pose& from, const Pose& to, double radius) const override;
  Pose integrate(const Pose& p, const Twist& v, double dt) const override;
  Pose sample(const Region& region, CounterRng& rng) const override;
  std::vector<Twist> actions(int resolution) const override;
  std::vector<Twist> translations() const override;  // 72 directions, every 5 degrees from +x

  // Lengths within 1000 and theta within 100 rad: beyond them Box2D's single precision loses its
  // tolerances.
  double coordinate_limit(int axis) const override;
  std::string default_engine() const override { return "box2d"; }
  Drawing drawing() const override { return Drawing::Plane; }
  // The fixture turns about the vertical through a point and shifts: a scene point q is really at
  // R(theta) q + (x, y) for the fixture pose (x, y, theta).
  FixtureMotions fixture_motions() const override { return {true, true}; }
  Pose fixture_pose(const Pose& about, double dx, double dy, double angle) const override;
  Pose to_fixture_frame(const Pose& fixture, const Pose& pose) const override;
  Twist from_fixture_frame(const Pose& fixture, const Twist& command) const override;
  void move_fixture(SceneGeometry& parts, std::vector<Region>& goals, const Pose& about, double dx, double dy,
                    double angle) const override;
  // Polygons by the separating-axis test.
  bool collides(const SceneGeometry& parts, const Pose& pose) const override;

 private:
  double w_;
};

}  // namespace cmdp
