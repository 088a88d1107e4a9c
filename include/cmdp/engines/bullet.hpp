#pragma once
// The SE3 engine: Bullet 3.24 (chosen by measurement, docs/engines-3d.md), Debian's default build
// `bullet`, whose scalars are floats (the measurement ran the double build, bullet-float64). Its
// own target (cmdp::cmdp_bullet), linked privately: nothing of Bullet shows through this header.
// Scenes give it convex solids (Scene::body_solids, obstacle_solids) in an Se3Space.
#include <memory>
#include <string>

#include "cmdp/engine/simulator.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

// Bullet's definition struct: how cmdp runs the engine (docs/engines-3d.md measured these).
struct BulletDef {
  // Take steps that provably meet no obstacle (clearance beyond the step's sweep) in closed form.
  bool analytic_free_space = true;
  int solver_iterations = 50;  // sequential-impulse iterations per substep (Bullet's default: 10)
  double margin = 0.001;       // each shape's skin (Bullet's default 0.04 would round every box)
  // No substep moves a point farther: a first contact sinks in by about its square (docs/engines-3d.md).
  double max_substep_motion = 0.01;
};

// The definition for `scene` (planner units, so fractions of its scale): the skin 0.001 and substeps
// of at most 0.01, or where the task's clearance c is below 0.02, a skin of c / 20 (the skins take
// a tenth of the play) and substeps of at most c / 2 (a first contact then sinks in by a few
// hundredths of c). c is the scene's `clearance:`, else the gap measured at the first goal region's
// centre.
BulletDef bullet_def_for(const Scene& scene);

// The engine for an SE3 `scene` (copied); std::invalid_argument for a scene of another space.
std::unique_ptr<Engine> make_bullet_engine(const Scene& scene, const BulletDef& def = {});
// The same from what a plan file recorded (EngineInfo with name "bullet"); InputError naming
// `source` if the name or a parameter is not Bullet's.
std::unique_ptr<Engine> make_bullet_engine(const Scene& scene, const EngineInfo& info, const std::string& source);

}  // namespace cmdp
