// The SE2 scene's parts: planar convex polygons (docs/scene-format.md "SE2").
#include "scene/spaces.hpp"

#include "cmdp/space/se2.hpp"

namespace cmdp {
namespace {

Polygon polygon(const Reader& rd, const YAML::Node& n, const std::string& path) {
  if (n.IsMap() && n.size() == 1 && n.begin()->first.IsScalar()) {
    const std::string kind = n.begin()->first.Scalar();
    if (kind == "box" || kind == "hull" || kind == "prism" || kind == "mesh")
      rd.fail(n, "'" + path + "' is an SE3 solid (" + kind +
                     "): add 'space: se3' to the scene (without it a scene is SE2, whose parts are lists of "
                     "[x, y] vertices)");
  }
  if (!n.IsSequence()) rd.fail(n, "'" + path + "' must be a list of [x, y] vertices");
  Polygon p;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string vp = path + "[" + std::to_string(i) + "]";
    if (i == 0 && n[i].IsSequence() && n[i].size() == 3)
      rd.fail(n[i], "'" + vp + "' has three coordinates, an SE3 vertex: add 'space: se3' to the scene (without it a "
                    "scene is SE2, whose vertices are [x, y])");
    if (!n[i].IsSequence() || n[i].size() != 2) rd.fail(n[i], "'" + vp + "' must be a vertex [x, y]");
    p.push_back({rd.length(n[i][0], vp + "[0]"), rd.length(n[i][1], vp + "[1]")});
  }
  if (rd.surveying()) return p;
  if (auto why = polygon_problem(p)) rd.fail(n, "polygon '" + path + "' " + *why + rd.scale_note());
  return counter_clockwise(p);
}

std::vector<Polygon> polygons(const Reader& rd, const YAML::Node& n, const std::string& path, bool allow_empty) {
  if (!n.IsSequence()) rd.fail(n, "'" + path + "' must be a list of polygons");
  if (!allow_empty && n.size() == 0) rd.fail(n, "'" + path + "' needs at least one polygon");
  if (n.size() > kMaxPolygons)
    rd.fail(n, "'" + path + "' has " + std::to_string(n.size()) + " polygons; at most " + std::to_string(kMaxPolygons) +
                " are supported");
  std::vector<Polygon> out;
  for (size_t i = 0; i < n.size(); ++i) out.push_back(polygon(rd, n[i], path + "[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace

void read_planar_parts(const Reader& rd, const YAML::Node& root, Scene& s) {
  PlanarParts parts;
  parts.body = polygons(rd, rd.require(root, "body", "scene"), "body", false);
  parts.obstacles = polygons(rd, rd.require(root, "obstacles", "scene"), "obstacles", true);
  s.parts = std::move(parts);
}

}  // namespace cmdp
