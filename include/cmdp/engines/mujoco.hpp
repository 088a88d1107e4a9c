#pragma once
// A second SE3 engine: MuJoCo 2.2.2 (Debian's libmujoco), for plans that must survive another
// contact model (issue 33). Soft, convex contacts as MuJoCo makes them, elliptic friction cones,
// its Newton solver; the same quasi-static scheme as Bullet (the pivot's twist set before every
// substep). Its own target (cmdp::cmdp_mujoco), linked privately: nothing of MuJoCo shows here.
#include <memory>
#include <string>

#include "cmdp/engine/simulator.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

// MuJoCo's definition struct (docs/engines-3d.md measured these).
struct MujocoDef {
  // Take steps that provably meet no obstacle (clearance beyond the step's sweep) in closed form.
  bool analytic_free_space = true;
  // No substep moves a point farther (planner units); at least the scene's substeps.
  double max_substep_motion = 0.01;
  // Contact softness: the time constant of MuJoCo's contact spring in substeps (solref[0] =
  // this x the substep; MuJoCo wants at least 2), critically damped.
  double solref_substeps = 2.0;
  // How hard a contact is: MuJoCo's constraint impedance (solimp's dmin = dmax; MuJoCo's default
  // rises from 0.9 to 0.95), the share of the constraint's reference acceleration it enforces.
  double impedance = 0.999;
  // MuJoCo's no-slip post-pass (opt.noslip_iterations): removes the soft contacts' creep inside
  // the friction cone; 0 is MuJoCo's default (off).
  int noslip_iterations = 0;
  // MuJoCo's multi-point convex collision (mjENBL_MULTICCD): several contact points between two
  // meshes instead of one.
  bool multiccd = false;
};

// The definition for `scene` (planner units): substeps of at most 0.01, or where the task's
// clearance c is below 0.02 (bullet_def_for's c), of at most c / 2.
MujocoDef mujoco_def_for(const Scene& scene);

// The engine for an SE3 `scene` (copied); std::invalid_argument for a scene of another space.
std::unique_ptr<Engine> make_mujoco_engine(const Scene& scene, const MujocoDef& def = {});
// The same from what a plan file recorded (EngineInfo with name "mujoco"); InputError naming
// `source` if the name or a parameter is not MuJoCo's.
std::unique_ptr<Engine> make_mujoco_engine(const Scene& scene, const EngineInfo& info, const std::string& source);

}  // namespace cmdp
