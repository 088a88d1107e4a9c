#pragma once
// The planning state space (OMPL's StateSpace idea): everything the pipeline needs to know about
// what a pose and a twist mean. Sampling, transitions, assignment, the feedback options, the
// executors and evaluation are written against this interface only; SE2 (space/se2.hpp) is the
// first implementation. Spaces are immutable and shared (std::shared_ptr<const StateSpace>).
//
// Two metrics are involved, as in the paper:
// - distance(): the planning metric, used for nearest states, reachability and every radius. It is
//   the Euclidean distance between embed() points, so a KD-tree over embed() answers it.
// - command_distance(): how far the feedback law has to fly from a to b in units of unit commands
//   (eq. 7 normalises the plain coordinate difference), so command_distance / dt is a flight's
//   length in steps.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cmdp/pose.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/space/parts.hpp"
#include "cmdp/space/region.hpp"

namespace cmdp {

class StateSpace {
 public:
  virtual ~StateSpace() = default;
  virtual std::string name() const = 0;  // "se2", ...
  virtual int dim() const = 0;           // coordinates of a Pose
  virtual int twist_dim() const = 0;     // components of a Twist
  virtual const char* axis_name(int i) const = 0;   // coordinate i, as in scene files ("theta")
  virtual const char* twist_name(int i) const = 0;  // component i ("omega")
  // Coordinates 0 .. length_axes() - 1 (and the twist's first as many components) are lengths
  // (translations); the rest are angles (radians) -- what a scene's units convert.
  virtual int length_axes() const = 0;

  // Planning metric and its KD-tree embedding: distance(a, b) = |embed(a) - embed(b)|.
  virtual double distance(const Pose& a, const Pose& b) const = 0;
  virtual int embedding_dim() const = 0;
  virtual void embed(const Pose& p, double* out) const = 0;
  // embed(to) - embed(from) as the space computes it (a direction of length distance(from, to)).
  virtual void displacement(const Pose& from, const Pose& to, double* out) const = 0;
  // True when distance and displacement are computed from the two embed() points themselves,
  // coordinate by coordinate in order (distance(a, b) = sqrt(sum (ea - eb)^2), displacement = eb - ea),
  // so that points embedded once give them bit for bit (the executor's search over every state).
  virtual bool metric_from_embedding() const { return false; }

  // The feedback law (eq. 7): the unit command from `from` straight towards `to`; zero at `to`.
  virtual Twist feedback(const Pose& from, const Pose& to) const = 0;
  virtual double command_distance(const Pose& a, const Pose& b) const = 0;
  // A lower bound on command_distance from p to any pose of the region.
  virtual double command_distance(const Region& region, const Pose& p) const = 0;
  // The pose a fraction t of the way along the feedback law's noise-free path from `from` to `to`.
  virtual Pose interpolate(const Pose& from, const Pose& to, double t) const = 0;
  // Farthest any point within `radius` of the pivot moves along that path from `from` to `to`.
  virtual double sweep_bound(const Pose& from, const Pose& to, double radius) const = 0;
  // Free motion: the pose after following twist v for time dt.
  virtual Pose integrate(const Pose& p, const Twist& v, double dt) const = 0;

  // A uniform pose in the region, drawing from rng (the draws' order is part of the digests).
  virtual Pose sample(const Region& region, CounterRng& rng) const = 0;
  // The primitive actions: unit twists spread over the directions, `resolution` >= 1 refining.
  virtual std::vector<Twist> actions(int resolution) const = 0;
  // Unit twists that move the body without turning it, spread over every direction: where the
  // waypoint controller looks for the way out of a goal (axis directions exact, so that marching
  // along one changes that coordinate only).
  virtual std::vector<Twist> translations() const = 0;

  // ---- What the space knows of its scenes: nobody asks a space its name (OMPL). ----
  // Largest |coordinate| on `axis` that cmdp computes with; scenes and poses from outside (the
  // command line, Python, a robot's measurements) are held to it.
  virtual double coordinate_limit(int axis) const;
  // The engine (engines/engines.hpp) a scene of this space runs on unless it names another; none.
  virtual std::string default_engine() const { return ""; }
  // Planning parameters a scene of this space plans at unless its plan block (or the command line,
  // or Python's arguments) sets them: method, registry name and value as a plan block writes them.
  // None: the library's defaults (the paper's, for SE2).
  struct PlanDefault {
    const char* method;
    const char* name;
    const char* value;
  };
  virtual std::vector<PlanDefault> plan_defaults() const { return {}; }
  // How the pictures (viz/plots.hpp) show a pose of this space: not at all, in the plane (x, y and
  // the heading), or as three orthographic views of solids.
  enum class Drawing { None, Plane, Views3d };
  virtual Drawing drawing() const { return Drawing::None; }

  // The fixture as a rigid motion of the scene's frame (World::fixture, engine/world.hpp): which
  // motions the space can express -- a shift in x and y, a turn about the vertical --, the motion
  // of a shift (dx, dy) after a turn `angle` about the vertical through `about` (std::invalid_argument
  // for one it cannot express), and a pose and a command taken between the world and the scene's frame.
  struct FixtureMotions {
    bool shift = false, turn = false;
  };
  virtual FixtureMotions fixture_motions() const { return {}; }
  virtual Pose fixture_pose(const Pose& about, double dx, double dy, double angle) const;
  virtual Pose to_fixture_frame(const Pose& fixture, const Pose& pose) const;
  virtual Twist from_fixture_frame(const Pose& fixture, const Twist& command) const;
  // A perturbed world's scene: its obstacles and goal regions moved by that shift and turn.
  virtual void move_fixture(SceneGeometry& parts, std::vector<Region>& goals, const Pose& about, double dx,
                            double dy, double angle) const;

  // The scene's parts (space/parts.hpp) as this space holds them: the body scaled by k about its
  // pivot (why the result is unusable, or nothing); whether the body's true shapes at `pose`
  // overlap an obstacle, no skin; the largest distance from the pivot to a point of the body.
  virtual std::optional<std::string> scale_body(SceneGeometry& parts, double k) const;
  virtual bool collides(const SceneGeometry& parts, const Pose& pose) const;
  virtual double body_radius(const SceneGeometry& parts) const;

  // An empty region of this space's dimension (bounds to be filled).
  Region region(std::string name) const {
    Region r;
    r.name = std::move(name);
    r.dim = dim();
    return r;
  }
};

using SpacePtr = std::shared_ptr<const StateSpace>;

// A random direction (normals per component, normalised) of length `length`; for probing.
Twist random_direction(const StateSpace& space, CounterRng& rng, double length);

}  // namespace cmdp
