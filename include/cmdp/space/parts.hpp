#pragma once
// A scene's parts as its space holds them: the body in its own frame (origin the grasp pivot) and
// the fixture's obstacles in the world frame. One geometry per scene, its shape type the space's:
// planar convex polygons for SE2, convex solids (the hulls of point sets) for SE3. The space reads,
// checks, moves and collides them (StateSpace); an engine takes the kind it was registered for.
#include <variant>
#include <vector>

#include "cmdp/geometry.hpp"

namespace cmdp {

template <class Shape>
struct Parts {
  std::vector<Shape> body;       // body frame
  std::vector<Shape> obstacles;  // world frame
};
using PlanarParts = Parts<Polygon>;  // counter-clockwise convex polygons
using SolidParts = Parts<Solid>;     // convex hulls in 3D

using SceneGeometry = std::variant<PlanarParts, SolidParts>;

}  // namespace cmdp
