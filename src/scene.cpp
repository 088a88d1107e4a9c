#include "cmdp/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "cmdp/error.hpp"
#include "cmdp/mesh.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/parameters.hpp"
#include "cmdp/space/se3.hpp"

namespace cmdp {
namespace {
// What a scene may hold. Box2D computes in single precision: beyond these magnitudes its contact
// tolerances (0.005) and skins (0.01) are lost to rounding, and a value that a float cannot hold
// aborts inside the engine. A scene is refused at its line instead.
constexpr double kMaxLength = 1000.0;      // |x|, |y| of every vertex and region bound; the angular weight
constexpr double kMaxAngle = 100.0;        // |theta| (radians) of every region bound
constexpr double kMaxFriction = 100.0;
constexpr double kMaxDt = 10.0;
constexpr double kMaxSigma = 100.0;        // noise per unit command
constexpr int kMaxStepBudget = 1000000;
constexpr std::size_t kMaxPolygons = 10000;
constexpr std::size_t kMaxSceneBytes = 16u << 20;

constexpr std::size_t kMaxSolidPoints = 1000;

// Lengths up to kMaxLength; angles: SE2's theta up to kMaxAngle, SE3's rotation-vector components up
// to pi/2 (where the space is smooth, space/se3.hpp).
double axis_limit(const StateSpace& space, int axis) {
  if (space.name() == "se3") return axis >= se3::kRx ? se3::kMaxAngle : kMaxLength;
  return axis == se2::kTheta ? kMaxAngle : kMaxLength;
}
}  // namespace

double coordinate_limit(const Scene& scene, int axis) { return axis_limit(*scene.space, axis); }

void check_pose(const Scene& scene, const Pose& pose, const std::string& source, int line, const std::string& what) {
  for (int i = 0; i < scene.space->dim(); ++i) {
    const double limit = coordinate_limit(scene, i);
    if (!std::isfinite(pose[i]) || std::abs(pose[i]) > limit) {
      char b[64];
      std::snprintf(b, sizeof b, "%g", limit);
      throw InputError(source, line, what + ": " + scene.space->axis_name(i) + " must be a finite number within +-" + b);
    }
  }
}

namespace {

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

// Reads YAML nodes into typed values; every failure names the file, the line and the key path.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const YAML::Mark m = at.Mark();
    throw InputError(source_, m.line >= 0 ? m.line + 1 : 0, what);
  }

  void require_map(const YAML::Node& n, const std::string& path) const {
    if (!n.IsMap()) fail(n, "'" + path + "' must be a mapping of keys to values");
  }

  // Unknown and duplicate keys are errors: a typo must not silently fall back to a default.
  void check_keys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed) const {
    require_map(map, path);
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (!it->first.IsScalar()) fail(it->first, "keys of '" + path + "' must be plain names");
      const std::string key = it->first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(it->first, "unknown key '" + key + "' in '" + path + "' (allowed: " + list + ")");
      }
      if (!seen.insert(key).second) fail(it->first, "duplicate key '" + key + "' in '" + path + "'");
    }
  }

  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& path) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) fail(map, "missing key '" + key + "' in '" + path + "'");
    return n;
  }

  // A finite number within [lo, hi] (what the engines can compute with; see kMaxLength).
  double number(const YAML::Node& n, const std::string& path, double lo = -kMaxLength, double hi = kMaxLength) const {
    if (!n.IsScalar()) fail(n, "'" + path + "' must be a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, "'" + path + "' must be a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(n, "'" + path + "' must be a finite number, got '" + n.Scalar() + "'");
    if (v < lo || v > hi) {
      std::ostringstream os;
      os << "'" << path << "' must lie within [" << lo << ", " << hi << "], got " << n.Scalar();
      fail(n, os.str());
    }
    return v;
  }

  int integer(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, "'" + path + "' must be an integer");
    try {
      return n.as<int>();
    } catch (const YAML::Exception&) {
      fail(n, "'" + path + "' must be an integer, got '" + n.Scalar() + "'");
    }
  }

  std::string text(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, "'" + path + "' must be a string");
    return n.Scalar();
  }

  Interval interval(const YAML::Node& n, const std::string& path, double limit) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, "'" + path + "' must be a pair [lo, hi]");
    Interval iv{number(n[0], path + "[0]", -limit, limit), number(n[1], path + "[1]", -limit, limit)};
    if (!(iv.lo < iv.hi)) {
      std::ostringstream os;
      os << "'" << path << "' is empty: [" << iv.lo << ", " << iv.hi << "] needs lo < hi";
      fail(n, os.str());
    }
    return iv;
  }

  Polygon polygon(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence()) fail(n, "'" + path + "' must be a list of [x, y] vertices");
    Polygon p;
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string vp = path + "[" + std::to_string(i) + "]";
      if (!n[i].IsSequence() || n[i].size() != 2) fail(n[i], "'" + vp + "' must be a vertex [x, y]");
      p.push_back({number(n[i][0], vp + "[0]"), number(n[i][1], vp + "[1]")});
    }
    if (auto why = polygon_problem(p)) fail(n, "polygon '" + path + "' " + *why);
    return counter_clockwise(p);
  }

  std::vector<Polygon> polygons(const YAML::Node& n, const std::string& path, bool allow_empty) const {
    if (!n.IsSequence()) fail(n, "'" + path + "' must be a list of polygons");
    if (!allow_empty && n.size() == 0) fail(n, "'" + path + "' needs at least one polygon");
    if (n.size() > kMaxPolygons)
      fail(n, "'" + path + "' has " + std::to_string(n.size()) + " polygons; at most " + std::to_string(kMaxPolygons) +
                  " are supported");
    std::vector<Polygon> out;
    for (size_t i = 0; i < n.size(); ++i) out.push_back(polygon(n[i], path + "[" + std::to_string(i) + "]"));
    return out;
  }

  Vec3 point(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, "'" + path + "' must be a point [x, y, z]");
    return {number(n[0], path + "[0]"), number(n[1], path + "[1]"), number(n[2], path + "[2]")};
  }

  // An SE3 solid: {box: {min: [x, y, z], max: [x, y, z]}}, {hull: [[x, y, z], ...]} (the convex hull of
  // the points) or {prism: {sides: N, radius: r, z: [lo, hi], center: [x, y]}} (a regular N-gon about
  // the z axis, its first vertex on +x; a cylinder as an N-gon). Every solid becomes its points.
  Solid solid(const YAML::Node& n, const std::string& path) const {
    if (!n.IsMap() || n.size() != 1)
      fail(n, "'" + path + "' must be one of {box: {min, max}}, {hull: [points]}, {prism: {sides, radius, z, center}}");
    const std::string kind = n.begin()->first.IsScalar() ? n.begin()->first.Scalar() : "";
    const YAML::Node body = n.begin()->second;
    const std::string at = path + "." + kind;
    Solid out;
    if (kind == "box") {
      check_keys(body, at, {"min", "max"});
      const Vec3 lo = point(require(body, "min", at), at + ".min"), hi = point(require(body, "max", at), at + ".max");
      if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) fail(body, "'" + at + "' needs min < max on every axis");
      for (int k = 0; k < 8; ++k) out.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
    } else if (kind == "hull") {
      if (!body.IsSequence()) fail(body, "'" + at + "' must be a list of points [x, y, z]");
      if (body.size() > kMaxSolidPoints)
        fail(body, "'" + at + "' has " + std::to_string(body.size()) + " points; at most " + std::to_string(kMaxSolidPoints));
      for (std::size_t i = 0; i < body.size(); ++i) out.push_back(point(body[i], at + "[" + std::to_string(i) + "]"));
    } else if (kind == "prism") {
      check_keys(body, at, {"sides", "radius", "z", "center"});
      const int sides = integer(require(body, "sides", at), at + ".sides");
      if (sides < 3 || sides > 64) fail(body["sides"], "'" + at + ".sides' must be from 3 to 64");
      const double r = number(require(body, "radius", at), at + ".radius");
      if (!(r > 0)) fail(body["radius"], "'" + at + ".radius' must be positive");
      const Interval z = interval(require(body, "z", at), at + ".z", kMaxLength);
      Vec2 c;
      if (body["center"]) {
        const YAML::Node cn = body["center"];
        if (!cn.IsSequence() || cn.size() != 2) fail(cn, "'" + at + ".center' must be a point [x, y]");
        c = {number(cn[0], at + ".center[0]"), number(cn[1], at + ".center[1]")};
      }
      for (int k = 0; k < sides; ++k) {
        const double a = 2 * M_PI * k / sides;
        for (double h : {z.lo, z.hi}) out.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a), h});
      }
    } else {
      fail(n, "'" + path + "': unknown solid '" + kind + "' (box, hull, prism)");
    }
    if (auto why = solid_problem(out)) fail(n, "solid '" + path + "' " + *why);
    return out;
  }

  std::vector<Solid> solids(const YAML::Node& n, const std::string& path, bool allow_empty) const {
    if (!n.IsSequence()) fail(n, "'" + path + "' must be a list of solids");
    if (!allow_empty && n.size() == 0) fail(n, "'" + path + "' needs at least one solid");
    if (n.size() > kMaxPolygons)
      fail(n, "'" + path + "' has " + std::to_string(n.size()) + " solids; at most " + std::to_string(kMaxPolygons) +
                  " are supported");
    std::vector<Solid> out;
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string at = path + "[" + std::to_string(i) + "]";
      if (n[i].IsMap() && n[i].size() == 1 && n[i]["mesh"]) {
        for (Solid& piece : mesh(n[i]["mesh"], at + ".mesh")) out.push_back(std::move(piece));
        if (out.size() > kMaxPolygons) fail(n[i], "'" + path + "' has more than " + std::to_string(kMaxPolygons) + " solids");
      } else {
        out.push_back(solid(n[i], at));
      }
    }
    return out;
  }

  // {mesh: {file: F, scale: k, offset: [x, y, z]}}: the convex pieces of an STL or OBJ file
  // (cmdp/mesh.hpp), F relative to the scene file's folder; each point scaled, then offset.
  std::vector<Solid> mesh(const YAML::Node& n, const std::string& at) const {
    check_keys(n, at, {"file", "scale", "offset"});
    const std::string file = text(require(n, "file", at), at + ".file");
    MeshOptions mo;
    if (n["scale"]) {
      mo.scale = number(n["scale"], at + ".scale");
      if (!(mo.scale > 0)) fail(n["scale"], "'" + at + ".scale' must be positive");
    }
    if (n["offset"]) mo.offset = point(n["offset"], at + ".offset");
    mo.max_piece_vertices = kMaxSolidPoints;
    mo.max_pieces = kMaxPolygons;
    std::filesystem::path where(file);
    if (where.is_relative()) where = std::filesystem::path(source_).parent_path() / where;
    const std::string path = where.lexically_normal().string();
    std::error_code ec;  // no devices or pipes (a scene names any path)
    if (!std::filesystem::is_regular_file(path, ec)) fail(n["file"], "'" + at + ".file': cannot open the mesh file " + path);
    std::vector<Solid> pieces;
    try {
      pieces = read_mesh(path, mo);
    } catch (const InputError& e) {  // said at the scene's line, with the mesh file's own place
      fail(n, "'" + at + "': " + e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : "") + ": " + e.reason());
    }
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      for (const Vec3& v : pieces[k])
        if (std::abs(v.x) > kMaxLength || std::abs(v.y) > kMaxLength || std::abs(v.z) > kMaxLength)
          fail(n, "'" + at + "': piece " + std::to_string(k + 1) + " of " + path + " reaches beyond +-" +
                      std::to_string(static_cast<int>(kMaxLength)) + " once scaled and offset");
      if (auto why = solid_problem(pieces[k]))
        fail(n, "'" + at + "': piece " + std::to_string(k + 1) + " of " + path + " " + *why);
    }
    return pieces;
  }

  // A box over the space's coordinates, each read by its axis name.
  Region region(const StateSpace& space, const YAML::Node& n, const std::string& path, bool named) const {
    std::vector<std::string> keys;
    for (int a = 0; a < space.dim(); ++a) keys.push_back(space.axis_name(a));
    if (named) keys.push_back("name");
    check_keys(n, path, keys);
    Region r = space.region("");
    for (int a = 0; a < space.dim(); ++a)
      r.axis[a] = interval(require(n, space.axis_name(a), path), path + "." + space.axis_name(a), axis_limit(space, a));
    if (named && n["name"]) r.name = text(n["name"], path + ".name");
    return r;
  }

 private:
  std::string source_;
};

bool inside(const Interval& inner, const Interval& outer) { return outer.lo <= inner.lo && inner.hi <= outer.hi; }

// A region whose every pose on a grid collides holds no valid pose worth planning for. The grid
// has 15 values per axis in SE2, 5 in SE3's six (15625 poses); its centre is tried first. SE3's GJK
// tests are bounded (2e7 vertex visits, about 0.1 s; the grid then strided): a region found in
// collision that far is given the benefit of the doubt, and the sampler reports it if it cannot draw
// a valid state there.
bool region_has_valid_pose(const Scene& scene, const Region& r) {
  const int dim = scene.space->dim(), grid = dim <= 3 ? 15 : 5;
  Pose centre;
  for (int a = 0; a < dim; ++a) centre[a] = 0.5 * (r.axis[a].lo + r.axis[a].hi);
  if (!collides(scene, centre)) return true;
  long total = 1;
  for (int a = 0; a < dim; ++a) total *= grid;
  std::size_t body_points = 0, obstacle_points = 0;  // a pose's GJK tests visit about these
  for (const Solid& b : scene.body_solids) body_points += b.size();
  for (const Solid& o : scene.obstacle_solids) obstacle_points += o.size();
  const double per_pose = static_cast<double>(body_points * scene.obstacle_solids.size() +
                                              obstacle_points * scene.body_solids.size());
  const long stride = per_pose > 0 ? std::max(1L, static_cast<long>(std::ceil(total * per_pose / 2e7))) : 1;
  for (long n = 0; n < total; n += stride) {
    Pose p;
    for (long a = 0, rest = n; a < dim; ++a, rest /= grid)
      p[static_cast<int>(a)] = r.axis[a].lo + r.axis[a].width() * static_cast<double>(rest % grid) / (grid - 1);
    if (!collides(scene, p)) return true;
  }
  return false;
}

void check_region(const Reader& rd, const Scene& s, const YAML::Node& node, const Region& r, const std::string& what) {
  for (int a = 0; a < r.dim; ++a) {
    const Interval &in = r.axis[a], &ws = s.workspace.axis[a];
    if (!inside(in, ws)) {
      std::ostringstream os;
      os << what << " is outside the workspace: " << s.space->axis_name(a) << " [" << in.lo << ", " << in.hi
         << "] is not within [" << ws.lo << ", " << ws.hi << "]";
      rd.fail(node, os.str());
    }
  }
  if (!region_has_valid_pose(s, r))
    rd.fail(node, what + " is entirely in collision with the obstacles");
}

// `plan: {composite: {samples: 500, ...}, full: {...}}`: each value checked as its flag's would be.
void read_plan_defaults(const Reader& rd, const YAML::Node& plan, Scene& s) {
  std::vector<std::string> methods;
  for (Method m : {Method::Full, Method::Composite, Method::Sarsa, Method::Waypoint}) methods.push_back(to_string(m));
  rd.check_keys(plan, "plan", methods);
  for (auto it = plan.begin(); it != plan.end(); ++it) {
    const Method method = *parse_method(it->first.Scalar());
    const std::string at = "plan." + it->first.Scalar();
    std::vector<std::string> names;
    for (const Parameter& p : parameters())
      if (p.applies_to(method)) names.push_back(p.name);
    rd.check_keys(it->second, at, names);
    PlanOptions check = default_options(method);
    for (auto kv = it->second.begin(); kv != it->second.end(); ++kv) {
      const std::string name = kv->first.Scalar(), path = at + "." + name;
      if (!kv->second.IsScalar()) rd.fail(kv->second, "'" + path + "' must be a single value");
      const Parameter& p = *find_parameter(name);
      try {
        set_parameter(check, p, parse_parameter(p, kv->second.Scalar()));
      } catch (const std::invalid_argument& e) {
        rd.fail(kv->second, "'" + path + "' " + e.what());
      }
      s.plan_defaults.push_back({method, name, kv->second.Scalar()});
    }
  }
}

}  // namespace

int Scene::goal_index(const Pose& p) const {
  for (size_t i = 0; i < goals.size(); ++i)
    if (goals[i].contains(p)) return static_cast<int>(i);
  return -1;
}

double Scene::body_radius() const {
  double r = 0.0;
  for (const auto& poly : body)
    for (const auto& v : poly) r = std::max(r, std::hypot(v.x, v.y));
  for (const auto& solid : body_solids)
    for (const auto& v : solid) r = std::max(r, std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z));
  return r;
}

namespace {
struct Box3 {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  void add(const Vec3& p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  bool meets(const Box3& o) const {
    return lo.x <= o.hi.x && o.lo.x <= hi.x && lo.y <= o.hi.y && o.lo.y <= hi.y && lo.z <= o.hi.z && o.lo.z <= hi.z;
  }
};

bool solids_collide(const Scene& scene, const Pose& pose) {
  Solid placed;
  for (const Solid& local : scene.body_solids) {
    placed.clear();
    Box3 box;
    for (const Vec3& v : local) {
      placed.push_back(se3::place(v, pose));
      box.add(placed.back());
    }
    for (const Solid& obstacle : scene.obstacle_solids) {
      Box3 other;
      for (const Vec3& v : obstacle) other.add(v);
      if (box.meets(other) && solids_overlap(placed, obstacle)) return true;
    }
  }
  return false;
}
}  // namespace

bool collides(const Scene& scene, const Pose& pose) {
  if (!scene.body_solids.empty()) return solids_collide(scene, pose);
  for (const auto& local : scene.body) {
    const Polygon placed = place(local, pose);
    for (const auto& obstacle : scene.obstacles)
      if (sat_separation(placed, obstacle) < 0.0) return true;
  }
  return false;
}

namespace {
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
  if (uses_mesh(root["body"])) copy["body"] = hulls(s.body_solids);
  if (uses_mesh(root["obstacles"])) copy["obstacles"] = hulls(s.obstacle_solids);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << copy;
  return "# " + source + ", its mesh files read into hulls (cmdp)\n" + std::string(out.c_str()) + "\n";
}
}  // namespace

Scene parse_scene(const std::string& text, const std::string& source) {
  if (text.size() > kMaxSceneBytes)
    throw InputError(source, 0, "the scene file is " + std::to_string(text.size() >> 20) + " MB; at most " +
                                    std::to_string(kMaxSceneBytes >> 20) + " MB are read");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source, e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML syntax: " + e.msg);
  }
  const Reader rd(source);
  if (!root.IsDefined() || root.IsNull()) throw InputError(source, 1, "the scene file is empty (see docs/scene-format.md)");
  if (!root.IsMap()) rd.fail(root, "a scene file must be a YAML mapping (see docs/scene-format.md)");
  rd.check_keys(root, "scene",
                {"name", "description", "space", "body", "obstacles", "workspace", "goals", "start", "physics", "noise", "robust", "localize",
                 "task", "plan"});

  Scene s;
  s.source = source;
  s.text = text;
  s.name = root["name"] ? rd.text(root["name"], "name") : source;
  if (root["description"]) s.description = rd.text(root["description"], "description");
  // The space: SE2 (polygons in the plane) unless the scene says se3 (solids in 3D).
  const std::string space = root["space"] ? rd.text(root["space"], "space") : "se2";
  if (space != "se2" && space != "se3") rd.fail(root["space"], "'space' must be se2 or se3, got '" + space + "'");
  const bool se3 = space == "se3";
  if (se3) {
    s.body_solids = rd.solids(rd.require(root, "body", "scene"), "body", false);
    s.obstacle_solids = rd.solids(rd.require(root, "obstacles", "scene"), "obstacles", true);
    if (uses_mesh(root["body"]) || uses_mesh(root["obstacles"])) s.text = with_meshes_read(root, s, source);
  } else {
    s.body = rd.polygons(rd.require(root, "body", "scene"), "body", false);
    s.obstacles = rd.polygons(rd.require(root, "obstacles", "scene"), "obstacles", true);
  }

  const YAML::Node ws = rd.require(root, "workspace", "scene");
  if (se3) rd.check_keys(ws, "workspace", {"x", "y", "z", "rx", "ry", "rz", "angular_weight"});
  else rd.check_keys(ws, "workspace", {"x", "y", "theta", "angular_weight"});
  double angular_weight = 0.5;
  if (ws["angular_weight"]) {
    angular_weight = rd.number(ws["angular_weight"], "workspace.angular_weight", -kMaxLength, kMaxLength);
    if (!(angular_weight > 0) || !std::isfinite(angular_weight))
      rd.fail(ws["angular_weight"], "'workspace.angular_weight' must be positive");
  }
  if (se3) s.space = std::make_shared<Se3Space>(angular_weight);
  else s.space = std::make_shared<Se2Space>(angular_weight);
  s.noise.sigma.assign(static_cast<std::size_t>(s.space->twist_dim()), 0.167);  // the paper's, on every component
  s.workspace = s.space->region("workspace");
  for (int a = 0; a < s.space->dim(); ++a) {
    const std::string axis = s.space->axis_name(a);
    s.workspace.axis[a] = rd.interval(rd.require(ws, axis, "workspace"), "workspace." + axis, axis_limit(*s.space, a));
  }

  const YAML::Node phys = rd.require(root, "physics", "scene");
  rd.check_keys(phys, "physics", {"friction", "dt", "substeps"});
  s.physics.friction = rd.number(rd.require(phys, "friction", "physics"), "physics.friction", -kMaxFriction, kMaxFriction);
  if (s.physics.friction < 0) rd.fail(phys["friction"], "'physics.friction' must not be negative");
  s.physics.dt = rd.number(rd.require(phys, "dt", "physics"), "physics.dt", -kMaxDt, kMaxDt);
  if (s.physics.dt <= 0) rd.fail(phys["dt"], "'physics.dt' must be positive");
  if (phys["substeps"]) {
    s.physics.substeps = rd.integer(phys["substeps"], "physics.substeps");
    if (s.physics.substeps < 1 || s.physics.substeps > 10000)
      rd.fail(phys["substeps"], "'physics.substeps' must be between 1 and 10000");
  }

  if (const YAML::Node noise = root["noise"]) {
    rd.check_keys(noise, "noise", {"model", "sigma", "nu", "contact_sigma", "contact_distance", "bias"});
    if (noise["model"]) s.noise.model = rd.text(noise["model"], "noise.model");
    const std::string& model = s.noise.model;
    if (!is_noise_model(model))
      rd.fail(noise["model"], "unknown noise model '" + model + "' (known: " + noise_model_names() + ")");
    // One number for every component, or one per component (SE2: [vx, vy, omega]; SE3: [vx, vy, vz,
    // wx, wy, wz]); standard deviations.
    const int n = s.space->twist_dim();
    std::string components;
    for (int a = 0; a < n; ++a) components += std::string(a ? ", " : "") + s.space->twist_name(a);
    const auto read_sigma = [&](const YAML::Node& sig, const std::string& key) {
      std::vector<double> out(static_cast<std::size_t>(n));
      if (sig.IsSequence()) {
        if (static_cast<int>(sig.size()) != n)
          rd.fail(sig, "'" + key + "' must be one number or " + std::to_string(n) + " [" + components + "]");
        for (int a = 0; a < n; ++a) out[a] = rd.number(sig[a], key + "[" + std::to_string(a) + "]", -kMaxSigma, kMaxSigma);
      } else {
        out.assign(static_cast<std::size_t>(n), rd.number(sig, key, -kMaxSigma, kMaxSigma));
      }
      for (double v : out)
        if (v < 0) rd.fail(sig, "'" + key + "' must not be negative");
      return out;
    };
    if (const YAML::Node sig = noise["sigma"]) s.noise.sigma = read_sigma(sig, "noise.sigma");
    const auto only_for = [&](const char* key, const char* for_model) {
      if (noise[key] && model != for_model)
        rd.fail(noise[key], std::string("'noise.") + key + "' belongs to the " + for_model + " model, not " + model);
    };
    only_for("nu", "student_t");
    only_for("contact_sigma", "contact_gaussian");
    only_for("contact_distance", "contact_gaussian");
    only_for("bias", "biased_gaussian");
    if (model == "biased_gaussian") s.noise.bias = read_sigma(rd.require(noise, "bias", "noise"), "noise.bias");
    if (noise["nu"]) {
      s.noise.nu = rd.integer(noise["nu"], "noise.nu");
      if (s.noise.nu < 3 || s.noise.nu > 100)
        rd.fail(noise["nu"], "'noise.nu' must be from 3 to 100 (below 3 the variance is infinite)");
    }
    if (model == "contact_gaussian") {
      s.noise.contact_sigma = read_sigma(rd.require(noise, "contact_sigma", "noise"), "noise.contact_sigma");
      if (noise["contact_distance"]) {
        s.noise.contact_distance = rd.number(noise["contact_distance"], "noise.contact_distance", 0, kMaxLength);
      }
    }
  }

  if (const YAML::Node robust = root["robust"]) {
    if (se3 && robust.IsMap() && robust["rotate"]) rd.fail(robust["rotate"], std::string("'robust.rotate': ") + kSe3NoTurn);
    rd.check_keys(robust, "robust", world_spread_keys());
    for (const std::string& key : world_spread_keys()) {
      const YAML::Node n = robust[key];
      if (!n) continue;
      const Interval range = rd.interval(n, "robust." + key, kMaxLength);
      if (const auto why = world_range_problem(key, range)) rd.fail(n, "'robust." + key + "' " + *why);
      spread_range(s.robust, key) = range;
    }
  }

  if (const YAML::Node localize = root["localize"]) {
    if (se3 && localize.IsMap() && localize["rotate"])
      rd.fail(localize["rotate"], std::string("'localize.rotate': ") + kSe3NoTurn);
    rd.check_keys(localize, "localize", localization_keys());
    for (const std::string& key : localization_keys()) {
      const YAML::Node n = localize[key];
      if (!n || key == "step") continue;
      const Interval range = rd.interval(n, "localize." + key, kMaxLength);
      if (const auto why = world_range_problem(key, range)) rd.fail(n, "'localize." + key + "' " + *why);
      spread_range(s.localize.fixture, key) = range;
    }
    if (localize["step"]) s.localize.step = rd.number(localize["step"], "localize.step", 1e-9, 1000);
    if (s.localize.empty()) rd.fail(localize, "'localize' needs a range to search: shift_x, shift_y or rotate");
  }

  if (const YAML::Node task = root["task"]) {
    rd.check_keys(task, "task", {"gamma", "step_budget"});
    if (task["gamma"]) {
      s.gamma = rd.number(task["gamma"], "task.gamma");
      if (!(s.gamma > 0 && s.gamma < 1)) rd.fail(task["gamma"], "'task.gamma' must be in (0, 1)");
    }
    if (task["step_budget"]) {
      s.step_budget = rd.integer(task["step_budget"], "task.step_budget");
      if (s.step_budget < 1 || s.step_budget > kMaxStepBudget)
        rd.fail(task["step_budget"], "'task.step_budget' must be between 1 and " + std::to_string(kMaxStepBudget));
    }
  }

  if (const YAML::Node plan = root["plan"]) read_plan_defaults(rd, plan, s);

  const YAML::Node goals = rd.require(root, "goals", "scene");
  rd.require_map(goals, "goals");
  if (goals.size() == 0) rd.fail(goals, "'goals' needs at least one named region");
  for (auto it = goals.begin(); it != goals.end(); ++it) {
    if (!it->first.IsScalar()) rd.fail(it->first, "goal region names must be plain names");
    const std::string name = it->first.Scalar();
    for (const auto& g : s.goals)
      if (g.name == name) rd.fail(it->first, "duplicate goal region '" + name + "'");
    Region g = rd.region(*s.space, it->second, "goals." + name, false);
    g.name = name;
    check_region(rd, s, it->second, g, "goal region '" + name + "'");
    s.goals.push_back(g);
  }

  const YAML::Node start = rd.require(root, "start", "scene");
  s.start = rd.region(*s.space, start, "start", true);
  if (s.start.name.empty()) s.start.name = "start";
  check_region(rd, s, start, s.start, "start region '" + s.start.name + "'");
  if (!s.localize.empty()) {  // the grid's size, once the goal it turns about is known
    try {
      (void)localization_grid(s, s.localize, source);
    } catch (const InputError& e) {
      rd.fail(root["localize"], std::string("'localize': ") + e.reason());
    }
  }
  return s;
}

Scene load_scene(const std::string& name_or_path) {
  std::ifstream in(name_or_path);
  if (in) {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(name_or_path, ec);
    if (ec) throw InputError(name_or_path, 0, "not a readable scene file (" + ec.message() + ")");
    if (bytes > kMaxSceneBytes)
      throw InputError(name_or_path, 0, "the scene file is " + std::to_string(bytes >> 20) + " MB; at most " +
                                            std::to_string(kMaxSceneBytes >> 20) + " MB are read");
    std::stringstream buf;
    buf << in.rdbuf();
    return parse_scene(buf.str(), name_or_path);
  }
  for (const auto& b : builtin_scenes())
    if (name_or_path == b.name) return parse_scene(b.text, b.file);
  std::string names;
  for (const auto& b : builtin_scenes()) names += (names.empty() ? "" : ", ") + std::string(b.name);
  throw InputError(name_or_path, 0, "no such scene file, and no built-in scene of that name (built-in: " + names + ")");
}

}  // namespace cmdp
