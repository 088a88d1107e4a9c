#pragma once
// A scene: the body, the obstacles, the workspace, goal and start regions, physics, noise and task.
// Loaded from YAML (docs/scene-format.md), validated once, immutable afterwards.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cmdp/engine/world.hpp"
#include "cmdp/geometry.hpp"
#include "cmdp/method.hpp"
#include "cmdp/pose.hpp"
#include "cmdp/space/region.hpp"
#include "cmdp/space/se2.hpp"

namespace cmdp {

// A scene's units (docs/scene-format.md "Units and scale"). cmdp plans in planner units: the
// file's lengths over the scene's scale, and a time in which a unit command moves the body one
// scale. A part drawn in metres, millimetres or any multiple is then the same task, and every
// constant of the engines and the planner (skins, radii, limits, the planning lengths) is a
// fraction of the part. A Scene holds planner units; SceneUnits converts what comes in and goes
// out (a robot's poses and twists, lengths in messages and reports).
struct SceneUnits {
  std::string length = "unitless";  // what the file's lengths are in: m, mm or unitless
  double scale = 1.0;        // the scale in the file's units: `scale:`, or the body's largest side
  bool scale_given = false;  // the file says `scale:`
  double speed = 1.0;        // file units per second of a unit translation command (physics.speed)
  double clearance = 0.0;    // the task's smallest clearance (`clearance:`), planner units; 0: not said

  double to_scene(double planner_length) const { return planner_length * scale; }
  double to_planner(double length) const { return length / scale; }
  double seconds(double planner_time) const { return planner_time * scale / speed; }
  double planner_time(double seconds) const { return seconds * speed / scale; }
  double angular_speed() const { return speed / scale; }  // rad/s of a unit rotation command
  // "m", "mm" or "" (unitless), for printing after a number.
  std::string suffix() const { return length == "unitless" ? "" : " " + length; }
};
const std::vector<std::string>& length_units();  // m, mm, unitless

struct PhysicsSpec {
  double friction = 0.5;  // Coulomb coefficient between body and obstacles
  double dt = 0.1;        // duration of one MDP step (planner time: SceneUnits::seconds gives the file's)
  int substeps = 10;      // minimum engine steps per dt (more are taken when the motion needs them)
};

// The action noise (noise.hpp). Every model's sigma is its standard deviation per component, so
// models compare at equal variance.
struct NoiseSpec {
  std::string model = "gaussian";  // gaussian | uniform | student_t | biased_gaussian | contact_gaussian
  std::vector<double> sigma = {0.167, 0.167, 0.167};  // per component of the unit command (vx, vy, omega)
  int nu = 5;                        // student_t: degrees of freedom (3..100)
  std::vector<double> contact_sigma;  // contact_gaussian: sigma within contact_distance of an obstacle
  double contact_distance = 0.05;
  std::vector<double> bias;           // biased_gaussian: per-episode offset's standard deviation
};

struct Scene {
  std::string name;
  std::string description;
  std::string source;  // file name used in messages
  std::string text;    // the YAML text as given, kept for provenance
  SceneUnits units;    // every length and time below is in planner units
  SpacePtr space = std::make_shared<Se2Space>(0.5);  // SE2 with the metric weight w of (x, y, w * theta)
  // The body (its frame, origin the grasp pivot) and the obstacles (world frame), as the space
  // holds them (space/parts.hpp): polygons for SE2, solids for SE3.
  SceneGeometry parts;
  // The physics engine by its registry name (engines/registry.hpp); empty: the space's default.
  std::string engine;
  int engine_line = 0;  // where the scene file names it, for messages
  std::map<std::string, int> goal_lines;  // goal region name -> where the scene file gives it, for messages
  Region workspace;                // sampling bounds of the state space
  std::vector<Region> goals;
  Region start;
  PhysicsSpec physics;
  NoiseSpec noise;
  WorldSpread robust;  // the worlds a robust plan is built over (none: the scene as declared)
  Localization localize;  // where the fixture may be, found by touch as the plan runs (none: where declared)
  double gamma = 0.98;
  int step_budget = 100;
  // The scene's own defaults for its plans (its `plan` block, checked against the parameter
  // registry at load): a parameter's name and value as text, per method. Flags and Python
  // arguments override them (default_options(method, scene), cmdp/parameters.hpp).
  struct PlanDefault {
    Method method;
    std::string name, text;
  };
  std::vector<PlanDefault> plan_defaults;

  // The parts as polygons (SE2) or solids (SE3); std::logic_error if the space holds the other kind.
  const PlanarParts& polygons() const;
  PlanarParts& polygons();
  const SolidParts& solids() const;
  SolidParts& solids();

  // Index of the first goal region containing p, or -1.
  int goal_index(const Pose& p) const;
  // Largest distance from the pivot to any point of the body (the space's body_radius).
  double body_radius() const;
};

// The body's true shapes at `pose` overlap an obstacle, no skin (the space's collides: polygons by
// the separating-axis test in SE2, solids by GJK in SE3).
bool collides(const Scene& scene, const Pose& pose);

// The largest |coordinate| on axis `axis` of a scene's space that cmdp computes with (the space's
// coordinate_limit). Scenes are held to it, and so are poses given from outside (the command line,
// Python, a robot's measurements).
double coordinate_limit(const Scene& scene, int axis);
// InputError(source, line, ...) naming `what` if a coordinate of `pose` (planner units) is not finite or
// beyond the limit (said in the scene's units).
void check_pose(const Scene& scene, const Pose& pose, const std::string& source, int line, const std::string& what);

// Poses and twists between the file's units and planner units (lengths over the scale; a twist's
// translation in file units per second, its rotation in rad/s, SceneUnits::speed for a unit command).
Pose pose_to_scene(const Scene& scene, const Pose& planner);
Pose pose_to_planner(const Scene& scene, const Pose& in_file_units);
Twist twist_to_scene(const Scene& scene, const Twist& command);
Region region_to_scene(const Scene& scene, const Region& planner);
Twist twist_to_planner(const Scene& scene, const Twist& per_second);

// Parse and validate YAML text. Throws InputError naming `source`, the line and the problem.
// The scale is the file's `scale:`, else `scale_if_unsaid` if positive (plan files from before
// scales, format 4 and 5: 1), else the body's largest side.
Scene parse_scene(const std::string& text, const std::string& source, double scale_if_unsaid = 0.0);
// A path to a YAML file, or the name of a built-in scene.
Scene load_scene(const std::string& name_or_path);

struct BuiltinScene {
  const char* name;
  const char* file;
  const char* text;
};
const std::vector<BuiltinScene>& builtin_scenes();

// The task's clearance, which sizes an engine's contact where it is tight: the scene's `clearance:`
// (planner units), else the true shapes' gap at the first goal region's centre as `gap_at` measures
// it (an engine's own probe); 0 when neither says. Engines below kTightClearance follow it
// (box2d_def_for, bullet_def_for).
constexpr double kTightClearance = 0.02;
template <class GapAt>
double task_clearance(const Scene& scene, GapAt&& gap_at) {
  if (scene.units.clearance > 0) return scene.units.clearance;
  return scene.goals.empty() ? 0.0 : gap_at(scene.goals[0].center());
}

}  // namespace cmdp
