#pragma once
// What the SE3 engines (Bullet, MuJoCo) share around their own contact step: the quasi-static call
// -- a step that provably meets nothing in closed form, else the engine's substeps -- coercion by
// zero-command steps, a robust world's fixture moved in x and y (the body, relative to it, moved
// back), and the input checks. An engine supplies its step, its friction and its clearance.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "cmdp/engine/simulator.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/space/se3.hpp"

namespace cmdp {

class Se3EngineSimulator : public Simulator {
 public:
  Pose propagate(const Pose& pose, const Twist& command, const Twist& noise, double dt) final {
    ++stats_.calls;
    const Twist v = command + noise;
    require_finite(pose, v, dt);
    if (analytic_ && clearance(pose) > sweep(v, dt) + kAnalyticMargin) return scene_.space->integrate(pose, v, dt);
    ++stats_.engine_calls;
    return from_scene(engine_step(to_scene(pose), v, dt));
  }

  CoerceResult coerce(const Pose& pose, int max_iterations) final {
    require_finite(pose, Twist{}, scene_.physics.dt);
    CoerceResult r{pose, is_valid(pose), 0};
    while (!r.ok && r.iterations < max_iterations) {
      ++stats_.calls;
      ++stats_.engine_calls;
      r.pose = from_scene(engine_step(to_scene(r.pose), Twist{}, scene_.physics.dt));
      ++r.iterations;
      r.ok = is_valid(r.pose);
    }
    return r;
  }

  // A turn or lift of the fixture is refused where the world is declared (engine/world.hpp).
  void set_world(const World& world) override {
    if (world.fixture) {
      const Pose& f = *world.fixture;
      if (f[se3::kZ] != 0.0 || f[se3::kRx] != 0.0 || f[se3::kRy] != 0.0 || f[se3::kRz] != 0.0)
        throw std::invalid_argument("the " + name_ + " engine moves its fixture in x and y only");
    }
    shift_x_ = world.fixture ? (*world.fixture)[se3::kX] : 0.0;
    shift_y_ = world.fixture ? (*world.fixture)[se3::kY] : 0.0;
    set_friction(world.friction >= 0.0 ? world.friction : scene_.physics.friction);
  }

 protected:
  // `scene` must outlive the simulator (the engine's compiled model holds it).
  Se3EngineSimulator(const Scene& scene, std::string engine_name, bool analytic_free_space)
      : scene_(scene), name_(std::move(engine_name)), analytic_(analytic_free_space), radius_(scene.body_radius()) {}

  // One step from a pose relative to the fixture (the scene's frame), through the engine.
  virtual Pose engine_step(const Pose& pose, const Twist& v, double dt) = 0;
  virtual void set_friction(double mu) = 0;

  // Upper bound on how far any body point moves in a step of twist v for dt.
  double sweep(const Twist& v, double dt) const {
    return (std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) +
            radius_ * std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5])) * dt;
  }
  // Poses relative to the fixture and back: a shift of the fixture is the body's opposite shift.
  Pose to_scene(Pose p) const {
    p[se3::kX] -= shift_x_;
    p[se3::kY] -= shift_y_;
    return p;
  }
  Pose from_scene(Pose p) const {
    p[se3::kX] += shift_x_;
    p[se3::kY] += shift_y_;
    return p;
  }

 private:
  // The engines' GJK distance stops within about 4e-4 (measured: 0.99836 for a gap of 0.998): the
  // closed-form step keeps 1e-3 from anything it could touch.
  static constexpr double kAnalyticMargin = 1e-3;

  // Box2D's rule carried over: an engine must not see values a double-precision engine cannot hold.
  void require_finite(const Pose& pose, const Twist& v, double dt) const {
    constexpr double kLimit = 1e6;
    bool ok = std::isfinite(dt) && std::abs(dt) <= kLimit;
    for (int i = 0; i < 6; ++i)
      ok = ok && std::isfinite(pose[i]) && std::isfinite(v[i]) && std::abs(pose[i]) <= kLimit && std::abs(v[i] * dt) <= kLimit;
    if (!ok) throw std::invalid_argument(name_ + " engine: a pose, twist or dt that is not finite or beyond +-1e6");
  }

  const Scene& scene_;
  std::string name_;  // as the registry has it, for messages
  bool analytic_;
  double radius_;  // farthest body point from the pivot
  double shift_x_ = 0.0, shift_y_ = 0.0;  // the fixture's, in this world
};

// An SE3 engine: its compiled model (immutable, with its definition struct as `def`), shared by
// the simulators it makes (each a Sim built from the model), and what a plan file records of it.
template <class Sim, class Model>
class Se3Engine final : public Engine {
 public:
  Se3Engine(std::shared_ptr<const Model> model, EngineInfo info) : m_(std::move(model)), info_(std::move(info)) {}
  std::unique_ptr<Simulator> make_simulator() const override { return std::make_unique<Sim>(m_); }
  std::unique_ptr<GeometryChecker> make_checker() const override { return std::make_unique<Sim>(m_); }
  EngineInfo info() const override { return info_; }
  bool analytic_free_space() const override { return m_->def.analytic_free_space; }

 private:
  std::shared_ptr<const Model> m_;
  EngineInfo info_;
};

}  // namespace cmdp
