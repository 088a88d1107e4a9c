#include <algorithm>

#include "cmdp/viz/plots.hpp"
#include "viz/canvas.hpp"
#include "viz/views3d.hpp"

namespace cmdp {
namespace {

// Light (early) to dark (late): where the body presses on the fixture is where the poses crowd.
void body_colour(cairo_t* cr, double t) { cairo_set_source_rgba(cr, 0.95 - 0.75 * t, 0.55 - 0.45 * t, 0.2, 0.35 + 0.5 * t); }

const std::vector<viz::LegendEntry> kLegend = {{0.85, 0.1, 0.1, false, "goal"},
                                               {0.1, 0.3, 0.9, true, "start"},
                                               {0.9, 0.2, 0.6, false, "pivot path"},
                                               {0.95, 0.55, 0.2, false, "body, early"},
                                               {0.2, 0.1, 0.2, false, "body, last"}};

// SE3: the same in the three views of viz/views3d.hpp; returns the front view's frame.
PlotFrame plot_rollout_views(const std::string& file, const Scene& scene, const std::vector<Pose>& path,
                             const PlotOptions& opt) {
  viz::Canvas c(file, opt.width, opt.height);
  cairo_t* cr = c.cr();
  const viz::Sheet sheet = viz::sheet_views(scene, 70, 70, opt.width - 20.0, opt.height - 55.0);
  const std::size_t n = path.size();
  const std::size_t every = std::max<std::size_t>(1, n / 12);
  viz::draw_views(cr, sheet, scene, [&](const viz::View& view) {
    viz::draw_regions(cr, view, scene);
    cairo_set_line_width(cr, 1.2);
    for (std::size_t i = 0; i < n; i += every) {
      body_colour(cr, n > 1 ? static_cast<double>(i) / (n - 1) : 1.0);
      viz::draw_body(cr, view, scene, path[i], false);
    }
    if (n) {
      cairo_set_source_rgba(cr, 0.2, 0.1, 0.2, 0.9);
      cairo_set_line_width(cr, 2.0);
      viz::draw_body(cr, view, scene, path.back(), false);
      cairo_set_source_rgb(cr, 0.9, 0.2, 0.6);
      viz::draw_trace(cr, view, path);
      viz::draw_point(cr, view, path.front(), 4);
    }
  });
  viz::title(c, opt.title);
  viz::legend(cr, sheet.legend_x, sheet.legend_y, kLegend);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 11);
  viz::text(cr, sheet.legend_x, sheet.legend_y + 100, std::to_string(n ? n - 1 : 0) + " steps");
  c.finish();
  return sheet.views.front().a.frame();
}

}  // namespace

PlotFrame plot_rollout(const std::string& file, const Scene& scene, const std::vector<Pose>& path, const PlotOptions& opt) {
  if (scene.space->drawing() == StateSpace::Drawing::Views3d) return plot_rollout_views(file, scene, path, opt);
  viz::Canvas c(file, opt.width, opt.height);
  cairo_t* cr = c.cr();
  const Region ext = viz::scene_extent(scene);
  const viz::Axes a = viz::equal_aspect(80, 50, opt.width - 150.0, opt.height - 60.0, ext.axis[se2::kX], ext.axis[se2::kY]);
  cairo_save(cr);
  viz::clip_to(cr, a);
  viz::draw_obstacles(cr, a, scene);
  viz::draw_regions(cr, a, scene);
  // The body every few steps, from light (early) to dark (late): contact is where it presses.
  const std::size_t n = path.size();
  const std::size_t every = std::max<std::size_t>(1, n / 12);
  cairo_set_line_width(cr, 1.5);
  for (std::size_t i = 0; i < n; i += every) {
    const double t = n > 1 ? static_cast<double>(i) / (n - 1) : 1.0;
    body_colour(cr, t);
    viz::draw_body(cr, a, scene, path[i], false);
  }
  if (n) {
    cairo_set_source_rgba(cr, 0.2, 0.1, 0.2, 0.9);
    cairo_set_line_width(cr, 2.0);
    viz::draw_body(cr, a, scene, path.back(), false);
    cairo_set_source_rgb(cr, 0.9, 0.2, 0.6);
    cairo_set_line_width(cr, 2.0);
    viz::draw_trace(cr, a, path);
    cairo_arc(cr, a.px(path.front()[se2::kX]), a.py(path.front()[se2::kY]), 4, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  cairo_restore(cr);
  viz::frame(cr, viz::in_scene_units(a, scene), viz::length_label(scene, "x"), viz::length_label(scene, "y"));
  viz::title(c, opt.title);
  viz::legend(cr, a.right + 20, a.top + 20, kLegend);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 11);
  viz::text(cr, a.right + 20, a.top + 120, std::to_string(n ? n - 1 : 0) + " steps");
  c.finish();
  return a.frame();
}

}  // namespace cmdp
