#include "cmdp/viz/value_plot.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "cmdp/error.hpp"

namespace cmdp {

void viridis(double t, double& r, double& g, double& b) {
  // Nine samples of matplotlib's viridis, linearly interpolated (readable in greyscale: monotone
  // in lightness).
  static const double k[9][3] = {{0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530},
                                 {0.207, 0.372, 0.553}, {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551},
                                 {0.135, 0.659, 0.518}, {0.478, 0.821, 0.318}, {0.993, 0.906, 0.144}};
  t = std::clamp(t, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(t));
  const double f = t - i;
  r = k[i][0] + f * (k[i + 1][0] - k[i][0]);
  g = k[i][1] + f * (k[i + 1][1] - k[i][1]);
  b = k[i][2] + f * (k[i + 1][2] - k[i][2]);
}

namespace {

// World (x, y) -> pixels, preserving the aspect ratio, inside a plot box.
struct View {
  double x0, y0, scale, left, bottom;
  double px(double x) const { return left + (x - x0) * scale; }
  double py(double y) const { return bottom - (y - y0) * scale; }
};

void polygon_path(cairo_t* cr, const View& v, const Polygon& p) {
  cairo_move_to(cr, v.px(p[0].x), v.py(p[0].y));
  for (std::size_t i = 1; i < p.size(); ++i) cairo_line_to(cr, v.px(p[i].x), v.py(p[i].y));
  cairo_close_path(cr);
}

void region_path(cairo_t* cr, const View& v, const Region& r) {
  cairo_rectangle(cr, v.px(r.x.lo), v.py(r.y.hi), (r.x.hi - r.x.lo) * v.scale, (r.y.hi - r.y.lo) * v.scale);
}

void text(cairo_t* cr, double x, double y, const std::string& s, double align = 0.0) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.width, y);
  cairo_show_text(cr, s.c_str());
}

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", v + 0.0);  // + 0.0: no "-0"
  return buf;
}

}  // namespace

void plot_value(const std::string& file, const Scene& scene, const Mdp& mdp, const Solution& solution,
                const std::vector<Pose>& path, const PlotOptions& opt) {
  const auto ends_with = [&](const char* ext) {
    const std::string e(ext);
    return file.size() >= e.size() && file.compare(file.size() - e.size(), e.size(), e) == 0;
  };
  const bool svg = ends_with(".svg");
  if (!svg && !ends_with(".png")) throw InputError(file, 0, "plots are written as .png or .svg");

  cairo_surface_t* surface = svg ? cairo_svg_surface_create(file.c_str(), opt.width, opt.height)
                                 : cairo_image_surface_create(CAIRO_FORMAT_RGB24, opt.width, opt.height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // Plot box: margins for the axes, the title and the colour bar.
  const double left = 70, right = opt.width - 110, top = 50, bottom = opt.height - 55;
  // The view: the workspace of the pivot, extended down by the body's reach so that the obstacles
  // the body touches are in the picture.
  Region ws = scene.workspace;
  ws.y.lo -= scene.body_radius();
  const double scale = std::min((right - left) / ws.x.width(), (bottom - top) / ws.y.width());
  const View v{ws.x.lo, ws.y.lo, scale, left, bottom};

  cairo_save(cr);
  cairo_rectangle(cr, v.px(ws.x.lo), v.py(ws.y.hi), ws.x.width() * scale, ws.y.width() * scale);
  cairo_clip(cr);
  // Obstacles.
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
  for (const auto& o : scene.obstacles) {
    polygon_path(cr, v, o);
    cairo_fill(cr);
  }
  // States by value, low first so high values stay visible.
  double vmax = 0.0;
  for (std::size_t s = 0; s < mdp.num_states(); ++s) vmax = std::max(vmax, mdp.is_goal(s) ? 1.0 : solution.value[s]);
  if (vmax <= 0) vmax = 1.0;
  std::vector<std::size_t> order(mdp.num_states());
  std::iota(order.begin(), order.end(), 0);
  auto value_of = [&](std::size_t s) { return mdp.is_goal(s) ? 1.0 : solution.value[s]; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return value_of(a) < value_of(b); });
  const double radius = std::max(1.2, std::min(3.0, 2400.0 / std::sqrt(static_cast<double>(mdp.num_states()) + 1) / 40));
  for (std::size_t s : order) {
    double r, g, b;
    viridis(value_of(s) / vmax, r, g, b);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_arc(cr, v.px(mdp.states[s].x), v.py(mdp.states[s].y), radius, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  // Goal and start regions.
  cairo_set_line_width(cr, 2.0);
  cairo_set_source_rgb(cr, 0.85, 0.1, 0.1);
  for (const auto& g : scene.goals) {
    region_path(cr, v, g);
    cairo_stroke(cr);
  }
  const double dash[] = {6.0, 4.0};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_source_rgb(cr, 0.1, 0.3, 0.9);
  region_path(cr, v, scene.start);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  // The executed path: the pivot's trace, and the body every few steps.
  if (!path.empty()) {
    cairo_set_source_rgba(cr, 0.9, 0.2, 0.6, 0.55);
    cairo_set_line_width(cr, 1.0);
    const std::size_t every = std::max<std::size_t>(1, path.size() / 8);
    for (std::size_t i = 0; i < path.size(); i += every)
      for (const auto& b : scene.body) {
        polygon_path(cr, v, place(b, path[i]));
        cairo_stroke(cr);
      }
    for (const auto& b : scene.body) {
      polygon_path(cr, v, place(b, path.back()));
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.9, 0.2, 0.6);
    cairo_set_line_width(cr, 2.5);
    cairo_move_to(cr, v.px(path[0].x), v.py(path[0].y));
    for (const Pose& p : path) cairo_line_to(cr, v.px(p.x), v.py(p.y));
    cairo_stroke(cr);
  }
  cairo_restore(cr);

  // Frame, ticks and labels.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, v.px(ws.x.lo), v.py(ws.y.hi), ws.x.width() * scale, ws.y.width() * scale);
  cairo_stroke(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 12);
  const double step = ws.x.width() > 3 ? 1.0 : 0.5;
  for (double x = std::ceil(ws.x.lo / step) * step; x <= ws.x.hi + 1e-9; x += step) {
    cairo_move_to(cr, v.px(x), v.py(ws.y.lo));
    cairo_line_to(cr, v.px(x), v.py(ws.y.lo) + 5);
    cairo_stroke(cr);
    text(cr, v.px(x), v.py(ws.y.lo) + 18, format(x), 0.5);
  }
  for (double y = std::ceil(ws.y.lo / step) * step; y <= ws.y.hi + 1e-9; y += step) {
    cairo_move_to(cr, v.px(ws.x.lo), v.py(y));
    cairo_line_to(cr, v.px(ws.x.lo) - 5, v.py(y));
    cairo_stroke(cr);
    text(cr, v.px(ws.x.lo) - 8, v.py(y) + 4, format(y), 1.0);
  }
  text(cr, (v.px(ws.x.lo) + v.px(ws.x.hi)) / 2, v.py(ws.y.lo) + 38, "x (scene units; dots: sampled states of the pivot)", 0.5);
  cairo_save(cr);
  cairo_translate(cr, 22, (v.py(ws.y.lo) + v.py(ws.y.hi)) / 2);
  cairo_rotate(cr, -M_PI / 2);
  text(cr, 0, 0, "y (scene units)", 0.5);
  cairo_restore(cr);
  cairo_set_font_size(cr, 15);
  text(cr, opt.width / 2.0, 30, opt.title, 0.5);

  // Colour bar with the legend.
  const double bx = v.px(ws.x.hi) + 25, by0 = v.py(ws.y.hi), by1 = v.py(ws.y.lo);
  for (int i = 0; i < 100; ++i) {
    double r, g, b;
    viridis(i / 99.0, r, g, b);
    cairo_set_source_rgb(cr, r, g, b);
    const double y = by1 - (by1 - by0) * (i + 1) / 100.0;
    cairo_rectangle(cr, bx, y, 18, (by1 - by0) / 100.0 + 0.5);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 11);
  for (int i = 0; i <= 4; ++i) text(cr, bx + 22, by1 - (by1 - by0) * i / 4.0 + 4, format(vmax * i / 4.0));
  text(cr, bx - 4, by0 - 8, "value");
  cairo_set_font_size(cr, 10);
  text(cr, bx - 4, by1 + 18, "red: goal");
  text(cr, bx - 4, by1 + 31, "blue: start");

  cairo_destroy(cr);
  cairo_surface_flush(surface);
  const cairo_status_t status =
      svg ? cairo_surface_status(surface) : cairo_surface_write_to_png(surface, file.c_str());
  cairo_surface_finish(surface);
  const cairo_status_t final_status = status != CAIRO_STATUS_SUCCESS ? status : cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (final_status != CAIRO_STATUS_SUCCESS)
    throw InputError(file, 0, std::string("cannot write the plot: ") + cairo_status_to_string(final_status));
}

}  // namespace cmdp
