#include "viz/views3d.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "cmdp/space/se3.hpp"

namespace cmdp::viz {
namespace {

double coord(const Vec3& p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }

double cross(const Vec2& o, const Vec2& a, const Vec2& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

void path_of(cairo_t* cr, const View& view, const Polygon& p) {
  if (p.empty()) return;
  cairo_move_to(cr, view.a.px(p[0].x), view.a.py(p[0].y));
  for (std::size_t i = 1; i < p.size(); ++i) cairo_line_to(cr, view.a.px(p[i].x), view.a.py(p[i].y));
  cairo_close_path(cr);
}

const char* axis_letter(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

}  // namespace

Polygon convex_hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (pts.size() < 3) return pts;
  Polygon hull(2 * pts.size());
  std::size_t k = 0;
  for (const Vec2& p : pts) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

Polygon section(const Solid& solid, int axis, double at, int u, int v) {
  // Every vertex of a convex solid's section lies on an edge of the solid, and every edge joins two
  // of its points: the section is the hull of where the segments between points cross the plane.
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < solid.size(); ++i) {
    const double di = coord(solid[i], axis) - at;
    if (di == 0) pts.push_back({coord(solid[i], u), coord(solid[i], v)});
    for (std::size_t j = i + 1; j < solid.size(); ++j) {
      const double dj = coord(solid[j], axis) - at;
      if ((di < 0 && dj > 0) || (di > 0 && dj < 0)) {
        const double t = di / (di - dj);
        pts.push_back({coord(solid[i], u) + t * (coord(solid[j], u) - coord(solid[i], u)),
                       coord(solid[i], v) + t * (coord(solid[j], v) - coord(solid[i], v))});
      }
    }
  }
  return convex_hull(std::move(pts));
}

Sheet sheet_views(const Scene& scene, double left, double top, double right, double bottom) {
  Region ext = scene.workspace;
  ext.axis[se3::kZ].lo -= scene.body_radius();  // the body hangs below its pivot
  const Interval &x = ext.axis[se3::kX], &y = ext.axis[se3::kY], &z = ext.axis[se3::kZ];
  const Region& goal = scene.goals.front();
  const double gap_x = 80, gap_y = 75;  // room for the tick labels and the next view's title
  const double scale = std::min((right - left - gap_x) / (x.width() + y.width()), (bottom - top - gap_y) / (z.width() + y.width()));
  const auto axes = [&](double l, double t, const Interval& across, const Interval& up) {
    return scaled_axes(l, t, scale, across, up);
  };
  Sheet sheet;
  const double gx = goal.axis[se3::kX].mid(), gy = goal.axis[se3::kY].mid();
  View front{0, 2, 1, true, gy, "front: x-z, fixture cut at y = " + number(gy), axes(left, top, x, z)};
  View side{1, 2, 0, true, gx, "side: y-z, fixture cut at x = " + number(gx),
            axes(front.a.right + gap_x, top, y, z)};
  View above{0, 1, 2, false, 0.0, "top: x-y, from above", axes(left, front.a.bottom + gap_y, x, y)};
  sheet.views = {front, side, above};
  sheet.legend_x = side.a.left;
  sheet.legend_y = above.a.top + 10;
  return sheet;
}

void draw_fixture(cairo_t* cr, const View& view, const Scene& scene) {
  if (view.section) {
    cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
    cairo_set_line_width(cr, 1.0);
    for (const Solid& s : scene.solids().obstacles) {
      path_of(cr, view, section(s, view.normal, view.cut, view.u, view.v));
      cairo_fill_preserve(cr);
      cairo_stroke(cr);  // no antialiased seam between solids that touch
    }
    return;
  }
  // From above: lower tops first and lighter, so that what is higher covers it.
  std::vector<std::pair<double, const Solid*>> order;
  double lo = 1e300, hi = -1e300;
  for (const Solid& s : scene.solids().obstacles) {
    double top = -1e300;
    for (const Vec3& p : s) top = std::max(top, coord(p, view.normal));
    order.push_back({top, &s});
    lo = std::min(lo, top);
    hi = std::max(hi, top);
  }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  cairo_set_line_width(cr, 1.0);
  for (const auto& [top, s] : order) {
    const double f = hi > lo ? (top - lo) / (hi - lo) : 1.0;
    const double g = 0.8 - 0.25 * f;
    cairo_set_source_rgb(cr, g, g, g);
    std::vector<Vec2> pts;
    for (const Vec3& p : *s) pts.push_back({coord(p, view.u), coord(p, view.v)});
    path_of(cr, view, convex_hull(std::move(pts)));
    cairo_fill_preserve(cr);
    cairo_stroke(cr);
  }
}

void draw_regions(cairo_t* cr, const View& view, const Scene& scene) {
  draw_region_boxes(cr, scene, [&](const Region& r) {
    const Interval &a = r.axis[view.u], &b = r.axis[view.v];
    cairo_rectangle(cr, view.a.px(a.lo), view.a.py(b.hi), view.a.px(a.hi) - view.a.px(a.lo),
                    view.a.py(b.lo) - view.a.py(b.hi));
  });
}

void draw_views(cairo_t* cr, const Sheet& sheet, const Scene& scene, const std::function<void(const View&)>& draw) {
  for (const View& view : sheet.views) {
    cairo_save(cr);
    clip_to(cr, view.a);
    draw_fixture(cr, view, scene);
    draw(view);
    cairo_restore(cr);
    frame(cr, view, scene);
  }
}

Polygon silhouette(const Solid& solid, const Pose& pose, int u, int v) {
  std::vector<Vec2> pts;
  for (const Vec3& p : solid) {
    const Vec3 w = se3::place(p, pose);
    pts.push_back({coord(w, u), coord(w, v)});
  }
  return convex_hull(std::move(pts));
}

void draw_body(cairo_t* cr, const View& view, const Scene& scene, const Pose& pose, bool filled) {
  for (const Solid& s : scene.solids().body) {
    path_of(cr, view, silhouette(s, pose, view.u, view.v));
    if (filled) cairo_fill_preserve(cr);
    cairo_stroke(cr);
  }
}

void draw_trace(cairo_t* cr, const View& view, const std::vector<Pose>& path) {
  if (path.empty()) return;
  cairo_move_to(cr, view.a.px(path[0][view.u]), view.a.py(path[0][view.v]));
  for (const Pose& p : path) cairo_line_to(cr, view.a.px(p[view.u]), view.a.py(p[view.v]));
  cairo_stroke(cr);
}

void draw_point(cairo_t* cr, const View& view, const Pose& pose, double radius) {
  cairo_arc(cr, view.a.px(pose[view.u]), view.a.py(pose[view.v]), radius, 0, 2 * M_PI);
  cairo_fill(cr);
}

void frame(cairo_t* cr, const View& view, const Scene& scene) {
  viz::frame(cr, in_scene_units(view.a, scene), length_label(scene, axis_letter(view.u)), length_label(scene, axis_letter(view.v)));
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 12);
  text(cr, view.a.left, view.a.top - 7, view.label);
}

}  // namespace cmdp::viz
