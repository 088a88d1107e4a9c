#include "viz/canvas.hpp"

#include <cairo-svg.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cmdp/error.hpp"
#include "cmdp/viz/plots.hpp"

namespace cmdp::viz {

Format format_of(const std::string& file, bool allow_gif) {
  const auto ends_with = [&](const std::string& e) {
    return file.size() >= e.size() && file.compare(file.size() - e.size(), e.size(), e) == 0;
  };
  if (ends_with(".png")) return Format::Png;
  if (ends_with(".svg")) return Format::Svg;
  if (allow_gif && ends_with(".gif")) return Format::Gif;
  throw InputError(file, 0, allow_gif ? "animations are written as .gif or .svg" : "plots are written as .png or .svg");
}

Canvas::Canvas(const std::string& file, int width, int height) : file_(file), width_(width), height_(height) {
  if (width < 100 || height < 100 || width > 10000 || height > 10000)
    throw InputError(file, 0, "picture size must be between 100 and 10000 pixels per side");
  svg_ = format_of(file) == Format::Svg;
  start(svg_ ? cairo_svg_surface_create(file.c_str(), width, height)
             : cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
}

Canvas::Canvas(int width, int height) : width_(width), height_(height) {
  start(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
}

void Canvas::start(cairo_surface_t* surface) {
  surface_ = surface;
  cr_ = cairo_create(surface_);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

Canvas::~Canvas() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) cairo_surface_destroy(surface_);
}

void Canvas::finish() {
  cairo_destroy(cr_);
  cr_ = nullptr;
  cairo_surface_flush(surface_);
  cairo_status_t status = cairo_surface_status(surface_);
  if (status == CAIRO_STATUS_SUCCESS && !svg_ && !file_.empty()) status = cairo_surface_write_to_png(surface_, file_.c_str());
  cairo_surface_finish(surface_);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface_);
  cairo_surface_destroy(surface_);
  surface_ = nullptr;
  if (status != CAIRO_STATUS_SUCCESS)
    throw InputError(file_, 0, std::string("cannot write the picture: ") + cairo_status_to_string(status));
}

Axes equal_aspect(double left, double top, double right, double bottom, const Interval& x, const Interval& y) {
  return scaled_axes(left, top, std::min((right - left) / x.width(), (bottom - top) / y.width()), x, y);
}

Axes scaled_axes(double left, double top, double scale, const Interval& x, const Interval& y) {
  Axes a;
  a.left = left;
  a.top = top;
  a.right = left + x.width() * scale;
  a.bottom = top + y.width() * scale;
  a.x0 = x.lo;
  a.x1 = x.hi;
  a.y0 = y.lo;
  a.y1 = y.hi;
  return a;
}

Region scene_extent(const Scene& scene) {
  if (scene.space->drawing() != StateSpace::Drawing::Plane)
    throw InputError(scene.source, 0, "pictures are drawn for SE2 and SE3 scenes; " + scene.name + " is " + scene.space->name());
  Region r = scene.workspace;
  r.axis[se2::kY].lo -= scene.body_radius();
  return r;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double align) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.x_advance, y);
  cairo_show_text(cr, s.c_str());
  cairo_new_path(cr);  // no current point left behind for the next arc or line
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

void title(const Canvas& c, const std::string& s) {
  cairo_t* cr = c.cr();
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 15);
  text(cr, c.width() / 2.0, 28, s, 0.5);
}

namespace {
double nice_step(double span) {
  const double raw = span / 6.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}
}  // namespace

Axes in_scene_units(Axes a, const Scene& scene, bool y_is_length) {
  a.x_unit = scene.units.scale;
  if (y_is_length) a.y_unit = scene.units.scale;
  return a;
}

std::string length_label(const Scene& scene, const std::string& axis) {
  return axis + " (" + (scene.units.length == "unitless" ? std::string("scene units") : scene.units.length) + ")";
}

void frame(cairo_t* cr, const Axes& a, const std::string& xlabel, const std::string& ylabel, double xstep, double ystep,
           const std::vector<Tick>* xticks) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, a.left, a.top, a.right - a.left, a.bottom - a.top);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 12);
  if (xstep <= 0) xstep = nice_step(a.x1 - a.x0);
  if (ystep <= 0) ystep = nice_step(a.y1 - a.y0);
  std::vector<Tick> regular;
  for (double x = std::ceil(a.x0 / xstep - 1e-9) * xstep; x <= a.x1 + 1e-9; x += xstep) regular.push_back({x, number(x * a.x_unit)});
  for (const Tick& t : xticks ? *xticks : regular) {
    cairo_move_to(cr, a.px(t.at), a.bottom);
    cairo_line_to(cr, a.px(t.at), a.bottom + 5);
    cairo_stroke(cr);
    text(cr, a.px(t.at), a.bottom + 18, t.label, 0.5);
  }
  for (double y = std::ceil(a.y0 / ystep - 1e-9) * ystep; y <= a.y1 + 1e-9; y += ystep) {
    cairo_move_to(cr, a.left, a.py(y));
    cairo_line_to(cr, a.left - 5, a.py(y));
    cairo_stroke(cr);
    text(cr, a.left - 8, a.py(y) + 4, number(y * a.y_unit), 1.0);
  }
  text(cr, (a.left + a.right) / 2, a.bottom + 38, xlabel, 0.5);
  cairo_save(cr);
  cairo_translate(cr, a.left - 48, (a.top + a.bottom) / 2);
  cairo_rotate(cr, -M_PI / 2);
  text(cr, 0, 0, ylabel, 0.5);
  cairo_restore(cr);
}

void clip_to(cairo_t* cr, const Axes& a) {
  cairo_rectangle(cr, a.left, a.top, a.right - a.left, a.bottom - a.top);
  cairo_clip(cr);
}

void polygon_path(cairo_t* cr, const Axes& a, const Polygon& p) {
  cairo_move_to(cr, a.px(p[0].x), a.py(p[0].y));
  for (std::size_t i = 1; i < p.size(); ++i) cairo_line_to(cr, a.px(p[i].x), a.py(p[i].y));
  cairo_close_path(cr);
}

void draw_obstacles(cairo_t* cr, const Axes& a, const Scene& scene) {
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
  for (const auto& o : scene.polygons().obstacles) {
    polygon_path(cr, a, o);
    cairo_fill(cr);
  }
}

void draw_region_boxes(cairo_t* cr, const Scene& scene, const std::function<void(const Region&)>& box) {
  cairo_set_line_width(cr, 2.0);
  cairo_set_source_rgb(cr, 0.85, 0.1, 0.1);
  for (const auto& g : scene.goals) {
    box(g);
    cairo_stroke(cr);
  }
  const double dash[] = {6.0, 4.0};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_source_rgb(cr, 0.1, 0.3, 0.9);
  box(scene.start);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

void draw_regions(cairo_t* cr, const Axes& a, const Scene& scene) {
  draw_region_boxes(cr, scene, [&](const Region& r) {
    const Interval &x = r.axis[se2::kX], &y = r.axis[se2::kY];
    cairo_rectangle(cr, a.px(x.lo), a.py(y.hi), a.px(x.hi) - a.px(x.lo), a.py(y.lo) - a.py(y.hi));
  });
}

void draw_body(cairo_t* cr, const Axes& a, const Scene& scene, const Pose& pose, bool filled) {
  for (const auto& b : scene.polygons().body) {
    polygon_path(cr, a, place(b, pose));
    if (filled) cairo_fill_preserve(cr);
    cairo_stroke(cr);
  }
}

void draw_trace(cairo_t* cr, const Axes& a, const std::vector<Pose>& path) {
  if (path.empty()) return;
  cairo_move_to(cr, a.px(path[0][se2::kX]), a.py(path[0][se2::kY]));
  for (const Pose& p : path) cairo_line_to(cr, a.px(p[se2::kX]), a.py(p[se2::kY]));
  cairo_stroke(cr);
}

void colour_bar(cairo_t* cr, double x, double top, double bottom, double vmax, const std::string& label) {
  for (int i = 0; i < 100; ++i) {
    double r, g, b;
    viridis(i / 99.0, r, g, b);
    cairo_set_source_rgb(cr, r, g, b);
    const double y = bottom - (bottom - top) * (i + 1) / 100.0;
    cairo_rectangle(cr, x, y, 18, (bottom - top) / 100.0 + 0.5);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 11);
  for (int i = 0; i <= 4; ++i) text(cr, x + 22, bottom - (bottom - top) * i / 4.0 + 4, number(vmax * i / 4.0));
  text(cr, x - 4, top - 8, label);
}

void legend(cairo_t* cr, double x, double y, const std::vector<LegendEntry>& entries) {
  cairo_set_font_size(cr, 11);
  for (const auto& e : entries) {
    if (e.r < 0) {  // a continuation line: text only
      cairo_set_source_rgb(cr, 0, 0, 0);
      text(cr, x + 28, y, e.label);
      y += 16;
      continue;
    }
    cairo_set_source_rgb(cr, e.r, e.g, e.b);
    cairo_set_line_width(cr, 2.5);
    const double dash[] = {5.0, 3.0};
    cairo_set_dash(cr, dash, e.dashed ? 2 : 0, 0);
    cairo_move_to(cr, x, y - 4);
    cairo_line_to(cr, x + 22, y - 4);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, x + 28, y, e.label);
    y += 16;
  }
}

}  // namespace cmdp::viz
