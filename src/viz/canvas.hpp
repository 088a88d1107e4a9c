#pragma once
// What every cmdp picture shares (private to src/viz): a Cairo surface for a PNG or SVG file,
// linear axes from data to pixels, the scene drawn to scale, ticks, labels, title, colour bar and
// legend. Each kind of plot is its own file on top of this.
#include <cairo.h>

#include <functional>
#include <string>
#include <vector>

#include "cmdp/scene.hpp"
#include "cmdp/viz/plots.hpp"

namespace cmdp::viz {

enum class Format { Png, Svg, Gif };
// The format by the file's extension; InputError for anything else (gif only where allowed).
Format format_of(const std::string& file, bool allow_gif = false);

// A picture being drawn: SVG surfaces write to the file as they go, image surfaces on finish().
class Canvas {
 public:
  Canvas(const std::string& file, int width, int height);  // .png or .svg
  explicit Canvas(int width, int height);                   // in memory (animation frames)
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  ~Canvas();
  cairo_t* cr() const { return cr_; }
  cairo_surface_t* surface() const { return surface_; }
  int width() const { return width_; }
  int height() const { return height_; }
  void finish();  // throws InputError if the file could not be written

 private:
  void start(cairo_surface_t* surface);  // white background, the font
  std::string file_;
  bool svg_ = false;
  int width_, height_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

// A plot box and the data ranges it shows.
struct Axes {
  double left = 0, top = 0, right = 0, bottom = 0;  // pixels
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;            // data
  double x_unit = 1, y_unit = 1;  // a tick's label is its data value times these (planner -> the scene's units)
  double px(double x) const { return left + (x - x0) / (x1 - x0) * (right - left); }
  double py(double y) const { return bottom - (y - y0) / (y1 - y0) * (bottom - top); }
  PlotFrame frame() const { return {left, top, right, bottom, x0, x1, y0, y1}; }
};
// Axes of equal scale in x and y filling at most the box, anchored at its top left.
Axes equal_aspect(double left, double top, double right, double bottom, const Interval& x, const Interval& y);
// Axes showing x across and y up at `scale` pixels per data unit, their top left at (left, top).
Axes scaled_axes(double left, double top, double scale, const Interval& x, const Interval& y);
// The axes labelled in the scene's units: lengths (x, and y if y_is_length) times its scale.
Axes in_scene_units(Axes a, const Scene& scene, bool y_is_length = true);
// "x (m)", or "x (scene units)" for a unitless scene.
std::string length_label(const Scene& scene, const std::string& axis);
// The part of the plane a scene's pictures show: the workspace, extended down by the body's reach.
Region scene_extent(const Scene& scene);

void text(cairo_t* cr, double x, double y, const std::string& s, double align = 0.0);
std::string number(double v);
void title(const Canvas& c, const std::string& s);
// Frame, ticks and axis labels; ticks every `xstep` / `ystep` data units (0: chosen).
// Custom x ticks (data value, label) replace the regular ones when given.
struct Tick {
  double at;
  std::string label;
};
void frame(cairo_t* cr, const Axes& a, const std::string& xlabel, const std::string& ylabel, double xstep = 0,
           double ystep = 0, const std::vector<Tick>* xticks = nullptr);
void clip_to(cairo_t* cr, const Axes& a);

void polygon_path(cairo_t* cr, const Axes& a, const Polygon& p);
void draw_obstacles(cairo_t* cr, const Axes& a, const Scene& scene);
// Goal regions red and solid, the start region blue and dashed, each outlined by box(region).
void draw_region_boxes(cairo_t* cr, const Scene& scene, const std::function<void(const Region&)>& box);
// The same in x-y.
void draw_regions(cairo_t* cr, const Axes& a, const Scene& scene);
void draw_body(cairo_t* cr, const Axes& a, const Scene& scene, const Pose& pose, bool filled);
void draw_trace(cairo_t* cr, const Axes& a, const std::vector<Pose>& path);

// A vertical viridis colour bar from 0 to vmax at x, spanning pixel rows [top, bottom].
void colour_bar(cairo_t* cr, double x, double top, double bottom, double vmax, const std::string& label);
struct LegendEntry {
  double r, g, b;  // r < 0: no line (the label continues the entry above)
  bool dashed;
  std::string label;
};
void legend(cairo_t* cr, double x, double y, const std::vector<LegendEntry>& entries);

}  // namespace cmdp::viz
