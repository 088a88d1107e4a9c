#pragma once
// Where a robot measures and commands (issue 34). A plan's poses and twists are the grasp pivot's,
// in the scene's frame; a robot measures its tool (flange or TCP) in its base frame and commands the
// tool. Two fixed transforms, given once, relate the two: where the scene's frame is in the base
// frame, and where the pivot is in the tool frame. Both are poses in the space's coordinates and the
// scene's units (SE2: x, y, theta; SE3: x, y, z and a rotation vector), zero for "the same frame".
//
// The twist out is the tool's: its origin's velocity (the pivot's, plus omega x the lever from the
// pivot to the tool's origin) and its angular velocity, expressed in the base frame's axes
// (a spatial twist at the tool's origin, what Cartesian velocity and impedance interfaces take) or
// in the tool's own axes (a body twist). With both transforms zero and base axes, tool and pivot,
// base and scene are one: the plan's twist unchanged, bit for bit.
#include "cmdp/pose.hpp"
#include "cmdp/space/state_space.hpp"

namespace cmdp {

enum class TwistAxes { Base, Tool };
const char* to_string(TwistAxes axes);  // base, tool

struct RobotFrames {
  Pose scene_in_base;  // the scene's frame in the robot's base frame
  Pose pivot_in_tool;  // the grasp pivot in the tool frame
  TwistAxes twist_in = TwistAxes::Base;
  // Both transforms zero and base axes: nothing to convert.
  bool identity(int dim) const;
};

// The pivot's pose in the scene's frame, the tool measured at `tool_in_base` (scene units).
Pose pivot_in_scene(const StateSpace& space, const RobotFrames& frames, const Pose& tool_in_base);
// The tool's twist in frames.twist_in's axes for the pivot's twist `pivot_twist` (scene frame, scene
// units per second), the tool at `tool_in_base`.
Twist tool_twist(const StateSpace& space, const RobotFrames& frames, const Pose& tool_in_base, const Twist& pivot_twist);

}  // namespace cmdp
