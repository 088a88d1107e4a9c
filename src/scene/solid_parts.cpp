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
// thickness of at least rd.min_size() -- what Bullet's margins leave room for), or nothing.
std::optional<std::string> solid_problem(const Reader& rd, const Solid& s) {
  if (rd.surveying()) return std::nullopt;
  if (s.size() < 4) return "needs at least four points";
  const double least = rd.min_size();
  // The farthest point from the first, the farthest from their line, the farthest from their plane.
  std::size_t i1 = 0, i2 = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (dot(sub(s[i], s[0]), sub(s[i], s[0])) > dot(sub(s[i1], s[0]), sub(s[i1], s[0]))) i1 = i;
  const Vec3 u = sub(s[i1], s[0]);
  const double len = std::sqrt(dot(u, u));
  if (len <= 0 || len < least) return "is smaller than " + rd.in_file_units(least) + " across";
  double best = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 c = cross(u, sub(s[i], s[0]));
    if (dot(c, c) > best) best = dot(c, c), i2 = i;
  }
  if (std::sqrt(best) / len <= 0 || std::sqrt(best) / len < least)
    return "lies on a line (thinner than " + rd.in_file_units(least) + ")";
  const Vec3 nrm = cross(u, sub(s[i2], s[0]));
  const double nn = std::sqrt(dot(nrm, nrm));
  best = 0;
  for (const Vec3& v : s) best = std::max(best, std::abs(dot(nrm, sub(v, s[0]))) / nn);
  if (best <= 0 || best < least) return "lies in a plane (thinner than " + rd.in_file_units(least) + ")";
  return std::nullopt;
}

// A point or a length in the file's units (the solids are read in them, so that a plan file's copy
// of the scene holds them as written; read_solid_parts converts), within the limits the reader
// holds in planner units.
double file_length(const Reader& rd, const YAML::Node& n, const std::string& path) {
  return rd.number(n, path, -rd.max_length() * rd.scale(), rd.max_length() * rd.scale());
}
Vec3 file_point(const Reader& rd, const YAML::Node& n, const std::string& path) {
  if (!n.IsSequence() || n.size() != 3) rd.fail(n, "'" + path + "' must be a point [x, y, z]");
  return {file_length(rd, n[0], path + "[0]"), file_length(rd, n[1], path + "[1]"), file_length(rd, n[2], path + "[2]")};
}
Solid to_planner(const Reader& rd, Solid s) {
  for (Vec3& v : s) v = {rd.to_planner(v.x), rd.to_planner(v.y), rd.to_planner(v.z)};
  return s;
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
    const Vec3 lo = file_point(rd, rd.require(body, "min", at), at + ".min"),
               hi = file_point(rd, rd.require(body, "max", at), at + ".max");
    if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) rd.fail(body, "'" + at + "' needs min < max on every axis");
    for (int k = 0; k < 8; ++k) out.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
  } else if (kind == "hull") {
    if (!body.IsSequence()) rd.fail(body, "'" + at + "' must be a list of points [x, y, z]");
    if (body.size() > kMaxSolidPoints)
      rd.fail(body, "'" + at + "' has " + std::to_string(body.size()) + " points; at most " + std::to_string(kMaxSolidPoints));
    for (std::size_t i = 0; i < body.size(); ++i) out.push_back(file_point(rd, body[i], at + "[" + std::to_string(i) + "]"));
  } else if (kind == "prism") {
    rd.check_keys(body, at, {"sides", "radius", "z", "center"});
    const int sides = rd.integer(rd.require(body, "sides", at), at + ".sides");
    if (sides < 3 || sides > 64) rd.fail(body["sides"], "'" + at + ".sides' must be from 3 to 64");
    const double r = file_length(rd, rd.require(body, "radius", at), at + ".radius");
    if (!(r > 0)) rd.fail(body["radius"], "'" + at + ".radius' must be positive");
    const Interval z = rd.interval(rd.require(body, "z", at), at + ".z", rd.max_length() * rd.scale());
    Vec2 c;
    if (body["center"]) {
      const YAML::Node cn = body["center"];
      if (!cn.IsSequence() || cn.size() != 2) rd.fail(cn, "'" + at + ".center' must be a point [x, y]");
      c = {file_length(rd, cn[0], at + ".center[0]"), file_length(rd, cn[1], at + ".center[1]")};
    }
    for (int k = 0; k < sides; ++k) {
      const double a = 2 * M_PI * k / sides;
      for (double h : {z.lo, z.hi}) out.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a), h});
    }
  } else {
    rd.fail(n, "'" + path + "': unknown solid '" + kind + "' (box, hull, prism, mesh)");
  }
  if (auto why = solid_problem(rd, to_planner(rd, out))) rd.fail(n, "solid '" + path + "' " + *why);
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
  if (n["offset"]) mo.offset = file_point(rd, n["offset"], at + ".offset");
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
    for (const Vec3& v : to_planner(rd, pieces[k]))
      if (std::abs(v.x) > rd.max_length() || std::abs(v.y) > rd.max_length() || std::abs(v.z) > rd.max_length())
        rd.fail(n, "'" + at + "': piece " + std::to_string(k + 1) + " of " + path + " reaches beyond +-" +
                    rd.in_file_units(rd.max_length()) + " once scaled and offset");
    if (auto why = solid_problem(rd, to_planner(rd, pieces[k])))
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

// The scene's text with every list that names a mesh file written out as the hulls of its solids
// (in the file's units, as read), so that a plan file holds its scene whole (and reads the same
// solids, bit for bit) where the mesh files are not.
std::string with_meshes_read(const YAML::Node& root, const SolidParts& as_read, const std::string& source) {
  YAML::Node copy = YAML::Clone(root);
  if (uses_mesh(root["body"])) copy["body"] = hulls(as_read.body);
  if (uses_mesh(root["obstacles"])) copy["obstacles"] = hulls(as_read.obstacles);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << copy;
  return "# " + source + ", its mesh files read into hulls (cmdp)\n" + std::string(out.c_str()) + "\n";
}
}  // namespace

void read_solid_parts(const Reader& rd, const YAML::Node& root, Scene& s) {
  SolidParts as_read;
  as_read.body = solids(rd, rd.require(root, "body", "scene"), "body", false);
  as_read.obstacles = solids(rd, rd.require(root, "obstacles", "scene"), "obstacles", true);
  if (uses_mesh(root["body"]) || uses_mesh(root["obstacles"])) s.text = with_meshes_read(root, as_read, rd.source());
  SolidParts parts;
  for (const Solid& b : as_read.body) parts.body.push_back(to_planner(rd, b));
  for (const Solid& o : as_read.obstacles) parts.obstacles.push_back(to_planner(rd, o));
  s.parts = std::move(parts);
}

}  // namespace cmdp
