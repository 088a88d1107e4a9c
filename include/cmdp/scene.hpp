#pragma once
// A scene: the body, the obstacles, the workspace, goal and start regions, physics, noise and task.
// Loaded from YAML (docs/scene-format.md), validated once, immutable afterwards.
#include <array>
#include <string>
#include <vector>

#include "cmdp/geometry.hpp"
#include "cmdp/pose.hpp"

namespace cmdp {

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  bool contains(double v) const { return lo <= v && v <= hi; }
  double width() const { return hi - lo; }
  double mid() const { return 0.5 * (lo + hi); }
};

// An axis-aligned box in (x, y, theta).
struct Region {
  std::string name;
  Interval x, y, theta;
  bool contains(const Pose& p) const { return x.contains(p.x) && y.contains(p.y) && theta.contains(p.theta); }
  Pose center() const { return {x.mid(), y.mid(), theta.mid()}; }
};

struct PhysicsSpec {
  double friction = 0.5;  // Coulomb coefficient between body and obstacles
  double dt = 0.1;        // duration of one MDP step
  int substeps = 10;      // minimum Box2D steps per dt (more are taken when the motion needs them)
};

struct NoiseSpec {
  std::string model = "gaussian";
  std::array<double, 3> sigma = {0.167, 0.167, 0.167};  // per axis of the unit command (vx, vy, omega)
};

struct Scene {
  std::string name;
  std::string description;
  std::string source;  // file name used in messages
  std::string text;    // the YAML text as given, kept for provenance
  std::vector<Polygon> body;       // body frame, origin = grasp pivot, counter-clockwise
  std::vector<Polygon> obstacles;  // world frame, counter-clockwise
  Region workspace;                // sampling bounds of the state space
  double angular_weight = 0.5;     // metric weight w in (x, y, w * theta)
  std::vector<Region> goals;
  Region start;
  PhysicsSpec physics;
  NoiseSpec noise;
  double gamma = 0.98;
  int step_budget = 100;

  // Index of the first goal region containing p, or -1.
  int goal_index(const Pose& p) const;
  // Largest distance from the pivot to any body vertex.
  double body_radius() const;
};

// True polygons of the body at `pose` overlap an obstacle (separating-axis test, no skin).
bool collides(const Scene& scene, const Pose& pose);

// Parse and validate YAML text. Throws InputError naming `source`, the line and the problem.
Scene parse_scene(const std::string& text, const std::string& source);
// A path to a YAML file, or the name of a built-in scene.
Scene load_scene(const std::string& name_or_path);

struct BuiltinScene {
  const char* name;
  const char* file;
  const char* text;
};
const std::vector<BuiltinScene>& builtin_scenes();

}  // namespace cmdp
