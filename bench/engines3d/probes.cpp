// The probes CMake found an engine for (CMDP_PROBE_* definitions, bench/engines3d/CMakeLists.txt).
#include "probe.hpp"

namespace engines3d {

std::vector<ProbeMaker> probes() {
  std::vector<ProbeMaker> out;
#ifdef CMDP_PROBE_BULLET
  out.push_back({"bullet 3.24", &make_bullet_probe});
  out.push_back({"bullet, 50 iterations", &make_bullet50_probe});
  out.push_back({"bullet, hulls + SAT", &make_bullet_hull_probe});
#endif
#ifdef CMDP_PROBE_ODE
  out.push_back({"ode 0.16", &make_ode_probe});
#endif
#ifdef CMDP_PROBE_DART
  out.push_back({"dart 6.12 (fcl)", &make_dart_probe});
  out.push_back({"dart, own detector", &make_dart_own_probe});
#endif
#ifdef CMDP_PROBE_MUJOCO
  out.push_back({"mujoco 2.2.2", &make_mujoco_probe});
#endif
  return out;
}

}  // namespace engines3d
