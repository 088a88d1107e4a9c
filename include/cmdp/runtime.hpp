#pragma once
// A plan in a robot's control loop (issue 15): load a plan file once, then ask for a command at
// every measured pose. What it links is the library target cmdp::cmdp_runtime -- the pipeline's core,
// Box2D for the executor's free-space test, the plan-file reader -- and not the pictures (Cairo).
// The commands are those `cmdp evaluate` executes: the same executor, made from the same file, so
// a loop that measures the poses `cmdp evaluate` simulates gets its commands bit for bit.
#include <memory>
#include <string>

#include "cmdp/artifact.hpp"
#include "cmdp/engine/simulator.hpp"
#include "cmdp/policy/controller.hpp"
#include "cmdp/policy/robot_loop.hpp"
#include "cmdp/pose.hpp"

namespace cmdp {

// The robot's side of a plan: poses and twists in the scene's own units and the robot's frames, with
// safety limits on every decision (RobotLoop, policy/robot_loop.hpp). Not a Controller, whose poses
// are the planner's.
class PlanRuntime final {
 public:
  // A complete plan file; InputError naming the file for anything else (not HDF5, not a plan, an
  // unfinished build, a damaged array).
  explicit PlanRuntime(const std::string& plan_file);

  // A new execution: a composite plan forgets the feedback flight it was flying, decide()'s step
  // count, stop and fault are cleared.
  void reset() { loop_.reset(); }
  // The command (the plan's action, or the feedback law towards a target) for the tool measured at
  // `pose`, in the robot's base frame and the scene's units (SE2: x, y, theta; SE3: x, y, z and the
  // rotation vector rx, ry, rz of the orientation); with the default frames, the grasp pivot in the
  // scene's frame. The twist is the tool's, in the scene's units per second: a unit command's
  // translation at physics.speed, its rotation at speed / scale rad/s (SceneUnits; for a unitless
  // scene of scale 1 and speed 1 and the default frames, the unit command itself). No status and no
  // limits: a robot calls decide(). InputError for a pose not finite or beyond the scene's limits.
  Twist act(const Pose& pose) { return loop_.act(pose); }
  // The same with whether to go on (policy/supervisor.hpp): a zero command where the pose is in the
  // goal, outside the plan's workspace, stuck, past the step budget, after stop(), or at a fault (a
  // safety limit broken, a measurement not finite: policy/robot_loop.hpp). The budget is the
  // scene's task.step_budget (what `cmdp evaluate` measured) unless set (0: none).
  Decision decide(const Pose& pose) { return loop_.decide(pose); }
  // The same at any loop rate: `seconds` is when the pose was measured (a steady clock, not
  // decreasing). A new plan step begins once the plan's dt has passed since the last began; until
  // then the step's command is held (Supervisor::decide_at). Reached, outside, stopped and faults
  // are told at every measurement.
  Decision decide(const Pose& pose, double seconds) { return loop_.decide(pose, seconds); }
  void stop() { loop_.stop(); }
  void set_step_budget(int steps) { loop_.set_step_budget(steps); }
  // The robot's frames and limits (policy/robot_frames.hpp, robot_loop.hpp), in the scene's units.
  void set_frames(const RobotFrames& frames) { loop_.set_frames(frames); }
  void set_limits(const SafetyLimits& limits) { loop_.set_limits(limits); }
  const RobotFrames& frames() const { return loop_.frames(); }
  const SafetyLimits& limits() const { return loop_.limits(); }
  std::uint64_t searches() const { return controller_->searches(); }
  // Waits for the work the executor does while the robot moves (a localizing plan's simulations of
  // the step just commanded, on a thread of its own: Controller::run_ahead); the next decision then
  // only scores the measurement. A loop need not call it: a decision waits for what it needs.
  void settle() { controller_->settle(); }

  const Scene& scene() const { return artifact_.scene; }
  const Plan& plan() const { return *artifact_.plan; }
  const PlanArtifact& artifact() const { return artifact_; }

 private:
  PlanArtifact artifact_;
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<Controller> controller_;
  RobotLoop loop_;
};

}  // namespace cmdp
