#pragma once
// Box2D 2.4.1 behind the engine interface (see docs/architecture.md, "Physics"). Private to the
// cmdp::box2d target (and its tests): the Box2DEngine is the compiled model (shapes, centre of
// mass, a copy of the scene), each Box2DSimulator the per-thread part made from it (with a copy of
// the model, so that no simulator or checker outlives what it refers to).
#include <box2d/b2_polygon_shape.h>

#include <cmath>
#include <memory>
#include <utility>
#include <variant>
#include <vector>

#include "cmdp/engines/box2d.hpp"

namespace cmdp {

class Box2DEngine final : public Engine {
 public:
  Box2DEngine(const Scene& scene, const Box2DDef& def);
  std::unique_ptr<Simulator> make_simulator() const override;
  std::unique_ptr<GeometryChecker> make_checker() const override;
  EngineInfo info() const override;
  bool analytic_free_space() const override { return def_.analytic_free_space; }

  const Scene& scene() const { return scene_; }
  const PlanarParts& parts() const { return parts_; }  // in Box2D's metres (def().length_factor)
  const Box2DDef& def() const { return def_; }
  const std::vector<b2PolygonShape>& body_shapes() const { return body_shapes_; }
  const std::vector<b2PolygonShape>& obstacle_shapes() const { return obstacle_shapes_; }
  double local_com_x() const { return local_com_x_; }
  double local_com_y() const { return local_com_y_; }
  double body_radius() const { return body_radius_; }

 private:
  Scene scene_;
  Box2DDef def_;
  PlanarParts parts_;  // the scene's polygons in Box2D's metres
  std::vector<b2PolygonShape> body_shapes_;
  std::vector<b2PolygonShape> obstacle_shapes_;
  double local_com_x_ = 0.0, local_com_y_ = 0.0;  // body centre of mass in the body frame
  double body_radius_ = 0.0;
};

// Keeps its own copy of the engine's compiled model: it does not refer to the engine once made.
class Box2DSimulator final : public Simulator {
 public:
  explicit Box2DSimulator(const Box2DEngine& engine);
  explicit Box2DSimulator(const Scene& scene, const Box2DDef& def = {}) : Box2DSimulator(Box2DEngine(scene, def)) {}

  Pose propagate(const Pose& pose, const Twist& command, const Twist& noise, double dt) override;
  bool is_valid(const Pose& pose) const override;
  double clearance(const Pose& pose) const override;
  CoerceResult coerce(const Pose& pose, int max_iterations) override;
  void set_world(const World& world) override;

  // Upper bound on how far any body point moves in a step with `twist` lasting dt.
  double sweep(const Twist& twist, double dt) const;
  // True distance between body and obstacles; negative = penetration depth (no skin).
  double signed_distance(const Pose& pose) const;

 private:
  // Everything below is in Box2D's metres: poses and twists convert where they come in and go out.
  Pose to_metres(const Pose& p) const { return {p[0] * k_, p[1] * k_, p[2]}; }
  Pose from_metres(const Pose& p) const { return {p[0] / k_, p[1] / k_, p[2]}; }
  double sweep_in_metres(const Twist& v, double dt) const;
  // The same in the scene's frame, where the shapes are: a moved fixture is the body moved back.
  Pose propagate_in_scene(const Pose& pose, const Twist& v, double dt);
  bool is_valid_in_scene(const Pose& pose) const;
  CoerceResult coerce_in_scene(const Pose& pose, int max_iterations);
  Pose to_scene(const Pose& p) const;
  Pose from_scene(const Pose& p) const;
  Pose engine_step(const Pose& pose, const Twist& twist, double dt);
  // Also the separating-axis separation of every (body part, obstacle) pair, row-major by part.
  double signed_distance(const Pose& pose, std::vector<double>* pair_separation) const;
  // Must run first for a pose: it remembers the pose's clearance and pair separations.
  bool free_motion_is_clear(const Pose& pose, const Twist& v, double dt);
  bool contact_motion_is_free(const Pose& pose, const Twist& v, double dt);
  int substeps(const Twist& v, double dt) const;  // Box2D steps an engine call takes
  // World position of the centre of mass when the body's pivot is at (x, y, angle).
  std::pair<double, double> centre_of_mass(double x, double y, double angle) const;

  const Box2DEngine engine_;  // a copy (shapes and scene): cheap, made once per thread
  const double k_;            // its length factor
  const Scene& scene_;        // engine_'s
  const PlanarParts& parts_;  // its polygons
  // The world set (set_world): the fixture's placement (cos, sin of its angle) and the friction.
  bool moved_ = false;
  double fixture_x_ = 0.0, fixture_y_ = 0.0, fixture_angle_ = 0.0, fixture_cos_ = 1.0, fixture_sin_ = 0.0;
  float friction_;
  mutable std::vector<Polygon> placed_;  // scratch for queries; why instances are per thread
  std::vector<std::pair<std::size_t, std::size_t>> near_;  // scratch: (body part, obstacle) pairs in reach
  // The planner propagates the same pose under many actions and noise draws: remember its clearance.
  Pose memo_pose_{std::nan(""), 0.0, 0.0};
  double memo_clearance_ = 0.0;
  std::vector<double> memo_separation_;  // per (body part, obstacle) pair, for contact_motion_is_free
};

}  // namespace cmdp
