#pragma once
// SE3: the pose of the body's grasp pivot as position and orientation, (x, y, z, rx, ry, rz), the
// orientation a rotation vector (axis times angle, the exponential coordinates of the rotation from
// the scene's frame); the twist (vx, vy, vz, wx, wy, wz): the pivot's velocity and the angular
// velocity, both in the scene's frame.
//
// Rotation vectors have no gimbal lock and wrap only at an angle of pi; scenes keep orientations
// within pi/2 of the scene's frame (every region's rotation bounds), where everything below is
// smooth and exact. Regions are boxes in these coordinates: a position box and bounds on each
// rotation-vector component (an orientation region around the nominal orientation).
//
// Planning metric: d(a, b)^2 = |pa - pb|^2 + (4 w sin(theta / 4))^2, theta the angle of the rotation
// between a and b, w the scene's angular weight: Euclidean in the embedding (x, y, z, 2 w q) with q
// the unit quaternion of the orientation (w >= 0: inside pi of the frame), so a KD-tree answers it,
// and 4 sin(theta / 4) = theta (1 - theta^2 / 96 + ...): the weighted rotation angle to within 2.6%
// over the pi/2 of a scene (exact as theta -> 0).
//
// The feedback law flies a straight line in position and the geodesic in rotation (a constant angular
// velocity about the relative rotation's axis), normalised over (dp, phi) as eq. 7 normalises SE2's
// coordinate difference; phi = log(R_to R_from^T).
//
// Actions: the 26 translation directions of the unit lattice and the 6 rotations about the axes
// (32, resolution 1); resolution k > 1: the translation lattice [-k, k]^3 and the rotation lattice
// [-1, 1]^3 (98 + 26 = 124 at k = 2).
#include <array>

#include "cmdp/geometry.hpp"
#include "cmdp/space/state_space.hpp"

namespace cmdp {

namespace se3 {
inline constexpr int kX = 0, kY = 1, kZ = 2, kRx = 3, kRy = 4, kRz = 5;
// Largest rotation angle (from the scene's frame) the space keeps smooth: regions stay within it.
inline constexpr double kMaxAngle = 1.5707963267948966;  // pi / 2

using Quat = std::array<double, 4>;  // w, x, y, z (unit)
Quat quat_from_rotvec(const double r[3]);
// The rotation vector of q (angle in [0, pi]; q and -q give the same).
void rotvec_from_quat(const Quat& q, double out[3]);
Quat quat_multiply(const Quat& a, const Quat& b);
Quat quat_conjugate(const Quat& q);
// The rotation vector of R_to R_from^T: the world-frame rotation that takes `from` to `to`.
void relative_rotvec(const Pose& from, const Pose& to, double out[3]);
// A body-frame point at a pose: R(pose) p + position(pose).
Vec3 place(const Vec3& p, const Pose& pose);
}  // namespace se3

class Se3Space final : public StateSpace {
 public:
  explicit Se3Space(double angular_weight);
  double angular_weight() const { return w_; }

  std::string name() const override { return "se3"; }
  int dim() const override { return 6; }
  int twist_dim() const override { return 6; }
  int length_axes() const override { return 3; }
  const char* axis_name(int i) const override;
  const char* twist_name(int i) const override;
  double distance(const Pose& a, const Pose& b) const override;
  int embedding_dim() const override { return 7; }
  void embed(const Pose& p, double* out) const override;
  void displacement(const Pose& from, const Pose& to, double* out) const override;
  bool metric_from_embedding() const override { return true; }
  Twist feedback(const Pose& from, const Pose& to) const override;
  double command_distance(const Pose& a, const Pose& b) const override;
  double command_distance(const Region& region, const Pose& p) const override;
  Pose interpolate(const Pose& from, const Pose& to, double t) const override;
  double sweep_bound(const Pose& from, const Pose& to, double radius) const override;
  Pose integrate(const Pose& p, const Twist& v, double dt) const override;
  // Uniform in the position box and, within the rotation bounds, uniform in orientation (the Haar
  // measure of SO(3): rotation vectors drawn in the box are kept with probability
  // 2 (1 - cos theta) / theta^2, the measure's density in these coordinates).
  Pose sample(const Region& region, CounterRng& rng) const override;
  std::vector<Twist> actions(int resolution) const override;
  std::vector<Twist> translations() const override;  // the 26 lattice directions, axes exact

  // Lengths within 1000; rotation-vector components within pi/2 (where the space is smooth).
  double coordinate_limit(int axis) const override;
  std::string default_engine() const override { return "bullet"; }
  // Composite plans at 500 contact samples, 4 outcomes per action and 4 flights per option, the
  // sizes measured best on peg_in_hole_3d (docs/se3.md: 100% of 500 trials at 4 rounds; 1000 samples
  // 88%, 2000 samples 55.5% with two rounds; 4 flights per option against 8: the same success on
  // three seeds and the SE3 suite for a fifth fewer engine calls; the library's 5000 samples, M = 8
  // and 8 flights are SE2's); the rounds are sized (refine_rounds auto, mdp/sizing.hpp).
  std::vector<PlanDefault> plan_defaults() const override {
    return {{"composite", "samples", "500"}, {"composite", "samples_per_action", "4"}, {"composite", "option_samples", "4"}};
  }
  Drawing drawing() const override { return Drawing::Views3d; }
  // The fixture shifts in x and y, and does not turn: a turn about the vertical would have to turn
  // the goal's orientation box too, which in rotation-vector coordinates is no box.
  FixtureMotions fixture_motions() const override { return {true, false}; }
  Pose fixture_pose(const Pose& about, double dx, double dy, double angle) const override;
  Pose to_fixture_frame(const Pose& fixture, const Pose& pose) const override;
  Twist from_fixture_frame(const Pose& fixture, const Twist& command) const override;
  void move_fixture(SceneGeometry& parts, std::vector<Region>& goals, const Pose& about, double dx, double dy,
                    double angle) const override;
  // Solids by GJK (solids_overlap), after their bounding boxes meet.
  bool collides(const SceneGeometry& parts, const Pose& pose) const override;

 private:
  double w_;
};

}  // namespace cmdp
