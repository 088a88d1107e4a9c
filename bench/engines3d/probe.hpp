#pragma once
// The 3D engines measured for SE3 (issue 14), behind one small interface so that every engine runs
// the same tasks (measure_engines.cpp). Each probe runs the quasi-static velocity-controlled scheme of
// the SE2 simulator: before every substep the body's twist is set to the command, the engine steps,
// and contact removes what it forbids. Worlds are boxes only: static axis-aligned boxes (the plane,
// a plate with a hole) and one dynamic box (the body). No gravity: the command presses.
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace engines3d {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // w, x, y, z

struct StaticBox {
  Vec3 centre, half;
};

struct World3 {
  std::vector<StaticBox> statics;
  Vec3 body_half{0.1, 0.1, 0.1};
  double mu = 0.5;  // Coulomb coefficient between body and statics
};

class Probe {
 public:
  virtual ~Probe() = default;
  // The body at rest at `position` turned by `orientation`.
  virtual void place(const Vec3& position, const Quat& orientation) = 0;
  // One substep of `h` seconds with the body's velocity set to `v` (world frame) and its angular
  // velocity to `w` (world frame) first.
  virtual void substep(const Vec3& v, const Vec3& w, double h) = 0;
  virtual void pose(Vec3& position, Quat& orientation) const = 0;
};

struct ProbeMaker {
  std::string name;     // "bullet 3.24 (double)", ...
  std::unique_ptr<Probe> (*make)(const World3& world);
};

// The probes built into this program (those whose engine CMake found).
std::vector<ProbeMaker> probes();

std::unique_ptr<Probe> make_bullet_probe(const World3& world);    // 10 solver iterations (Bullet's default)
std::unique_ptr<Probe> make_bullet50_probe(const World3& world);  // 50
std::unique_ptr<Probe> make_bullet_hull_probe(const World3& world);  // 50, convex hulls with SAT clipping (cmdp's)
std::unique_ptr<Probe> make_ode_probe(const World3& world);
std::unique_ptr<Probe> make_mujoco_probe(const World3& world);
std::unique_ptr<Probe> make_dart_probe(const World3& world);      // FCL (DART's default detector)
std::unique_ptr<Probe> make_dart_own_probe(const World3& world);  // DART's own detector

}  // namespace engines3d
