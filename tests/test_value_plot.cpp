#include "cmdp/viz/value_plot.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "cmdp/error.hpp"
#include "cmdp/planner.hpp"

using namespace cmdp;

TEST(ValuePlot, DrawsObstaclesWhereTheSceneHasThemAndWritesSvg) {
  const Scene scene = load_scene("peg_in_hole");
  PlanOptions po;
  po.samples = 300;
  po.goal_samples = 5;
  po.samples_per_action = 2;
  po.threads = 2;
  const auto plan = plan_full(scene, po);
  const std::vector<Pose> path = {{1.0, 2.3, 0.0}, {0.5, 1.5, 0.0}};
  PlotOptions opt;
  opt.width = 800;
  opt.height = 600;
  opt.title = "test";
  const std::string png = testing::TempDir() + "/value.png";
  plot_value(png, scene, plan->mdp, plan->solution, path, opt);

  cairo_surface_t* img = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(img), 800);
  EXPECT_EQ(cairo_image_surface_get_height(img), 600);
  // Recompute the view as the plot does, and sample pixels inside and outside an obstacle.
  const double left = 70, right = 800 - 110, top = 50, bottom = 600 - 55;
  Region ws = scene.workspace;
  ws.y.lo -= scene.body_radius();
  const double scale = std::min((right - left) / ws.x.width(), (bottom - top) / ws.y.width());
  auto pixel = [&](double x, double y) {
    const int px = static_cast<int>(left + (x - ws.x.lo) * scale), py = static_cast<int>(bottom - (y - ws.y.lo) * scale);
    cairo_surface_flush(img);
    const unsigned char* d = cairo_image_surface_get_data(img) + py * cairo_image_surface_get_stride(img) + 4 * px;
    return std::array<int, 3>{d[2], d[1], d[0]};  // BGRA in memory on little-endian
  };
  const auto inside = pixel(-1.0, -0.5);  // in the surface left of the hole
  EXPECT_NEAR(inside[0], 140, 3);
  EXPECT_EQ(inside[0], inside[1]);
  const auto hole = pixel(0.0, -0.6);  // in the hole, below every state: white
  EXPECT_EQ(hole[0], 255);
  EXPECT_EQ(hole[2], 255);
  cairo_surface_destroy(img);

  const std::string svg = testing::TempDir() + "/value.svg";
  plot_value(svg, scene, plan->mdp, plan->solution, path, opt);
  std::ifstream in(svg);
  std::string head((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(head.find("<svg"), std::string::npos);
  EXPECT_NE(head.find("width=\"800\""), std::string::npos);

  EXPECT_THROW(plot_value(testing::TempDir() + "/value.jpg", scene, plan->mdp, plan->solution, path, opt), InputError);
  EXPECT_THROW(plot_value("/no/such/dir/value.png", scene, plan->mdp, plan->solution, path, opt), InputError);
}
