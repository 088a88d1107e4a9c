// SE3 pictures (src/viz/views3d.hpp): sections and silhouettes against geometry worked out by hand,
// and the three-view sheets of both SE3 scenes: the fixture's section shows the hole where the
// scene has it, and every kind of picture renders at the requested size.
#include "viz/views3d.hpp"

#include "png_image.hpp"

#include <cairo.h>
#include <gif_lib.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cmdp/error.hpp"
#include "cmdp/geometry.hpp"
#include "cmdp/mdp/mdp.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/space/se3.hpp"
#include "cmdp/viz/plots.hpp"

using namespace cmdp;

namespace {

std::string temp(const std::string& name) { return testing::TempDir() + "/views3d_" + name; }

Solid unit_cube() {
  Solid s;
  for (int i = 0; i < 8; ++i) s.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  return s;
}

Pose se3_pose(double x, double y, double z, double rx = 0, double ry = 0, double rz = 0) {
  Pose p;
  p[se3::kX] = x;
  p[se3::kY] = y;
  p[se3::kZ] = z;
  p[se3::kRx] = rx;
  p[se3::kRy] = ry;
  p[se3::kRz] = rz;
  return p;
}

bool inside(const Polygon& p, double x, double y) {  // counter-clockwise convex polygon
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 &a = p[i], &b = p[(i + 1) % p.size()];
    if ((b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x) < 0) return false;
  }
  return p.size() >= 3;
}

using cmdp_test::Png;

}  // namespace

TEST(Views3d, ConvexHullDropsInnerAndCollinearPoints) {
  const Polygon h = viz::convex_hull({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}, {0, 1}, {1, 0.5}});
  ASSERT_EQ(h.size(), 4u);
  EXPECT_NEAR(signed_area(h), 4.0, 1e-12);  // counter-clockwise
}

TEST(Views3d, SectionsOfACubeAndACornerTetrahedron) {
  const Polygon square = viz::section(unit_cube(), 2, 0.25, 0, 1);
  ASSERT_EQ(square.size(), 4u);
  EXPECT_NEAR(signed_area(square), 1.0, 1e-12);
  // A plane past the cube misses it.
  EXPECT_TRUE(viz::section(unit_cube(), 2, 1.5, 0, 1).empty());
  // The corner tetrahedron {x, y, z >= 0, x + y + z <= 1} cut at z = t: a right triangle of legs 1 - t.
  const Solid tetra = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (double t : {0.0, 0.3, 0.8}) {
    const Polygon tri = viz::section(tetra, 2, t, 0, 1);
    ASSERT_EQ(tri.size(), 3u) << t;
    EXPECT_NEAR(signed_area(tri), 0.5 * (1 - t) * (1 - t), 1e-12) << t;
  }
}

TEST(Views3d, SilhouettesFollowThePose) {
  const Scene scene = load_scene("peg_in_hole_3d");
  const Solid& peg = scene.solids().body.front();  // 0.5 x 0.5 x 1.0 below its pivot
  // Upright at (1, 0, 2): in the front view (x-z) the rectangle [0.75, 1.25] x [1, 2].
  const Polygon front = viz::silhouette(peg, se3_pose(1, 0, 2), 0, 2);
  EXPECT_NEAR(signed_area(front), 0.5, 1e-12);
  EXPECT_TRUE(inside(front, 1.2, 1.1));
  EXPECT_FALSE(inside(front, 1.3, 1.5));
  // Tilted by 0.5 rad about x: the tip (0, 0, -1) goes to (0, sin 0.5, -cos 0.5) from the pivot, so
  // in the side view (y-z) the peg leans towards +y.
  const Polygon side = viz::silhouette(peg, se3_pose(0, 0, 2, 0.5), 1, 2);
  EXPECT_TRUE(inside(side, std::sin(0.5) - 0.05, 2 - std::cos(0.5) + 0.05));
  EXPECT_FALSE(inside(side, -std::sin(0.5) + 0.05, 2 - std::cos(0.5) + 0.05));
  // A turn about the peg's own axis keeps its top view a 0.5 x 0.5 square.
  EXPECT_NEAR(signed_area(viz::silhouette(peg, se3_pose(0, 0, 2, 0, 0, 0.3), 0, 1)), 0.25, 1e-12);
}

class Se3Scene : public testing::TestWithParam<const char*> {};

// The front view's section is grey in the plate beside the hole and under it, white in the hole.
TEST_P(Se3Scene, TheSectionShowsTheHole) {
  const Scene scene = load_scene(GetParam());
  PlotOptions opt;
  opt.width = 900;
  opt.height = 900;
  const std::string file = temp(std::string(GetParam()) + "_section.png");
  const PlotFrame f = plot_rollout(file, scene, {}, opt);
  const Png png(file);
  ASSERT_TRUE(png.ok());
  EXPECT_NEAR(png.at(f.px(1.0), f.py(-0.5))[0], 140, 3) << "the plate beside the hole";
  EXPECT_NEAR(png.at(f.px(-1.0), f.py(-0.5))[0], 140, 3) << "the plate beside the hole";
  EXPECT_NEAR(png.at(f.px(0.0), f.py(-1.1))[0], 140, 3) << "the floor of the hole";
  EXPECT_EQ(png.at(f.px(0.0), f.py(-0.5))[0], 255) << "inside the hole";
  EXPECT_EQ(png.at(f.px(0.22), f.py(-0.5))[0], 255) << "inside the hole, near its wall";
  EXPECT_EQ(png.at(f.px(1.0), f.py(1.5))[0], 255) << "above the plate";
}

TEST_P(Se3Scene, EveryKindRendersAtTheRequestedSize) {
  const Scene scene = load_scene(GetParam());
  // A path down into the hole, tilting a little on the way.
  std::vector<Pose> path;
  for (int k = 0; k <= 10; ++k) path.push_back(se3_pose(0.5 - 0.05 * k, 0.2 - 0.02 * k, 2.5 - 0.2 * k, 0.02 * (10 - k)));
  Mdp mdp;
  mdp.states = path;
  mdp.goal.assign(path.size(), -1);
  mdp.goal.back() = 0;
  mdp.state_rows.assign(path.size() + 1, 0);  // no rows: no options
  std::vector<double> value;
  for (int k = 0; k <= 10; ++k) value.push_back(0.1 * k);
  PlotOptions opt;
  opt.width = 640;
  opt.height = 600;
  const std::string stem = temp(std::string(GetParam()) + "_");
  const OptionCone cone{path.front(), path.back(), {path}};
  for (const char* ext : {".png", ".svg"}) {
    plot_value(stem + "value" + ext, scene, mdp, value, path, opt);
    plot_rollout(stem + "rollout" + ext, scene, path, opt);
    plot_options(stem + "options" + ext, scene, mdp, &cone, opt);
  }
  for (const char* kind : {"value", "rollout", "options"}) {
    const Png png(stem + kind + ".png");
    ASSERT_TRUE(png.ok()) << kind;
    EXPECT_EQ(png.width(), 640);
    EXPECT_EQ(png.height(), 600);
  }
  EXPECT_THROW(plot_value(stem + "xtheta.png", scene, mdp, value, path, opt, Projection::XTheta), InputError);
  const std::string gif = stem + "anim.gif";
  animate_rollout(gif, scene, path, opt);
  int err = 0;
  GifFileType* g = DGifOpenFileName(gif.c_str(), &err);
  ASSERT_NE(g, nullptr);
  ASSERT_EQ(DGifSlurp(g), GIF_OK);
  EXPECT_EQ(g->SWidth, 640);
  EXPECT_EQ(g->ImageCount, static_cast<int>(path.size()));
  DGifCloseFile(g, &err);
}

INSTANTIATE_TEST_SUITE_P(Plots, Se3Scene, testing::Values("peg_in_hole_3d", "round_peg_3d"));
