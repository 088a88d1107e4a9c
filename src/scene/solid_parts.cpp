// The SE3 scene's parts: convex solids -- boxes, hulls, prisms and the convex pieces of mesh files
// (docs/scene-format.md "SE3").
#include "scene/spaces.hpp"

#include <filesystem>
#include <optional>

#include "cmdp/mesh.hpp"
#include "cmdp/space/se3.hpp"

namespace cmdp {
namespace {

std::vector<Solid> mesh(const Reader& rd, const YAML::Node& n, const std::string& at);

// Why the convex hull of `s` is no solid (fewer than four points not all on one plane, with a
// thickness of at least 0.01 -- what Bullet's margins leave room for), or nothing.
std::optional<std::string> solid_problem(const Solid& s) {
  if (s.size() < 4) return "needs at least four points";
  // The farthest point from the first, the farthest from their line, the farthest from their plane.
  std::size_t i1 = 0, i2 = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (dot(sub(s[i], s[0]), sub(s[i], s[0])) > dot(sub(s[i1], s[0]), sub(s[i1], s[0]))) i1 = i;
  const Vec3 u = sub(s[i1], s[0]);
  const double len = std::sqrt(dot(u, u));
  if (len < 0.01) return "is smaller than 0.01 across";
  double best = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 c = cross(u, sub(s[i], s[0]));
    if (dot(c, c) > best) best = dot(c, c), i2 = i;
  }
  if (std::sqrt(best) / len < 0.01) return "lies on a line (thinner than 0.01)";
  const Vec3 nrm = cross(u, sub(s[i2], s[0]));
  const double nn = std::sqrt(dot(nrm, nrm));
  best = 0;
  for (const Vec3& v : s) best = std::max(best, std::abs(dot(nrm, sub(v, s[0]))) / nn);
  if (best < 0.01) return "lies in a plane (thinner than 0.01)";
  return std::nullopt;
}

// An SE3 solid: {box: {min: [x, y, z], max: [x, y, z]}}, {hull: [[x, y, z], ...]} (the convex hull of
// the points) or {prism: {sides: N, radius: r, z: [lo, hi], center: [x, y]}} (a regular N-gon about
// the z axis, its first vertex on +x; a cylinder as an N-gon). Every solid becomes its points.
Solid solid(const Reader& rd, const YAML::Node& n, const std::string& path) {
  if (!n.IsMap() || n.size() != 1)
    rd.fail(n, "'" + path +
                   "' must be one of {box: {min, max}}, {hull: [points]}, {prism: {sides, radius, z, center}}, "
                   "{mesh: {file, scale, offset}}");
  const std::string kind = n.begin()->first.IsScalar() ? n.begin()->first.Scalar() : "";
  const YAML::Node body = n.begin()->second;
  const std::string at = path + "." + kind;
  Solid out;
  if (kind == "box") {
    rd.check_keys(body, at, {"min", "max"});
    const Vec3 lo = rd.point(rd.require(body, "min", at), at + ".min"), hi = rd.point(rd.require(body, "max", at), at + ".max");
    if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) rd.fail(body, "'" + at + "' needs min < max on every axis");
    for (int k = 0; k < 8; ++k) out.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
  } else if (kind == "hull") {
    if (!body.IsSequence()) rd.fail(body, "'" + at + "' must be a list of points [x, y, z]");
    if (body.size() > kMaxSolidPoints)
      rd.fail(body, "'" + at + "' has " + std::to_string(body.size()) + " points; at most " + std::to_string(kMaxSolidPoints));
    for (std::size_t i = 0; i < body.size(); ++i) out.push_back(rd.point(body[i], at + "[" + std::to_string(i) + "]"));
  } else if (kind == "prism") {
    rd.check_keys(body, at, {"sides", "radius", "z", "center"});
    const int sides = rd.integer(rd.require(body, "sides", at), at + ".sides");
    if (sides < 3 || sides > 64) rd.fail(body["sides"], "'" + at + ".sides' must be from 3 to 64");
    const double r = rd.number(rd.require(body, "radius", at), at + ".radius");
    if (!(r > 0)) rd.fail(body["radius"], "'" + at + ".radius' must be positive");
    const Interval z = rd.interval(rd.require(body, "z", at), at + ".z", kMaxLength);
    Vec2 c;
    if (body["center"]) {
      const YAML::Node cn = body["center"];
      if (!cn.IsSequence() || cn.size() != 2) rd.fail(cn, "'" + at + ".center' must be a point [x, y]");
      c = {rd.number(cn[0], at + ".center[0]"), rd.number(cn[1], at + ".center[1]")};
    }
    for (int k = 0; k < sides; ++k) {
      const double a = 2 * M_PI * k / sides;
      for (double h : {z.lo, z.hi}) out.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a), h});
    }
  } else {
    rd.fail(n, "'" + path + "': unknown solid '" + kind + "' (box, hull, prism, mesh)");
  }
  if (auto why = solid_problem(out)) rd.fail(n, "solid '" + path + "' " + *why);
  return out;
}

std::vector<Solid> solids(const Reader& rd, const YAML::Node& n, const std::string& path, bool allow_empty) {
  if (!n.IsSequence()) rd.fail(n, "'" + path + "' must be a list of solids");
  if (!allow_empty && n.size() == 0) rd.fail(n, "'" + path + "' needs at least one solid");
  if (n.size() > kMaxPolygons)
    rd.fail(n, "'" + path + "' has " + std::to_string(n.size()) + " solids; at most " + std::to_string(kMaxPolygons) +
                " are supported");
  std::vector<Solid> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string at = path + "[" + std::to_string(i) + "]";
    if (n[i].IsMap() && n[i].size() == 1 && n[i]["mesh"]) {
      for (Solid& piece : mesh(rd, n[i]["mesh"], at + ".mesh")) out.push_back(std::move(piece));
      if (out.size() > kMaxPolygons) rd.fail(n[i], "'" + path + "' has more than " + std::to_string(kMaxPolygons) + " solids");
    } else {
      out.push_back(solid(rd, n[i], at));
    }
  }
  return out;
}

// {mesh: {file: F, scale: k, offset: [x, y, z]}}: the convex pieces of an STL or OBJ file
// (cmdp/mesh.hpp), F relative to the scene file's folder; each point scaled, then offset.
std::vector<Solid> mesh(const Reader& rd, const YAML::Node& n, const std::string& at) {
  rd.check_keys(n, at, {"file", "scale", "offset"});
  const std::string file = rd.text(rd.require(n, "file", at), at + ".file");
  MeshOptions mo;
  if (n["scale"]) {
    mo.scale = rd.number(n["scale"], at + ".scale");
    if (!(mo.scale > 0)) rd.fail(n["scale"], "'" + at + ".scale' must be positive");
  }
  if (n["offset"]) mo.offset = rd.point(n["offset"], at + ".offset");
  mo.max_piece_vertices = kMaxSolidPoints;
  mo.max_pieces = kMaxPolygons;
  std::filesystem::path where(file);
  if (where.is_relative()) where = std::filesystem::path(rd.source()).parent_path() / where;
  const std::string path = where.lexically_normal().string();
  std::error_code ec;  // no devices or pipes (a scene names any path)
  if (!std::filesystem::is_regular_file(path, ec)) rd.fail(n["file"], "'" + at + ".file': cannot open the mesh file " + path);
  std::vector<Solid> pieces;
  try {
    pieces = read_mesh(path, mo);
  } catch (const InputError& e) {  // said at the scene's line, with the mesh file's own place
    rd.fail(n, "'" + at + "': " + e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : "") + ": " + e.reason());
  }
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    for (const Vec3& v : pieces[k])
      if (std::abs(v.x) > kMaxLength || std::abs(v.y) > kMaxLength || std::abs(v.z) > kMaxLength)
        rd.fail(n, "'" + at + "': piece " + std::to_string(k + 1) + " of " + path + " reaches beyond +-" +
                    std::to_string(static_cast<int>(kMaxLength)) + " once scaled and offset");
    if (auto why = solid_problem(pieces[k]))
      rd.fail(n, "'" + at + "': piece " + std::to_string(k + 1) + " of " + path + " " + *why);
  }
  return pieces;
}

bool uses_mesh(const YAML::Node& list) {
  if (!list.IsSequence()) return false;
  for (const YAML::Node& n : list)
    if (n.IsMap() && n["mesh"]) return true;
  return false;
}

YAML::Node hulls(const std::vector<Solid>& solids) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const Solid& s : solids) {
    YAML::Node points(YAML::NodeType::Sequence);
    for (const Vec3& v : s) {
      YAML::Node p(YAML::NodeType::Sequence);
      p.push_back(v.x);
      p.push_back(v.y);
      p.push_back(v.z);
      p.SetStyle(YAML::EmitterStyle::Flow);
      points.push_back(p);
    }
    YAML::Node h(YAML::NodeType::Map);
    h["hull"] = points;
    list.push_back(h);
  }
  return list;
}

// The scene's text with every list that names a mesh file written out as the hulls of its solids,
// so that a plan file holds its scene whole (and reads the same solids, bit for bit) where the mesh
// files are not.
std::string with_meshes_read(const YAML::Node& root, const Scene& s, const std::string& source) {
  YAML::Node copy = YAML::Clone(root);
  if (uses_mesh(root["body"])) copy["body"] = hulls(s.solids().body);
  if (uses_mesh(root["obstacles"])) copy["obstacles"] = hulls(s.solids().obstacles);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << copy;
  return "# " + source + ", its mesh files read into hulls (cmdp)\n" + std::string(out.c_str()) + "\n";
}
}  // namespace

void read_solid_parts(const Reader& rd, const YAML::Node& root, Scene& s) {
  SolidParts parts;
  parts.body = solids(rd, rd.require(root, "body", "scene"), "body", false);
  parts.obstacles = solids(rd, rd.require(root, "obstacles", "scene"), "obstacles", true);
  s.parts = std::move(parts);
  if (uses_mesh(root["body"]) || uses_mesh(root["obstacles"])) s.text = with_meshes_read(root, s, rd.source());
}

}  // namespace cmdp
