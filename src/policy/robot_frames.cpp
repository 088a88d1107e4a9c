#include "cmdp/policy/robot_frames.hpp"

#include <cmath>

#include "cmdp/geometry.hpp"
#include "cmdp/space/se3.hpp"

namespace cmdp {

const char* to_string(TwistAxes axes) { return axes == TwistAxes::Tool ? "tool" : "base"; }

bool RobotFrames::identity(int dim) const {
  for (int i = 0; i < dim; ++i)
    if (scene_in_base[i] != 0.0 || pivot_in_tool[i] != 0.0) return false;
  return twist_in == TwistAxes::Base;
}

namespace {

// A rigid transform: x -> R x + p (SE2 poses as a turn about z).
struct Rigid {
  se3::Quat q{1.0, 0.0, 0.0, 0.0};
  Vec3 p{0.0, 0.0, 0.0};
};

bool planar(const StateSpace& space) { return space.dim() == 3; }

Vec3 rotate(const se3::Quat& q, const Vec3& v) {
  const se3::Quat r = se3::quat_multiply(se3::quat_multiply(q, {0.0, v.x, v.y, v.z}), se3::quat_conjugate(q));
  return {r[1], r[2], r[3]};
}

Rigid rigid(const StateSpace& space, const Pose& pose) {
  Rigid t;
  if (planar(space)) {
    const double turn[3] = {0.0, 0.0, pose[2]};
    t.q = se3::quat_from_rotvec(turn);
    t.p = {pose[0], pose[1], 0.0};
  } else {
    t.q = se3::quat_from_rotvec(&pose.q[se3::kRx]);
    t.p = {pose[0], pose[1], pose[2]};
  }
  return t;
}

Rigid compose(const Rigid& a, const Rigid& b) {
  const Vec3 moved = rotate(a.q, b.p);
  return {se3::quat_multiply(a.q, b.q), {a.p.x + moved.x, a.p.y + moved.y, a.p.z + moved.z}};
}

Rigid inverse(const Rigid& t) {
  const se3::Quat c = se3::quat_conjugate(t.q);
  const Vec3 back = rotate(c, t.p);
  return {c, {-back.x, -back.y, -back.z}};
}

}  // namespace

Pose pivot_in_scene(const StateSpace& space, const RobotFrames& f, const Pose& tool_in_base) {
  if (f.identity(space.dim())) return tool_in_base;
  const Rigid t = compose(compose(inverse(rigid(space, f.scene_in_base)), rigid(space, tool_in_base)),
                          rigid(space, f.pivot_in_tool));
  Pose out;
  out[0] = t.p.x;
  out[1] = t.p.y;
  if (planar(space)) {
    // Angles add unwrapped, as the plan's theta axis is a line, not a circle.
    out[2] = tool_in_base[2] + f.pivot_in_tool[2] - f.scene_in_base[2];
  } else {
    out[2] = t.p.z;
    se3::rotvec_from_quat(t.q, &out.q[se3::kRx]);
  }
  return out;
}

Twist tool_twist(const StateSpace& space, const RobotFrames& f, const Pose& tool_in_base, const Twist& pivot_twist) {
  if (f.identity(space.dim())) return pivot_twist;
  const bool flat = planar(space);
  const Rigid base_scene = rigid(space, f.scene_in_base), base_tool = rigid(space, tool_in_base);
  const Rigid scene_tool = compose(inverse(base_scene), base_tool);
  const Rigid scene_pivot = compose(scene_tool, rigid(space, f.pivot_in_tool));
  const Vec3 v{pivot_twist[0], pivot_twist[1], flat ? 0.0 : pivot_twist[2]};
  const Vec3 w = flat ? Vec3{0.0, 0.0, pivot_twist[2]} : Vec3{pivot_twist[3], pivot_twist[4], pivot_twist[5]};
  // The tool's origin moves with the pivot plus the turn about the pivot (scene axes).
  const Vec3 lever = sub(scene_tool.p, scene_pivot.p), turn = cross(w, lever);
  Vec3 v_out = rotate(base_scene.q, {v.x + turn.x, v.y + turn.y, v.z + turn.z});
  Vec3 w_out = rotate(base_scene.q, w);
  if (f.twist_in == TwistAxes::Tool) {
    const se3::Quat back = se3::quat_conjugate(base_tool.q);
    v_out = rotate(back, v_out);
    w_out = rotate(back, w_out);
  }
  Twist out;
  out[0] = v_out.x;
  out[1] = v_out.y;
  if (flat) {
    out[2] = w_out.z;
  } else {
    out[2] = v_out.z;
    out[3] = w_out.x;
    out[4] = w_out.y;
    out[5] = w_out.z;
  }
  return out;
}

}  // namespace cmdp
