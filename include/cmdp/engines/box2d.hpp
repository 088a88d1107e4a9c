#pragma once
// The SE2 engine: Box2D 2.4.1 (chosen by measurement, docs/architecture.md "Physics"). Its own
// target (cmdp::box2d), linked privately: nothing of Box2D shows through this header.
#include <memory>

#include "cmdp/engine/simulator.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

// Box2D's definition struct (Box2D's own style): how cmdp runs the engine, with its defaults.
struct Box2DDef {
  // Skip the engine when the step is provably free motion: no obstacle can be reached, or every
  // contact separates or slides without pressing (Box2D would apply no impulse).
  bool analytic_free_space = true;
  int velocity_iterations = 8;
  int position_iterations = 3;
  // Box2D metres per planner unit. Box2D's skins (0.01 per shape), slop and substep limit are
  // metres: a factor k makes them k times finer against the parts (and the engine's calls about k
  // times longer in contact), so that a tight hole stays open (box2d_def_for).
  double length_factor = 1.0;
};

// The definition for `scene`: where the task's clearance c (`clearance:`, else the true gap at the
// first goal region's centre) is under 0.02 planner units, a length factor of 0.08 / c (the skins'
// sum a quarter of the play), up to 1000; otherwise the defaults.
Box2DDef box2d_def_for(const Scene& scene);

// The engine for `scene` (copied: the engine does not refer to it afterwards).
std::unique_ptr<Engine> make_box2d_engine(const Scene& scene, const Box2DDef& def = {});
// The same from what a plan file recorded (EngineInfo with name "box2d"); InputError naming
// `source` if the name or a parameter is not Box2D's.
std::unique_ptr<Engine> make_box2d_engine(const Scene& scene, const EngineInfo& info, const std::string& source);

// Thickness of Box2D's polygon skin on each shape (b2_polygonRadius).
double box2d_polygon_skin();

}  // namespace cmdp
