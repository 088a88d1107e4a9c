#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "cmdp/viz/plots.hpp"
#include "cmdp/error.hpp"
#include "viz/canvas.hpp"
#include "viz/views3d.hpp"

namespace cmdp {

void viridis(double t, double& r, double& g, double& b) {
  // Nine samples of matplotlib's viridis, linearly interpolated (monotone in lightness).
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

Projection parse_projection(const std::string& name) {
  if (name == "xy") return Projection::XY;
  if (name == "xtheta") return Projection::XTheta;
  throw std::invalid_argument("projection must be xy or xtheta, got '" + name + "'");
}

namespace {
// States drawn low values first, so that the high ones stay visible.
std::vector<std::size_t> by_value(const Mdp& mdp, const std::vector<double>& value, double& vmax) {
  const auto value_of = [&](std::size_t s) { return mdp.is_goal(s) ? 1.0 : value[s]; };
  vmax = 0.0;
  for (std::size_t s = 0; s < mdp.num_states(); ++s) vmax = std::max(vmax, value_of(s));
  if (vmax <= 0) vmax = 1.0;
  std::vector<std::size_t> order(mdp.num_states());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) { return value_of(p) < value_of(q); });
  return order;
}

double dot_radius(const Mdp& mdp) { return std::clamp(60.0 / std::sqrt(static_cast<double>(mdp.num_states()) + 1.0), 1.2, 3.0); }

// SE3: the states' pivot positions in the three views of viz/views3d.hpp.
PlotFrame plot_value_views(const std::string& file, const Scene& scene, const Mdp& mdp, const std::vector<double>& value,
                           const std::vector<Pose>& path, const PlotOptions& opt) {
  viz::Canvas c(file, opt.width, opt.height);
  cairo_t* cr = c.cr();
  const viz::Sheet sheet = viz::sheet_views(scene, 70, 70, opt.width - 20.0, opt.height - 55.0);
  double vmax = 1.0;
  const std::vector<std::size_t> order = by_value(mdp, value, vmax);
  const double radius = 0.8 * dot_radius(mdp);
  viz::draw_views(cr, sheet, scene, [&](const viz::View& view) {
    for (std::size_t s : order) {
      double r, g, b;
      viridis((mdp.is_goal(s) ? 1.0 : value[s]) / vmax, r, g, b);
      cairo_set_source_rgb(cr, r, g, b);
      viz::draw_point(cr, view, mdp.states[s], radius);
    }
    viz::draw_regions(cr, view, scene);
    if (!path.empty()) {
      cairo_set_source_rgba(cr, 0.9, 0.2, 0.6, 0.55);
      cairo_set_line_width(cr, 1.0);
      viz::draw_body(cr, view, scene, path.back(), false);
      cairo_set_source_rgb(cr, 0.9, 0.2, 0.6);
      cairo_set_line_width(cr, 2.0);
      viz::draw_trace(cr, view, path);
    }
  });
  viz::title(c, opt.title);
  const double bx = sheet.legend_x + 10, top = sheet.legend_y + 10;
  viz::colour_bar(cr, bx, top, top + 150, vmax, "value");
  viz::legend(cr, bx + 90, top + 10,
              {{0.85, 0.1, 0.1, false, "goal"}, {0.1, 0.3, 0.9, true, "start"}, {0.9, 0.2, 0.6, false, "path"}});
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_font_size(cr, 10);
  viz::text(cr, bx, top + 180, "dots: sampled states (pivot position), low values first");
  viz::text(cr, bx, top + 194, "grey: the fixture; outline: the body at the path's end");
  c.finish();
  return sheet.views.front().a.frame();
}
}  // namespace

PlotFrame plot_value(const std::string& file, const Scene& scene, const Mdp& mdp, const std::vector<double>& value,
                const std::vector<Pose>& path, const PlotOptions& opt, Projection projection) {
  if (scene.space->drawing() == StateSpace::Drawing::Views3d) {
    if (projection != Projection::XY)
      throw InputError(file, 0, "the x-theta projection is for SE2 scenes; an SE3 plan's values are drawn in three views");
    return plot_value_views(file, scene, mdp, value, path, opt);
  }
  viz::Canvas c(file, opt.width, opt.height);
  cairo_t* cr = c.cr();
  const bool xy = projection == Projection::XY;
  const Region ext = viz::scene_extent(scene);
  const double left = 80, right = opt.width - 120.0, top = 50, bottom = opt.height - 60.0;
  viz::Axes a;
  if (xy) {
    a = viz::equal_aspect(left, top, right, bottom, ext.axis[se2::kX], ext.axis[se2::kY]);
  } else {
    a = {left, top, right, bottom, ext.axis[se2::kX].lo, ext.axis[se2::kX].hi, scene.workspace.axis[se2::kTheta].lo,
         scene.workspace.axis[se2::kTheta].hi};
  }
  // The second coordinate of a pose in this projection.
  const auto second = [&](const Pose& p) { return xy ? p[se2::kY] : p[se2::kTheta]; };

  cairo_save(cr);
  viz::clip_to(cr, a);
  if (xy) viz::draw_obstacles(cr, a, scene);
  const auto value_of = [&](std::size_t s) { return mdp.is_goal(s) ? 1.0 : value[s]; };
  double vmax = 1.0;
  const std::vector<std::size_t> order = by_value(mdp, value, vmax);
  const double radius = dot_radius(mdp);
  for (std::size_t s : order) {
    double r, g, b;
    viridis(value_of(s) / vmax, r, g, b);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_arc(cr, a.px(mdp.states[s][se2::kX]), a.py(second(mdp.states[s])), radius, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  // Goal and start regions, as boxes in this projection.
  Scene projected = scene;
  if (!xy) {
    for (auto& g : projected.goals) g.axis[se2::kY] = g.axis[se2::kTheta];
    projected.start.axis[se2::kY] = projected.start.axis[se2::kTheta];
  }
  viz::draw_regions(cr, a, projected);
  if (!path.empty()) {
    if (xy) {
      cairo_set_source_rgba(cr, 0.9, 0.2, 0.6, 0.55);
      cairo_set_line_width(cr, 1.0);
      const std::size_t every = std::max<std::size_t>(1, path.size() / 8);
      for (std::size_t i = 0; i < path.size(); i += every) viz::draw_body(cr, a, scene, path[i], false);
      viz::draw_body(cr, a, scene, path.back(), false);
    }
    cairo_set_source_rgb(cr, 0.9, 0.2, 0.6);
    cairo_set_line_width(cr, 2.5);
    std::vector<Pose> trace = path;
    if (!xy)
      for (auto& p : trace) p[se2::kY] = p[se2::kTheta];
    viz::draw_trace(cr, a, trace);
  }
  cairo_restore(cr);

  viz::frame(cr, viz::in_scene_units(a, scene, xy), viz::length_label(scene, "x"), xy ? viz::length_label(scene, "y") : "theta (rad)");
  viz::title(c, opt.title);
  const double bx = a.right + 30;
  viz::colour_bar(cr, bx, a.top + 10, std::min(a.bottom, a.top + 260), vmax, "value");
  viz::legend(cr, bx - 5, std::min(a.bottom, a.top + 260) + 30,
              {{0.85, 0.1, 0.1, false, "goal"}, {0.1, 0.3, 0.9, true, "start"}, {0.9, 0.2, 0.6, false, "path"}});
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_font_size(cr, 10);
  viz::text(cr, a.left, a.bottom + 52,
            xy ? "dots: sampled states (pivot position); grey: obstacles; outlines: the body along the path"
               : "dots: sampled states (pivot x and body angle)");
  c.finish();
  return a.frame();
}

}  // namespace cmdp
