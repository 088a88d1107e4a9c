#pragma once
// The geometry of the SE3 engines whose contact surfaces are the true shapes (MuJoCo, DART): validity
// and clearance asked of the Bullet engine's hulls by GJK, its two skins given back, so every SE3
// engine agrees on what free space is and takes the same analytic steps through it.
#include <memory>
#include <string>
#include <utility>

#include "cmdp/engines/bullet.hpp"
#include "engines/se3_engine_simulator.hpp"

namespace cmdp {

// Compiled once per engine, with its model.
struct HullGeometry {
  std::shared_ptr<const Engine> engine;  // Bullet's, never stepping (its checker only)
  double skins = 0.0;                    // what its clearance leaves out: both shapes' skins
  explicit HullGeometry(const Scene& scene) {
    BulletDef def;
    def.analytic_free_space = false;
    engine = make_bullet_engine(scene, def);
    skins = 2.0 * def.margin;
  }
};

// An SE3 engine simulator whose geometric questions go to the hulls; a robust world's fixture moves
// there too (the base class moves the body relative to it in the engine's own step).
class HullGeometrySimulator : public Se3EngineSimulator {
 public:
  void set_world(const World& world) override {
    Se3EngineSimulator::set_world(world);
    geometry_->set_world(world);
  }
  bool is_valid(const Pose& pose) const override { return geometry_->is_valid(pose); }
  double clearance(const Pose& pose) const override { return geometry_->clearance(pose) + skins_; }

 protected:
  HullGeometrySimulator(const Scene& scene, std::string engine_name, bool analytic_free_space, const HullGeometry& hulls)
      : Se3EngineSimulator(scene, std::move(engine_name), analytic_free_space),
        geometry_(hulls.engine->make_simulator()),
        skins_(hulls.skins) {}

 private:
  std::unique_ptr<Simulator> geometry_;
  double skins_;
};

}  // namespace cmdp
