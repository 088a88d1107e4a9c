#pragma once
// The primitive action set: unit commands (vx, vy, omega) spread uniformly over the sphere.
#include <vector>

#include "cmdp/pose.hpp"

namespace cmdp {

// Directions of the integer points on the surface of the cube [-k, k]^3, normalised. k = 1 gives
// 26 actions: 4 pure translations, 2 pure rotations, 4 diagonal translations, 8 translate-and-rotate
// pairs and 8 corners; k = 2 gives 98, k = 3 gives 218. Symmetric under sign flips of every axis.
std::vector<Twist> make_action_set(int resolution = 1);

}  // namespace cmdp
