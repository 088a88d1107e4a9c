#pragma once
// Parts from CAD for SE3 scenes: triangle meshes in STL (ASCII or binary) or Wavefront OBJ, read
// as convex pieces. The triangles of one of the file's objects (OBJ 'o'/'g', ASCII STL 'solid') are
// joined where they share a vertex (exactly the same coordinates, as exporters write them); each
// connected piece must be convex -- every vertex on or behind the plane of every face, to within
// 1e-5 of the piece's size -- and becomes one Solid (its distinct vertices). A concave piece is
// refused with the face it bulges past: cmdp does not decompose meshes (split the part into convex
// pieces in the CAD tool, or with V-HACD, and export each as an object of its own). Every problem is an InputError naming the file and, for text formats, the line.
#include <string>
#include <vector>

#include "cmdp/geometry.hpp"

namespace cmdp {

struct MeshOptions {
  double scale = 1.0;     // applied first (CAD files are often in millimetres: 0.001)
  Vec3 offset;            // then added (the part's frame to the body frame or the world)
  std::size_t max_piece_vertices = 1000;
  std::size_t max_pieces = 10000;
};

// The convex pieces of the mesh in `path` (.stl or .obj, by extension, case-insensitive).
std::vector<Solid> read_mesh(const std::string& path, const MeshOptions& options = {});
// The same from the file's bytes; `name` gives the format (its extension) and names it in errors.
std::vector<Solid> parse_mesh(const std::string& bytes, const std::string& name, const MeshOptions& options = {});

}  // namespace cmdp
