#pragma once
// SE2 poses of the body frame (origin = grasp pivot) and commanded twists of that pivot.
#include <cmath>

namespace cmdp {

struct Pose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // radians; the state space is a box in R^3, angles are not wrapped
};

// Velocity of the pivot in the world frame and angular velocity, per unit time.
struct Twist {
  double vx = 0.0;
  double vy = 0.0;
  double omega = 0.0;
  double norm() const { return std::sqrt(vx * vx + vy * vy + omega * omega); }
};

inline Twist operator+(const Twist& a, const Twist& b) { return {a.vx + b.vx, a.vy + b.vy, a.omega + b.omega}; }

// The planning metric: Euclidean on (x, y, w * theta).
inline double distance(const Pose& a, const Pose& b, double angular_weight) {
  const double dx = a.x - b.x, dy = a.y - b.y, dt = angular_weight * (a.theta - b.theta);
  return std::sqrt(dx * dx + dy * dy + dt * dt);
}

}  // namespace cmdp
