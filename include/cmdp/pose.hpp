#pragma once
// A pose is a point of the planning state space in that space's coordinates, and a twist a commanded
// velocity in its tangent coordinates (for SE2: (x, y, theta) and (vx, vy, omega) of the grasp
// pivot). Both are fixed-capacity values -- no allocation, trivially copyable -- whose meaning only
// the StateSpace knows (cmdp/space/state_space.hpp); coordinates past the space's dimension are 0.
#include <cmath>

namespace cmdp {

inline constexpr int kMaxCoords = 7;  // SE3 as position + unit quaternion

struct Pose {
  double q[kMaxCoords] = {};
  double& operator[](int i) { return q[i]; }
  double operator[](int i) const { return q[i]; }
};

struct Twist {
  double v[kMaxCoords] = {};
  double& operator[](int i) { return v[i]; }
  double operator[](int i) const { return v[i]; }
  // Euclidean norm of the components, the size of a command.
  double norm() const {
    double s = 0.0;
    for (double c : v) s += c * c;
    return std::sqrt(s);
  }
};

inline Twist operator+(const Twist& a, const Twist& b) {
  Twist t;
  for (int i = 0; i < kMaxCoords; ++i) t.v[i] = a.v[i] + b.v[i];
  return t;
}

}  // namespace cmdp
