// Mesh files (cmdp/mesh.hpp): STL (ASCII and binary) and OBJ read into convex pieces, concave
// pieces and malformed files refused with their place, and an SE3 scene whose solids come from
// mesh files: the same solids as written out by hand, and a plan file's copy of the scene that
// reads the same solids without the mesh files.
#include "cmdp/mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "cmdp/error.hpp"
#include "cmdp/scene.hpp"

using namespace cmdp;
namespace fs = std::filesystem;

namespace {

std::string data(const std::string& name) { return std::string(CMDP_TEST_DATA_DIR) + "/meshes/" + name; }
std::string temp(const std::string& name) { return testing::TempDir() + "/mesh_" + name; }

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::vector<std::array<double, 3>> sorted(const Solid& s) {
  std::vector<std::array<double, 3>> v;
  for (const Vec3& p : s) v.push_back({p.x, p.y, p.z});
  std::sort(v.begin(), v.end());
  return v;
}

// The reason of the InputError that reading `path` throws, checking its file and line.
std::string refusal(const std::string& path, int line) {
  try {
    read_mesh(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), line) << e.what();
    return e.reason();
  }
  ADD_FAILURE() << path << " was accepted";
  return "";
}

// The triangles of an ASCII STL, in order, as a binary STL.
std::string binary_from_ascii(const std::string& ascii_path) {
  std::ifstream in(ascii_path);
  std::vector<float> coords;
  for (std::string word; in >> word;)
    if (word == "vertex")
      for (int k = 0; k < 3; ++k) {
        double v;
        in >> v;
        coords.push_back(static_cast<float>(v));
      }
  const std::uint32_t n = static_cast<std::uint32_t>(coords.size() / 9);
  std::string out(80, ' ');
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (std::uint32_t t = 0; t < n; ++t) {
    const float normal[3] = {0, 0, 0};
    out.append(reinterpret_cast<const char*>(normal), sizeof normal);
    out.append(reinterpret_cast<const char*>(&coords[9 * t]), 9 * sizeof(float));
    out.append(2, '\0');
  }
  return out;
}

const char* kSceneTail = R"(workspace: {x: [-2, 2], y: [-2, 2], z: [0, 3], rx: [-0.5, 0.5], ry: [-0.5, 0.5], rz: [-0.5, 0.5]}
goals:
  low: {x: [-0.2, 0.2], y: [-0.2, 0.2], z: [1.0, 1.3], rx: [-0.1, 0.1], ry: [-0.1, 0.1], rz: [-0.1, 0.1]}
start: {x: [-0.5, 0.5], y: [-0.5, 0.5], z: [2.0, 2.5], rx: [-0.2, 0.2], ry: [-0.2, 0.2], rz: [-0.2, 0.2]}
physics: {friction: 0.5, dt: 0.1, substeps: 5}
noise: {model: gaussian, sigma: 0.167}
)";

}  // namespace

TEST(Mesh, AnAsciiStlCubeIsOnePieceScaledThenOffset) {
  MeshOptions opt;
  opt.scale = 0.5;
  opt.offset = {1, 2, 3};
  const std::vector<Solid> pieces = read_mesh(data("cube.stl"), opt);
  ASSERT_EQ(pieces.size(), 1u);
  Solid box;
  for (int k = 0; k < 8; ++k) box.push_back({k & 1 ? 1.5 : 1.0, k & 2 ? 2.5 : 2.0, k & 4 ? 3.5 : 3.0});
  EXPECT_EQ(sorted(pieces[0]), sorted(box));
}

TEST(Mesh, BinaryStlReadsAsItsAsciiTwin) {
  write(temp("cube_binary.stl"), binary_from_ascii(data("cube.stl")));
  const auto ascii = read_mesh(data("cube.stl"));
  const auto binary = read_mesh(temp("cube_binary.stl"));
  ASSERT_EQ(binary.size(), 1u);
  EXPECT_EQ(sorted(binary[0]), sorted(ascii[0]));
  // A binary STL that begins with "solid" (some exporters write that header) is still binary.
  std::string bytes = binary_from_ascii(data("cube.stl"));
  bytes.replace(0, 5, "solid");
  write(temp("cube_solid_header.stl"), bytes);
  EXPECT_EQ(sorted(read_mesh(temp("cube_solid_header.stl"))[0]), sorted(ascii[0]));
}

TEST(Mesh, ObjPiecesArePartsThatShareNoVertex) {
  const auto pieces = read_mesh(data("two_blocks.obj"));
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].size(), 8u);
  EXPECT_EQ(pieces[1].size(), 8u);
  for (const Vec3& p : pieces[0]) EXPECT_LE(p.x, -0.5);  // the left block first, as in the file
  for (const Vec3& p : pieces[1]) EXPECT_GE(p.x, 0.5);
  // Face forms i/t/n and i//n, negative (relative) numbers, a polygon as a fan, texture and normal
  // statements skipped: a tetrahedron.
  write(temp("forms.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nv 0 0 1\n"
                           "f 1/1/1 3/1/1 2/1/1\nf 1//1 2//1 4//1\nf -4 -1 -2\nf 2 3 4\n");
  const auto tetra = read_mesh(temp("forms.obj"));
  ASSERT_EQ(tetra.size(), 1u);
  EXPECT_EQ(tetra[0].size(), 4u);
}

TEST(Mesh, AConcavePieceIsRefusedAtTheFaceItBulgesPast) {
  // The L-shaped prism's first face whose plane has vertices on both sides: line 24's, the notch's
  // wall at y = 1 from x = 2 to 1.
  const std::string why = refusal(data("l_shape.obj"), 24);
  EXPECT_NE(why.find("piece 1 of 1"), std::string::npos) << why;
  EXPECT_NE(why.find("not convex"), std::string::npos) << why;
  EXPECT_NE(why.find("V-HACD"), std::string::npos) << why;
}

TEST(Mesh, MalformedFilesAreRefusedWithTheirLine) {
  EXPECT_NE(refusal(data("bad_face.obj"), 5).find("face vertex 4 does not exist (3 vertices so far)"), std::string::npos);
  write(temp("nan.obj"), "v 0 0 0\nv 1 nan 0\n");
  EXPECT_NE(refusal(temp("nan.obj"), 2).find("'nan' is not a finite number"), std::string::npos);
  write(temp("short.obj"), "v 0 0\n");
  EXPECT_NE(refusal(temp("short.obj"), 1).find("three numbers"), std::string::npos);
  write(temp("faceless.obj"), "v 0 0 0\n");
  EXPECT_NE(refusal(temp("faceless.obj"), 0).find("no triangles"), std::string::npos);
  write(temp("quad.stl"), "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
                          "vertex 0 1 0\nendloop\nendfacet\nendsolid\n");
  EXPECT_NE(refusal(temp("quad.stl"), 8).find("needs 3 vertices; this one has 4"), std::string::npos);
  write(temp("open.stl"), "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n");
  EXPECT_NE(refusal(temp("open.stl"), 4).find("ends inside a solid"), std::string::npos);
  write(temp("typo.stl"), "solid q\nfacet normal 0 0 1\nouter lop\nvertexx 0 0 0\n");
  EXPECT_NE(refusal(temp("typo.stl"), 4).find("unknown STL keyword 'vertexx'"), std::string::npos);
  std::string bytes = binary_from_ascii(data("cube.stl"));
  bytes.pop_back();  // one byte short of its triangle count: not binary, and not ASCII either
  write(temp("truncated.stl"), bytes);
  EXPECT_NE(refusal(temp("truncated.stl"), 0).find("nor a binary STL"), std::string::npos);
  write(temp("part.step"), "ISO-10303-21;\n");
  EXPECT_NE(refusal(temp("part.step"), 0).find(".stl (ASCII or binary) or .obj"), std::string::npos);
  EXPECT_NE(refusal(temp("no_such.stl"), 0).find("cannot open"), std::string::npos);
}

TEST(Mesh, ASceneFromMeshFilesHasTheSolidsWrittenByHand) {
  // Mesh paths are relative to the scene file's folder.
  const fs::path dir = fs::path(testing::TempDir()) / "mesh_scene";
  fs::create_directories(dir / "parts");
  fs::copy_file(data("cube.stl"), dir / "parts" / "cube.stl", fs::copy_options::overwrite_existing);
  fs::copy_file(data("two_blocks.obj"), dir / "parts" / "two_blocks.obj", fs::copy_options::overwrite_existing);
  const std::string meshed = std::string("name: meshed\nspace: se3\nbody:\n") +
                             "  - mesh: {file: parts/cube.stl, scale: 0.2, offset: [-0.1, -0.1, -0.2]}\n" +
                             "obstacles:\n  - mesh: {file: parts/two_blocks.obj}\n" + kSceneTail;
  const std::string by_hand = std::string("name: meshed\nspace: se3\nbody:\n") +
                              "  - box: {min: [-0.1, -0.1, -0.2], max: [0.1, 0.1, 0.0]}\n" + "obstacles:\n" +
                              "  - box: {min: [-1, 0, 0], max: [-0.5, 1, 1]}\n" +
                              "  - box: {min: [0.5, 0, 0], max: [1, 1, 1]}\n" + kSceneTail;
  write((dir / "meshed.yaml").string(), meshed);
  const Scene a = load_scene((dir / "meshed.yaml").string());
  const Scene b = parse_scene(by_hand, "by_hand.yaml");
  ASSERT_EQ(a.solids().body.size(), 1u);
  ASSERT_EQ(a.solids().obstacles.size(), 2u);
  EXPECT_EQ(sorted(a.solids().body[0]), sorted(b.solids().body[0]));
  for (int k = 0; k < 2; ++k) EXPECT_EQ(sorted(a.solids().obstacles[k]), sorted(b.solids().obstacles[k]));

  // The text a plan file keeps holds the pieces as hulls: it reads without the mesh files, to the
  // same points in the same order.
  EXPECT_EQ(a.text.find("mesh:"), std::string::npos) << a.text;
  fs::remove_all(dir / "parts");
  const Scene c = parse_scene(a.text, "from_the_plan_file");
  ASSERT_EQ(c.solids().body.size(), 1u);
  ASSERT_EQ(c.solids().obstacles.size(), 2u);
  const auto same = [](const Solid& x, const Solid& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (std::memcmp(&x[i], &y[i], sizeof(Vec3)) != 0) return false;
    return true;
  };
  EXPECT_TRUE(same(c.solids().body[0], a.solids().body[0]));
  for (int k = 0; k < 2; ++k) EXPECT_TRUE(same(c.solids().obstacles[k], a.solids().obstacles[k]));
  EXPECT_EQ(c.goals.size(), a.goals.size());
  EXPECT_EQ(c.physics.substeps, a.physics.substeps);
}

namespace {

// An axis-aligned box [x0, x0 + 1] x [y0, y0 + 1] x [0, 1] as OBJ vertices and faces (quads),
// numbered from `base` (the vertices written before it).
std::string obj_box(double x0, double y0, int base) {
  std::string s;
  for (int k = 0; k < 8; ++k)
    s += "v " + std::to_string(x0 + (k & 1)) + " " + std::to_string(y0 + ((k >> 1) & 1)) + " " +
         std::to_string((k >> 2) & 1) + "\n";
  const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : f) {
    s += "f";
    for (int v : q) s += " " + std::to_string(base + v + 1);
    s += "\n";
  }
  return s;
}

}  // namespace

// Four unit boxes in a 2 x 2 square, touching along edges and sharing corners: as objects of their
// own ('o', 'g', ASCII STL solids) four convex pieces; as one object one concave piece, refused. A
// convex box whose faces are in two groups stays one piece.
TEST(Mesh, TouchingConvexPartsExportedAsObjectsStayApart) {
  const double at[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  std::string objects, one;
  for (int b = 0; b < 4; ++b) {
    objects += (b % 2 ? "g box" : "o box") + std::to_string(b) + "\n" + obj_box(at[b][0], at[b][1], 8 * b);
    one += obj_box(at[b][0], at[b][1], 8 * b);
  }
  write(temp("four_boxes.obj"), objects);
  const auto pieces = read_mesh(temp("four_boxes.obj"));
  ASSERT_EQ(pieces.size(), 4u);
  for (int b = 0; b < 4; ++b) {
    ASSERT_EQ(pieces[b].size(), 8u) << b;
    for (const Vec3& p : pieces[b]) {
      EXPECT_TRUE(p.x == at[b][0] || p.x == at[b][0] + 1) << b;
      EXPECT_TRUE(p.y == at[b][1] || p.y == at[b][1] + 1) << b;
    }
  }
  write(temp("four_boxes_one_object.obj"), one);
  // The first box's face at y = 1 (line 12) has the boxes beyond it in front and its own behind.
  const std::string why = refusal(temp("four_boxes_one_object.obj"), 12);
  EXPECT_NE(why.find("piece 1 of 1"), std::string::npos) << why;
  EXPECT_NE(why.find("object of its own"), std::string::npos) << why;

  // ASCII STL: two boxes sharing a face's edge, each its own 'solid'.
  std::string stl;
  for (int b = 0; b < 2; ++b) {
    stl += "solid box" + std::to_string(b) + "\n";
    const double x0 = b;
    const double v[8][3] = {{x0, 0, 0}, {x0 + 1, 0, 0}, {x0, 1, 0}, {x0 + 1, 1, 0},
                            {x0, 0, 1}, {x0 + 1, 0, 1}, {x0, 1, 1}, {x0 + 1, 1, 1}};
    const int f[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                          {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    for (const auto& t : f) {
      stl += "facet normal 0 0 0\nouter loop\n";
      for (int k : t) stl += "vertex " + std::to_string(v[k][0]) + " " + std::to_string(v[k][1]) + " " + std::to_string(v[k][2]) + "\n";
      stl += "endloop\nendfacet\n";
    }
    stl += "endsolid box" + std::to_string(b) + "\n";
  }
  write(temp("two_boxes.stl"), stl);
  EXPECT_EQ(read_mesh(temp("two_boxes.stl")).size(), 2u);

  std::string box = obj_box(0, 0, 0);
  box.insert(box.find("f "), "g sides\n");
  box.insert(box.rfind("f "), "g top\n");
  write(temp("grouped_box.obj"), box);
  const auto grouped = read_mesh(temp("grouped_box.obj"));
  ASSERT_EQ(grouped.size(), 1u);
  EXPECT_EQ(grouped[0].size(), 8u);
}
