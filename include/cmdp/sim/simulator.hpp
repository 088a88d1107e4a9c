#pragma once
// The physics interface the planner sees. One instance per thread: instances are not shared.
#include <cstdint>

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

class Simulator {
 public:
  virtual ~Simulator() = default;

  // One step of quasi-static compliant motion: the pivot follows `command + noise` for `dt`
  // unless contact with Coulomb friction stops or deflects it. Depends on its arguments only.
  virtual Pose propagate(const Pose& pose, const Twist& command, const Twist& noise, double dt) = 0;
  // The true body polygons overlap no obstacle.
  virtual bool is_valid(const Pose& pose) const = 0;
  // The engine would treat the body as touching: clearance(pose) <= tolerance.
  virtual bool in_contact(const Pose& pose, double tolerance = 0.0) const = 0;
  // Signed gap between the engine's contact surfaces (true polygons grown by their skin):
  // > 0 free, <= 0 touching, very negative = penetrating.
  virtual double clearance(const Pose& pose) const = 0;
  // Zero-command steps until the pose is valid or max_iterations steps were taken.
  virtual CoerceResult coerce(const Pose& pose, int max_iterations) = 0;

  const SimStats& stats() const { return stats_; }
  void reset_stats() { stats_ = {}; }

 protected:
  SimStats stats_;
};

}  // namespace cmdp
