#pragma once
// SE3 scenes on paper (private to src/viz): three orthographic views on one sheet, as in an
// engineering drawing. Front (x across, z up, looking along +y) top left, side (y across, z up,
// looking along -x) top right, top (x across, y up, seen from above) below the front view, all at
// one scale. In the front and side views the fixture is its section through the first goal's
// centre (a projection would hide a hole behind its own walls); in the top view it is seen from
// above, each solid shaded by the height of its top face. The body is drawn as its silhouette
// (the outline of its projection) at each pose.
#include <cairo.h>

#include <functional>
#include <string>
#include <vector>

#include "viz/canvas.hpp"

namespace cmdp::viz {

struct View {
  int u = 0, v = 2;    // world axes across and up (0 x, 1 y, 2 z)
  int normal = 1;      // the axis looked along
  bool section = true; // the fixture cut at `cut` on the normal axis; otherwise seen from above
  double cut = 0.0;
  std::string label;   // e.g. "front: x-z, section at y = 0"
  Axes a;
};

// The three views laid out in the box [left, right] x [top, bottom] at one scale; the fourth
// quarter (bottom right) is left for a legend: where it starts is `legend_x`, `legend_y`.
struct Sheet {
  std::vector<View> views;
  double legend_x = 0, legend_y = 0;
};
Sheet sheet_views(const Scene& scene, double left, double top, double right, double bottom);

// Everything below draws clipped to the view's box when called between clip_to(cr, view.a) and
// cairo_restore.
void draw_fixture(cairo_t* cr, const View& view, const Scene& scene);
// Goal regions red and solid, the start region blue and dashed (their position boxes).
void draw_regions(cairo_t* cr, const View& view, const Scene& scene);
void draw_body(cairo_t* cr, const View& view, const Scene& scene, const Pose& pose, bool filled);
void draw_trace(cairo_t* cr, const View& view, const std::vector<Pose>& path);
void draw_point(cairo_t* cr, const View& view, const Pose& pose, double radius);
// The view's frame, ticks, axis labels and its name above it.
void frame(cairo_t* cr, const View& view, const Scene& scene);  // labelled in the scene's units
// Every view of the sheet: the fixture, then draw(view), clipped to the view's box; then its frame.
void draw_views(cairo_t* cr, const Sheet& sheet, const Scene& scene, const std::function<void(const View&)>& draw);

// The convex hull of points (counter-clockwise, collinear points dropped), Andrew's monotone chain.
Polygon convex_hull(std::vector<Vec2> points);
// The outline of a body-frame solid's projection at `pose`, in (u, v).
Polygon silhouette(const Solid& solid, const Pose& pose, int u, int v);
// The section of the convex hull of `solid` by the plane {p[axis] = at}, in (u, v): empty if the
// plane misses it.
Polygon section(const Solid& solid, int axis, double at, int u, int v);

}  // namespace cmdp::viz
