#pragma once
// Box2D 2.4.1 implementation of Simulator (see docs/architecture.md, "Physics").
#include <box2d/b2_polygon_shape.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "cmdp/scene.hpp"
#include "cmdp/sim/simulator.hpp"

namespace cmdp {

struct SimOptions {
  // Skip the engine when the step is provably free motion: no obstacle can be reached, or every
  // contact separates or slides without pressing (Box2D would apply no impulse).
  bool analytic_free_space = true;
  int velocity_iterations = 8;
  int position_iterations = 3;
};

// Thickness of Box2D's polygon skin on each shape (b2_polygonRadius).
double polygon_skin();

class Box2DSimulator final : public Simulator {
 public:
  explicit Box2DSimulator(const Scene& scene, SimOptions options = {});

  Pose propagate(const Pose& pose, const Twist& command, const Twist& noise, double dt) override;
  bool is_valid(const Pose& pose) const override;
  bool in_contact(const Pose& pose, double tolerance = 0.0) const override;
  double clearance(const Pose& pose) const override;
  CoerceResult coerce(const Pose& pose, int max_iterations) override;

  // Upper bound on how far any body point moves in a step with `twist` lasting dt.
  double sweep(const Twist& twist, double dt) const;
  // True distance between body and obstacles; negative = penetration depth (no skin).
  double signed_distance(const Pose& pose) const;

 private:
  Pose engine_step(const Pose& pose, const Twist& twist, double dt);
  // Also the separating-axis separation of every (body part, obstacle) pair, row-major by part.
  double signed_distance(const Pose& pose, std::vector<double>* pair_separation) const;
  // Must run first for a pose: it remembers the pose's clearance and pair separations.
  bool free_motion_is_clear(const Pose& pose, const Twist& v, double dt);
  bool contact_motion_is_free(const Pose& pose, const Twist& v, double dt);
  int substeps(const Twist& v, double dt) const;  // Box2D steps an engine call takes
  // World position of the centre of mass when the body's pivot is at (x, y, angle).
  std::pair<double, double> centre_of_mass(double x, double y, double angle) const;

  const Scene& scene_;
  SimOptions options_;
  std::vector<b2PolygonShape> body_shapes_;
  std::vector<b2PolygonShape> obstacle_shapes_;
  double local_com_x_ = 0.0, local_com_y_ = 0.0;  // body centre of mass in the body frame
  double body_radius_ = 0.0;
  mutable std::vector<Polygon> placed_;  // scratch for queries; why instances are per thread
  std::vector<std::pair<std::size_t, std::size_t>> near_;  // scratch: (body part, obstacle) pairs in reach
  // The planner propagates the same pose under many actions and noise draws: remember its clearance.
  Pose memo_pose_{std::nan(""), 0.0, 0.0};
  double memo_clearance_ = 0.0;
  std::vector<double> memo_separation_;  // per (body part, obstacle) pair, for contact_motion_is_free
};

}  // namespace cmdp
