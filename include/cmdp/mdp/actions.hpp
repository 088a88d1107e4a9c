#pragma once
// Primitive action sets built from lattices (a state space picks its own; see StateSpace::actions).
#include <vector>

#include "cmdp/pose.hpp"

namespace cmdp {

// Directions of the integer points on the surface of the cube [-k, k]^dim, normalised, in
// lexicographic order (first component slowest). In 3 dimensions k = 1 gives 26 directions (for SE2:
// 4 pure translations, 2 pure rotations, 4 diagonal translations, 8 translate-and-rotate pairs and
// 8 corners), k = 2 gives 98, k = 3 gives 218; in 2 dimensions k = 1 gives the 8 compass
// directions. Symmetric under sign flips of every axis.
std::vector<Twist> lattice_directions(int dim, int resolution = 1);

}  // namespace cmdp
