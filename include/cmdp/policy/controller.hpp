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
};

using ControllerFactory = std::function<std::unique_ptr<Controller>()>;

}  // namespace cmdp
