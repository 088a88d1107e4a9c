#pragma once
// The physics interface the algorithms see (MuJoCo's model/data split): an Engine is compiled once
// from a scene and is immutable; each worker thread makes its own Simulator from it (the mutable
// part: scratch space, counters). A GeometryChecker answers the geometric questions only, for
// controllers that need to tell free space from contact without simulating (the composite executor).
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cmdp/engine/world.hpp"
#include "cmdp/pose.hpp"

namespace cmdp {

struct SimStats {
  std::uint64_t calls = 0;         // propagate() calls plus coercion steps
  std::uint64_t engine_calls = 0;  // of those, the ones that ran the physics engine
};

struct CoerceResult {
  Pose pose;
  bool ok = false;     // pose is valid
  int iterations = 0;  // zero-command steps taken
};

// Validity and clearance at a pose. Not thread-safe (instances keep scratch space): one per thread.
class GeometryChecker {
 public:
  virtual ~GeometryChecker() = default;
  // The true body shapes overlap no obstacle.
  virtual bool is_valid(const Pose& pose) const = 0;
  // Signed gap between the engine's contact surfaces (true shapes grown by any skin the engine
  // keeps): > 0 free, <= 0 touching, very negative = penetrating.
  virtual double clearance(const Pose& pose) const = 0;
  // The engine would treat the body as touching: clearance(pose) <= tolerance.
  bool in_contact(const Pose& pose, double tolerance = 0.0) const { return clearance(pose) <= tolerance; }
};

class Simulator : public GeometryChecker {
 public:
  // One step of quasi-static compliant motion: the pivot follows `command + noise` for `dt`
  // unless contact with Coulomb friction stops or deflects it. Depends on its arguments only.
  virtual Pose propagate(const Pose& pose, const Twist& command, const Twist& noise, double dt) = 0;
  // Zero-command steps until the pose is valid or max_iterations steps were taken.
  virtual CoerceResult coerce(const Pose& pose, int max_iterations) = 0;
  // Every later call (propagate, coerce, is_valid, clearance) runs in `world` until the next
  // set_world; poses and twists stay in the scene's frame (robust planning, engine/world.hpp).
  // An engine that cannot change its world refuses any but the nominal one (std::invalid_argument).
  virtual void set_world(const World& world);

  const SimStats& stats() const { return stats_; }
  void reset_stats() { stats_ = {}; }

 protected:
  SimStats stats_;
};

// What a plan file records of the engine that built it, so that the same engine can be made again.
struct EngineInfo {
  std::string name;                                        // e.g. "box2d"
  std::vector<std::pair<std::string, double>> parameters;  // its definition struct, by name
};

// Simulators and checkers do not refer to their engine once made: they may outlive it.
class Engine {
 public:
  virtual ~Engine() = default;
  virtual std::unique_ptr<Simulator> make_simulator() const = 0;
  virtual std::unique_ptr<GeometryChecker> make_checker() const = 0;
  virtual EngineInfo info() const = 0;
  // Whether steps that provably meet no obstacle are taken in closed form (same results, cheaper).
  virtual bool analytic_free_space() const = 0;
};

}  // namespace cmdp
