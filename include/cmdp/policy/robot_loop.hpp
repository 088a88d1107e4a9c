#pragma once
// A plan's executor as a robot's control loop sees it (issue 34): the tool measured in the robot's
// base frame and the scene's units in, a decision out -- the tool's twist in the axes the robot wants
// and whether to go on (policy/supervisor.hpp) -- with safety limits checked on every decision.
// PlanRuntime (cmdp/runtime.hpp), cmdp_act and Python's Controller are this class over a plan file.
//
// A limit broken is a fault: a zero command with status `fault` and the reason, and every decision
// after it the same until reset() -- never a command outside the limits. A measured pose or time that
// is not finite, a pose beyond the scene's coordinate limits and a time that goes back are faults too:
// a loop's bad measurement stops the robot, it does not throw.
#include <string>
#include <vector>

#include "cmdp/policy/robot_frames.hpp"
#include "cmdp/policy/supervisor.hpp"
#include "cmdp/space/region.hpp"

namespace cmdp {

// Every limit in the scene's units, in the robot's frames; 0 (or an empty box): no such limit.
struct SafetyLimits {
  std::vector<Interval> box;       // the tool's position in the base frame: x, y (SE3: and z)
  double max_speed = 0.0;          // of the tool's origin, units per second
  double max_angular_speed = 0.0;  // rad/s
  double watchdog = 0.0;           // seconds at most between timed measurements
  double max_jump = 0.0;           // the tool's position between two measurements
  double max_jump_angle = 0.0;     // its orientation between two measurements, radians
};

class RobotLoop {
 public:
  // step_budget as Supervisor's (0: none).
  RobotLoop(const Scene& scene, Controller& controller, int step_budget);

  // InputError("runtime", 0, ...) for a transform that is not finite or beyond the scene's limits.
  void set_frames(const RobotFrames& frames);
  // InputError("runtime", 0, ...) for a negative or non-finite limit, or a box that is not one
  // [lo, hi] per length axis with lo <= hi.
  void set_limits(const SafetyLimits& limits);
  const RobotFrames& frames() const { return frames_; }
  const SafetyLimits& limits() const { return limits_; }

  // One plan step per call (Supervisor::decide), for the tool measured at `tool_in_base`.
  Decision decide(const Pose& tool_in_base);
  // At any loop rate: `seconds` is when the pose was measured (Supervisor::decide_at).
  Decision decide(const Pose& tool_in_base, double seconds);
  // The executor's command alone -- no status, no limits, for studies; a robot calls decide(). An
  // InputError for a pose that is not finite or beyond the scene's limits.
  Twist act(const Pose& tool_in_base);

  void stop() { supervisor_.stop(); }
  void reset();  // a new execution; clears a fault
  void set_step_budget(int steps) { supervisor_.set_step_budget(steps); }
  int steps() const { return supervisor_.steps(); }

 private:
  Decision decision(const Pose& tool_in_base, const double* seconds);
  Decision fault(std::string reason);
  std::string measurement_fault(const Pose& tool_in_base, const double* seconds) const;
  std::string command_fault(const Twist& twist) const;

  const Scene* scene_;
  Controller* controller_;
  Supervisor supervisor_;
  RobotFrames frames_;
  SafetyLimits limits_;
  std::string fault_;         // the fault that stopped this execution ("" none)
  bool measured_ = false;     // last_ holds this execution's previous measurement
  Pose last_;
  bool timed_ = false;        // last_t_ holds its time
  double last_t_ = 0.0;
};

}  // namespace cmdp
