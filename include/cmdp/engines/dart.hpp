#pragma once
// A third SE3 engine: DART 6.12 (Debian's libdart), for plans that must survive another contact
// model (issue 33). Rigid contacts with no skin from DART's own detector (axis-aligned boxes only:
// DART 6.12 has no convex-mesh shape), DART's boxed LCP (Dantzig) with its pyramid of friction
// directions; the same quasi-static scheme as Bullet and MuJoCo (the pivot's twist set before
// every substep). Its own target (cmdp::cmdp_dart), linked privately: nothing of DART shows
// here.
#include <memory>
#include <string>

#include "cmdp/engine/simulator.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

// DART's definition struct (docs/engines-3d.md measured these).
struct DartDef {
  // Take steps that provably meet no obstacle (clearance beyond the step's sweep) in closed form.
  bool analytic_free_space = true;
  // No substep moves a point farther (planner units); at least the scene's substeps.
  double max_substep_motion = 0.01;
};

// The definition for `scene` (planner units): substeps of at most 0.01, or where the task's
// clearance c is below 0.02 (bullet_def_for's c), of at most c / 2.
DartDef dart_def_for(const Scene& scene);

// The engine for an SE3 `scene` (copied); std::invalid_argument for a scene of another space, an
// InputError naming the scene's file and the solid for one that is not an axis-aligned box.
std::unique_ptr<Engine> make_dart_engine(const Scene& scene, const DartDef& def = {});
// The same from what a plan file recorded (EngineInfo with name "dart"); InputError naming
// `source` if the name or a parameter is not DART's.
std::unique_ptr<Engine> make_dart_engine(const Scene& scene, const EngineInfo& info, const std::string& source);

}  // namespace cmdp
