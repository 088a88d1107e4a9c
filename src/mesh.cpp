#include "cmdp/mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>

#include "cmdp/error.hpp"

namespace cmdp {
namespace {

constexpr std::size_t kMaxMeshBytes = std::size_t{256} << 20;
constexpr std::size_t kMaxTriangles = 2000000;

// Triangles over distinct vertices (joined where exporters repeat a vertex's coordinates).
struct Soup {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<int> line;  // per triangle: where it came from (0 for binary STL)
  std::vector<std::size_t> group;  // per triangle: the file's object it belongs to (OBJ o/g, ASCII STL solid)
  std::size_t current_group = 0;
  std::map<std::array<double, 3>, std::size_t> index;

  std::size_t vertex(const Vec3& p) {
    const auto [it, added] = index.emplace(std::array<double, 3>{p.x, p.y, p.z}, vertices.size());
    if (added) vertices.push_back(p);
    return it->second;
  }
  void triangle(std::size_t a, std::size_t b, std::size_t c, int at) {
    triangles.push_back({a, b, c});
    line.push_back(at);
    group.push_back(current_group);
  }
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

void check_size(const std::string& path, std::size_t bytes) {
  if (bytes > kMaxMeshBytes)
    throw InputError(path, 0, "the mesh file is " + std::to_string(bytes >> 20) + " MB; at most " +
                                  std::to_string(kMaxMeshBytes >> 20) + " MB");
}

enum class Format { Stl, Obj };
Format format_of(const std::string& path) {
  const std::string name = lower(path);
  if (ends_with(name, ".stl")) return Format::Stl;
  if (ends_with(name, ".obj")) return Format::Obj;
  throw InputError(path, 0, "mesh files are .stl (ASCII or binary) or .obj");
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open this mesh file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError(path, 0, "cannot read this mesh file");
  check_size(path, static_cast<std::size_t>(size));
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  in.read(bytes.data(), size);
  if (!in) throw InputError(path, 0, "cannot read this mesh file");
  return bytes;
}

double number(const std::string& token, const std::string& path, int line, const char* what) {
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (token.empty() || end != token.c_str() + token.size() || !std::isfinite(v))
    throw InputError(path, line, std::string(what) + " '" + token + "' is not a finite number");
  return v;
}

std::vector<std::string> split(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

void count_triangle(const Soup& soup, const std::string& path, int line) {
  if (soup.triangles.size() >= kMaxTriangles)
    throw InputError(path, line, "more than " + std::to_string(kMaxTriangles) + " triangles");
}

// Binary STL: an 80-byte header, a little-endian triangle count, then 50 bytes per triangle
// (normal, three vertices as floats, two attribute bytes).
bool binary_stl(const std::string& bytes) {
  if (bytes.size() < 84) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  return bytes.size() == 84 + 50 * static_cast<std::size_t>(n);
}

Soup read_binary_stl(const std::string& path, const std::string& bytes) {
  Soup soup;
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  if (n > kMaxTriangles) throw InputError(path, 0, "more than " + std::to_string(kMaxTriangles) + " triangles");
  for (std::uint32_t t = 0; t < n; ++t) {
    float f[12];
    std::memcpy(f, bytes.data() + 84 + 50 * static_cast<std::size_t>(t), sizeof f);
    std::size_t v[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3 p{f[3 + 3 * k], f[4 + 3 * k], f[5 + 3 * k]};
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError(path, 0, "triangle " + std::to_string(t) + " has a coordinate that is not a finite number");
      v[k] = soup.vertex(p);
    }
    soup.triangle(v[0], v[1], v[2], 0);
  }
  return soup;
}

Soup read_ascii_stl(const std::string& path, const std::string& bytes) {
  Soup soup;
  std::istringstream in(bytes);
  std::string text;
  int line = 0;
  bool in_solid = false, in_loop = false;
  std::vector<std::size_t> loop;
  while (std::getline(in, text)) {
    ++line;
    const std::vector<std::string> t = split(text);
    if (t.empty()) continue;
    const std::string key = lower(t[0]);
    if (key == "solid") {
      if (in_solid) throw InputError(path, line, "'solid' inside a solid (missing 'endsolid')");
      in_solid = true;
      if (!soup.triangles.empty()) ++soup.current_group;
    } else if (!in_solid) {
      throw InputError(path, line, "expected 'solid', got '" + t[0] + "'");
    } else if (key == "endsolid") {
      in_solid = false;
    } else if (key == "facet" || key == "endfacet") {
      // the normal is recomputed from the vertices
    } else if (key == "outer") {
      in_loop = true;
      loop.clear();
    } else if (key == "vertex") {
      if (!in_loop) throw InputError(path, line, "'vertex' outside 'outer loop'");
      if (t.size() != 4) throw InputError(path, line, "'vertex' needs three numbers");
      loop.push_back(soup.vertex({number(t[1], path, line, "coordinate"), number(t[2], path, line, "coordinate"),
                                  number(t[3], path, line, "coordinate")}));
    } else if (key == "endloop") {
      if (loop.size() != 3)
        throw InputError(path, line, "a facet needs 3 vertices; this one has " + std::to_string(loop.size()));
      count_triangle(soup, path, line);
      soup.triangle(loop[0], loop[1], loop[2], line);
      in_loop = false;
    } else {
      throw InputError(path, line, "unknown STL keyword '" + t[0] + "'");
    }
  }
  if (in_solid) throw InputError(path, line, "the file ends inside a solid (missing 'endsolid')");
  return soup;
}

Soup read_stl(const std::string& path, const std::string& bytes) {
  if (binary_stl(bytes)) return read_binary_stl(path, bytes);
  std::size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || lower(bytes.substr(first, 5)) != "solid")
    throw InputError(path, 0,
                     "neither an ASCII STL (it does not begin with 'solid') nor a binary STL (its size is not 84 bytes "
                     "plus 50 per triangle of its count)");
  return read_ascii_stl(path, bytes);
}

// Wavefront OBJ: 'v x y z' and 'f a b c ...' (1-based, negative from the end, 'i/t/n' forms; a
// polygon is a fan of triangles); 'o NAME' and 'g NAME' put the faces that follow in the object of
// that name (the group of 'g a b' is the names together); other statements (normals, texture,
// materials) are skipped.
Soup read_obj(const std::string& path, const std::string& bytes) {
  Soup soup;
  std::vector<std::size_t> ids;  // OBJ's vertex numbers to the joined vertices
  std::map<std::string, std::size_t> groups{{"", 0}};
  std::istringstream in(bytes);
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    const std::vector<std::string> t = split(text);
    if (t.empty() || t[0][0] == '#') continue;
    if (t[0] == "o" || t[0] == "g") {
      std::string name = t[0];
      for (std::size_t k = 1; k < t.size(); ++k) name += " " + t[k];
      soup.current_group = groups.emplace(name, groups.size()).first->second;
    } else if (t[0] == "v") {
      if (t.size() < 4 || t.size() > 5) throw InputError(path, line, "'v' needs three numbers (x y z)");
      ids.push_back(soup.vertex({number(t[1], path, line, "coordinate"), number(t[2], path, line, "coordinate"),
                                 number(t[3], path, line, "coordinate")}));
    } else if (t[0] == "f") {
      if (t.size() < 4) throw InputError(path, line, "'f' needs at least three vertices");
      std::vector<std::size_t> face;
      for (std::size_t k = 1; k < t.size(); ++k) {
        const std::string ref = t[k].substr(0, t[k].find('/'));
        char* end = nullptr;
        const long i = std::strtol(ref.c_str(), &end, 10);
        if (ref.empty() || end != ref.c_str() + ref.size() || i == 0)
          throw InputError(path, line, "face vertex '" + t[k] + "' is not a vertex number");
        const long n = static_cast<long>(ids.size());
        const long at = i > 0 ? i - 1 : n + i;
        if (at < 0 || at >= n)
          throw InputError(path, line,
                           "face vertex " + std::to_string(i) + " does not exist (" + std::to_string(n) + " vertices so far)");
        face.push_back(ids[static_cast<std::size_t>(at)]);
      }
      for (std::size_t k = 1; k + 1 < face.size(); ++k) {
        count_triangle(soup, path, line);
        soup.triangle(face[0], face[k], face[k + 1], line);
      }
    }
  }
  return soup;
}


std::string point_text(const Vec3& p) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.6g, %.6g, %.6g)", p.x, p.y, p.z);
  return b;
}

std::string length_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

std::size_t root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// A face of a piece (its triangles, over its vertices) with the piece's vertices on both sides of
// its plane, beyond 1e-5 of the piece's size: the piece is not convex.
struct Bulge {
  std::size_t triangle, vertex;  // the face, and the vertex farthest in front of it
  double front, back;            // how far in front, and how far behind
};
std::optional<Bulge> bulging_face(const Soup& soup, const std::vector<std::size_t>& verts,
                                  const std::vector<std::size_t>& triangles) {
  Vec3 lo = soup.vertices[verts[0]], hi = lo;
  for (std::size_t v : verts) {
    const Vec3& p = soup.vertices[v];
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double size = std::sqrt(dot(sub(hi, lo), sub(hi, lo)));
  const double eps = 1e-5 * size;
  for (std::size_t t : triangles) {
    const auto& tri = soup.triangles[t];
    const Vec3& a = soup.vertices[tri[0]];
    Vec3 n = cross(sub(soup.vertices[tri[1]], a), sub(soup.vertices[tri[2]], a));
    const double len = std::sqrt(dot(n, n));
    if (!(len > 1e-12 * size * size)) continue;  // a sliver: no plane to test against
    n = {n.x / len, n.y / len, n.z / len};
    Bulge b{t, verts[0], 0.0, 0.0};
    for (std::size_t v : verts) {
      const double d = dot(n, sub(soup.vertices[v], a));
      if (d > b.front) b.front = d, b.vertex = v;
      b.back = std::max(b.back, -d);
    }
    if (b.front > eps && b.back > eps) return b;
  }
  return std::nullopt;
}

// The distinct vertices of `triangles`, sorted.
std::vector<std::size_t> vertices_of(const Soup& soup, const std::vector<std::size_t>& triangles) {
  std::vector<std::size_t> verts;
  for (std::size_t t : triangles)
    for (std::size_t v : soup.triangles[t]) verts.push_back(v);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  return verts;
}

// `triangles` joined where they share a vertex (within one of the file's objects if by_object),
// in the order of each group's first triangle.
std::vector<std::vector<std::size_t>> joined(const Soup& soup, const std::vector<std::size_t>& triangles,
                                             bool by_object) {
  std::vector<std::size_t> parent(triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> first_with;  // (object, vertex) -> index
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (std::size_t v : soup.triangles[triangles[i]]) {
      const auto [it, added] = first_with.emplace(std::make_pair(by_object ? soup.group[triangles[i]] : 0, v), i);
      if (!added) parent[root(parent, i)] = root(parent, it->second);
    }
  std::map<std::size_t, std::size_t> group_of_root;
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const auto [it, added] = group_of_root.emplace(root(parent, i), out.size());
    if (added) out.emplace_back();
    out[it->second].push_back(triangles[i]);
  }
  return out;
}

}  // namespace

std::vector<Solid> read_mesh(const std::string& path, const MeshOptions& opt) {
  format_of(path);  // before reading what is no mesh
  return parse_mesh(read_bytes(path), path, opt);
}

std::vector<Solid> parse_mesh(const std::string& bytes, const std::string& path, const MeshOptions& opt) {
  check_size(path, bytes.size());
  const Soup soup = format_of(path) == Format::Stl ? read_stl(path, bytes) : read_obj(path, bytes);
  if (soup.triangles.empty()) throw InputError(path, 0, "the mesh has no triangles");
  const auto where = [&](std::size_t t) {  // a triangle, for messages
    return soup.line[t] > 0 ? "the face at line " + std::to_string(soup.line[t]) : "triangle " + std::to_string(t);
  };

  // Pieces: triangles joined through shared vertices. A piece that is not convex but spans several
  // of the file's objects (OBJ o/g, ASCII STL solid blocks) is split into them: convex parts that
  // touch, exported as objects of their own. (A convex piece stays whole whatever its objects; one
  // too large or unclean to test, as below, is split too.)
  std::vector<std::size_t> all(soup.triangles.size());
  std::iota(all.begin(), all.end(), 0);
  std::vector<std::vector<std::size_t>> faces;
  for (auto& piece : joined(soup, all, false)) {
    bool split = false;
    if (std::any_of(piece.begin(), piece.end(), [&](std::size_t t) { return soup.group[t] != soup.group[piece.front()]; })) {
      const std::vector<std::size_t> verts = vertices_of(soup, piece);
      split = verts.size() > opt.max_piece_vertices || piece.size() > 8 * std::max<std::size_t>(verts.size(), 4) ||
              bulging_face(soup, verts, piece);
    }
    if (!split) {
      faces.push_back(std::move(piece));
      continue;
    }
    for (auto& part : joined(soup, piece, true)) faces.push_back(std::move(part));
  }
  if (faces.size() > opt.max_pieces)
    throw InputError(path, 0, "the mesh has " + std::to_string(faces.size()) + " separate pieces; at most " +
                                  std::to_string(opt.max_pieces));

  std::vector<Solid> out;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const std::vector<std::size_t> verts = vertices_of(soup, faces[k]);
    const std::string piece = "piece " + std::to_string(k + 1) + " of " + std::to_string(faces.size()) + " (from " +
                              where(faces[k].front()) + ")";
    if (verts.size() > opt.max_piece_vertices)
      throw InputError(path, soup.line[faces[k].front()],
                       piece + " has " + std::to_string(verts.size()) + " vertices; at most " +
                           std::to_string(opt.max_piece_vertices) + " (simplify the mesh)");
    // A closed surface over V vertices has about 2V triangles: far more are repeats, and would
    // make the test below slow.
    if (faces[k].size() > 8 * std::max<std::size_t>(verts.size(), 4))
      throw InputError(path, soup.line[faces[k].front()],
                       piece + " has " + std::to_string(faces[k].size()) + " triangles over " +
                           std::to_string(verts.size()) + " vertices: not a clean mesh (repeated triangles?)");
    if (const auto bulge = bulging_face(soup, verts, faces[k]))
      throw InputError(path, soup.line[bulge->triangle],
                       piece + " is not convex: it has vertices on both sides of the plane of " +
                           where(bulge->triangle) + " (vertex " + point_text(soup.vertices[bulge->vertex]) + " is " +
                           length_text(bulge->front) + " in front of it, another vertex " + length_text(bulge->back) +
                           " behind); split the part into convex pieces (in the CAD tool, or with V-HACD) and "
                           "export each as an object of its own (OBJ 'o' or 'g', ASCII STL 'solid' ... 'endsolid'): "
                           "pieces that touch are joined unless they are separate objects");
    Solid solid;
    for (std::size_t v : verts) {
      const Vec3& p = soup.vertices[v];
      solid.push_back({p.x * opt.scale + opt.offset.x, p.y * opt.scale + opt.offset.y, p.z * opt.scale + opt.offset.z});
    }
    out.push_back(std::move(solid));
  }
  return out;
}

}  // namespace cmdp
