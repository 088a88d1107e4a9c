#pragma once
// What runs on the robot: a pose in, a unit command out. One instance per rollout thread.
#include <cstdint>
#include <functional>
#include <memory>

#include "cmdp/pose.hpp"

namespace cmdp {

class Controller {
 public:
  virtual ~Controller() = default;
  // Called before each rollout: forget per-rollout state (phases, current targets).
  virtual void reset() {}
  virtual Twist act(const Pose& pose) = 0;
  // Feedback-target searches made so far (the composite executor's; 0 for the others).
  virtual std::uint64_t searches() const { return 0; }
  // Work a controller can do while the robot executes the command it gave (the localizing filter's
  // simulations of that step): run_ahead(true) does it on a thread of the controller's own, so the
  // next act() has only to score the measurement; settle() waits until it is done. The answers are
  // the same bits either way. For a robot's loop (RobotLoop turns it on), not for evaluation's
  // threads, which have the cores already.
  virtual void run_ahead(bool) {}
  virtual void settle() {}
};

using ControllerFactory = std::function<std::unique_ptr<Controller>()>;

}  // namespace cmdp
