// Every kind of picture renders for every built-in scene, at the requested size, in PNG and SVG;
// obstacles are drawn where the scene puts them; a plan without options gets a picture saying so.
#include "cmdp/viz/plots.hpp"

#include <cairo.h>
#include <gif_lib.h>
#include <gtest/gtest.h>

#include "cmdp/engines/engines.hpp"
#include "png_image.hpp"

#include <array>
#include <fstream>
#include <string>

#include "cmdp/error.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/planner.hpp"

using namespace cmdp;
using namespace cmdp::se2;  // kX, kY, kTheta: these tests are about SE2 scenes

namespace {

std::string temp(const std::string& name) { return testing::TempDir() + "/plots_" + name; }

using cmdp_test::Png;

std::string read(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

void expect_svg(const std::string& path, int w, int h) {
  const std::string s = read(path);
  EXPECT_NE(s.find("<svg"), std::string::npos) << path;
  EXPECT_NE(s.find("width=\"" + std::to_string(w) + "\""), std::string::npos) << path;
  EXPECT_NE(s.find("height=\"" + std::to_string(h) + "\""), std::string::npos) << path;
}

void expect_png(const std::string& path, int w, int h) {
  const Png png(path);
  ASSERT_TRUE(png.ok()) << path;
  EXPECT_EQ(png.width(), w) << path;
  EXPECT_EQ(png.height(), h) << path;
}

struct ScenePlan {
  Scene scene;
  std::unique_ptr<Plan> plan;
  std::vector<Pose> path;
};

ScenePlan small_composite(const std::string& name) {
  ScenePlan sp{load_scene(name), nullptr, {}};
  PlanOptions po;
  po.samples = 300;
  po.goal_samples = 5;
  po.samples_per_action = 2;
  po.composite.option_samples = 2;
  const auto engine = make_engine(sp.scene);
  sp.plan = plan_composite(sp.scene, *engine, po);
  const auto sim = engine->make_simulator();
  const auto noise = make_noise_model(sp.scene);
  auto controller = make_executor(sp.scene, *engine, *sp.plan);
  rollout(sp.scene, *noise, *controller, *sim, 0, 0, &sp.path);
  return sp;
}

}  // namespace

class EveryScene : public testing::TestWithParam<const char*> {};

TEST_P(EveryScene, EveryKindRendersAtTheRequestedSize) {
  const ScenePlan sp = small_composite(GetParam());
  const Mdp& m = sp.plan->mdp;
  PlotOptions opt;
  opt.width = 640;
  opt.height = 480;
  opt.title = std::string(GetParam()) + " test";
  OptionCone cone{sp.path.front(), m.states[0], {sp.path}};
  for (const char* ext : {".png", ".svg"}) {
    const std::string stem = temp(std::string(GetParam()) + "_");
    plot_value(stem + "value" + ext, sp.scene, m, sp.plan->solution.value, sp.path, opt);
    plot_value(stem + "xtheta" + ext, sp.scene, m, sp.plan->solution.value, sp.path, opt, Projection::XTheta);
    plot_rollout(stem + "rollout" + ext, sp.scene, sp.path, opt);
    plot_options(stem + "options" + ext, sp.scene, m, &cone, opt);
    plot_sweep(stem + "sweep" + ext, {{Method::Composite, 2, 1000, 0.9, 30}, {Method::Composite, 2, 5000, 1.0, 25}, {Method::Full, 0, 5000, 0.7, 28}},
               opt);
    for (const char* kind : {"value", "xtheta", "rollout", "options", "sweep"}) {
      const std::string file = stem + kind + ext;
      if (std::string(ext) == ".png") expect_png(file, 640, 480);
      else expect_svg(file, 640, 480);
    }
  }
  // The animation: one frame per pose, at the requested size.
  const std::string gif = temp(std::string(GetParam()) + "_anim.gif");
  animate_rollout(gif, sp.scene, sp.path, opt);
  int err = 0;
  GifFileType* g = DGifOpenFileName(gif.c_str(), &err);
  ASSERT_NE(g, nullptr);
  ASSERT_EQ(DGifSlurp(g), GIF_OK);
  EXPECT_EQ(g->SWidth, 640);
  EXPECT_EQ(g->SHeight, 480);
  EXPECT_EQ(g->ImageCount, static_cast<int>(sp.path.size()));
  DGifCloseFile(g, &err);
}

// Obstacles are grey exactly where the scene has them: pixels at each obstacle's centroid and at
// points of free space (away from region outlines), through the frame the plot reports.
TEST_P(EveryScene, ObstaclesAreDrawnWhereTheSceneHasThem) {
  const Scene scene = load_scene(GetParam());
  PlotOptions opt;
  opt.width = 800;
  opt.height = 600;
  const std::string file = temp(std::string(GetParam()) + "_obstacles.png");
  const PlotFrame f = plot_rollout(file, scene, {}, opt);
  const Png png(file);
  ASSERT_TRUE(png.ok());
  int inside = 0, outside = 0;
  for (const Polygon& o : scene.polygons().obstacles) {
    double cx = 0, cy = 0;
    for (const Vec2& v : o) {
      cx += v.x / o.size();
      cy += v.y / o.size();
    }
    if (cx < f.x0 || cx > f.x1 || cy < f.y0 || cy > f.y1) continue;
    const auto c = png.at(f.px(cx), f.py(cy));
    EXPECT_NEAR(c[0], 140, 3) << "obstacle centroid " << cx << ", " << cy;
    EXPECT_EQ(c[0], c[2]);
    ++inside;
  }
  const auto near_region_edge = [&](double x, double y) {
    std::vector<Region> regions = scene.goals;
    regions.push_back(scene.start);
    for (const Region& r : regions) {
      const double px = f.px(x), py = f.py(y);
      const double l = f.px(r.axis[kX].lo), rr = f.px(r.axis[kX].hi), t = f.py(r.axis[kY].hi), b = f.py(r.axis[kY].lo);
      const bool in_x = px > l - 4 && px < rr + 4, in_y = py > t - 4 && py < b + 4;
      if ((in_y && (std::abs(px - l) < 4 || std::abs(px - rr) < 4)) || (in_x && (std::abs(py - t) < 4 || std::abs(py - b) < 4)))
        return true;
    }
    return false;
  };
  for (int i = 1; i < 20; ++i)
    for (int j = 1; j < 20; ++j) {
      const double x = f.x0 + (f.x1 - f.x0) * i / 20.0, y = f.y0 + (f.y1 - f.y0) * j / 20.0;
      bool in_obstacle = false, near_obstacle = false;
      for (const Polygon& o : scene.polygons().obstacles) {
        const Polygon dot = {{x - 0.02, y - 0.02}, {x + 0.02, y - 0.02}, {x + 0.02, y + 0.02}, {x - 0.02, y + 0.02}};
        const double sep = sat_separation(dot, o);
        in_obstacle |= sep < -0.05;
        near_obstacle |= sep < 0.02;
      }
      if (near_region_edge(x, y)) continue;
      const auto c = png.at(f.px(x), f.py(y));
      if (in_obstacle) {
        EXPECT_NEAR(c[0], 140, 3) << x << ", " << y;
        ++inside;
      } else if (!near_obstacle) {
        EXPECT_EQ(c[0] + c[1] + c[2], 3 * 255) << "free space at " << x << ", " << y << " is not white";
        ++outside;
      }
    }
  EXPECT_GT(inside, 0);
  EXPECT_GT(outside, 50);
}

INSTANTIATE_TEST_SUITE_P(Plots, EveryScene, testing::Values("peg_in_hole", "narrow_corridor", "block_opening"));

TEST(Plots, APlanWithoutOptionsSaysSo) {
  const Scene scene = load_scene("peg_in_hole");
  PlanOptions po;
  po.samples = 300;
  po.goal_samples = 5;
  po.samples_per_action = 2;
  const auto plan = plan_full(scene, *cmdp::make_engine(scene), po);
  ASSERT_TRUE(plan->mdp.option_target.empty());
  PlotOptions opt;
  plot_options(temp("no_options.svg"), scene, plan->mdp, nullptr, opt);
  const std::string svg = read(temp("no_options.svg"));
  // Cairo writes SVG text as glyph outlines, so the message is checked in the PNG: red pixels
  // across the middle of the plot box.
  const PlotFrame f = plot_options(temp("no_options.png"), scene, plan->mdp, nullptr, opt);
  const Png png(temp("no_options.png"));
  ASSERT_TRUE(png.ok());
  int red = 0;
  const double cy = (f.top + f.bottom) / 2;
  for (double x = f.left; x < f.right; x += 1)
    for (double y = cy - 16; y < cy + 4; y += 1) {
      const auto c = png.at(x, y);
      red += c[0] > 120 && c[1] < 80 && c[2] < 80;
    }
  EXPECT_GT(red, 100) << "no red message in the middle of the picture";
  EXPECT_FALSE(svg.empty());
}

TEST(Plots, BadFileNamesAreInputErrors) {
  const Scene scene = load_scene("peg_in_hole");
  PlotOptions opt;
  EXPECT_THROW(plot_rollout(temp("x.jpg"), scene, {}, opt), InputError);
  EXPECT_THROW(plot_rollout("/no/such/dir/x.png", scene, {}, opt), InputError);
  EXPECT_THROW(animate_rollout(temp("x.png"), scene, {{0, 2, 0}}, opt), InputError);
  EXPECT_THROW(animate_rollout(temp("x.gif"), scene, {}, opt), InputError);
  EXPECT_THROW(plot_sweep(temp("x.png"), {}, opt), InputError);
  opt.width = 10;
  EXPECT_THROW(plot_rollout(temp("small.png"), scene, {}, opt), InputError);
}
