#include <algorithm>

#include "cmdp/viz/plots.hpp"
#include "viz/canvas.hpp"
#include "viz/views3d.hpp"

namespace cmdp {
namespace {

// Options are drawn one in `every` (at most about 2000) so that the picture stays readable.
std::size_t option_stride(const Mdp& mdp) { return std::max<std::size_t>(1, mdp.option_target.size() / 2000); }

// fn(from, to) for every drawn option: its surface point and its target.
template <class Fn>
void each_option(const Mdp& mdp, Fn&& fn) {
  for_each_option(mdp, option_stride(mdp), [&](std::size_t s, std::uint32_t t) { fn(mdp.states[s], mdp.states[t]); });
}

const std::vector<viz::LegendEntry> kLegend = {{0.1, 0.45, 0.8, false, "option: surface"},
                                               {-1, 0, 0, false, "point -> target"},
                                               {0.9, 0.35, 0.0, false, "noisy feedback flights"},
                                               {-1, 0, 0, false, "to one target (cone)"},
                                               {0.0, 0.0, 0.0, true, "their start, target"},
                                               {0.85, 0.1, 0.1, false, "goal"},
                                               {0.1, 0.3, 0.9, true, "start"}};

void no_options_message(cairo_t* cr, const viz::Axes& a) {
  const double cx = (a.left + a.right) / 2, cy = (a.top + a.bottom) / 2;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_rectangle(cr, a.left + 10, cy - 30, a.right - a.left - 20, 62);
  cairo_fill(cr);
  cairo_set_font_size(cr, 18);
  cairo_set_source_rgb(cr, 0.7, 0.1, 0.1);
  viz::text(cr, cx, cy, "this plan has no feedback options", 0.5);
  cairo_set_font_size(cr, 12);
  viz::text(cr, cx, cy + 22, "(options belong to composite plans; a full MDP has primitive actions only)", 0.5);
}

// SE3: the same in the three views of viz/views3d.hpp; returns the front view's frame.
PlotFrame plot_options_views(const std::string& file, const Scene& scene, const Mdp& mdp, const OptionCone* cone,
                             const PlotOptions& opt) {
  viz::Canvas c(file, opt.width, opt.height);
  cairo_t* cr = c.cr();
  const viz::Sheet sheet = viz::sheet_views(scene, 70, 70, opt.width - 20.0, opt.height - 55.0);
  viz::draw_views(cr, sheet, scene, [&](const viz::View& view) {
    cairo_set_source_rgba(cr, 0.3, 0.3, 0.3, 0.35);
    for (const Pose& s : mdp.states) viz::draw_point(cr, view, s, 1.0);
    cairo_set_line_width(cr, 0.7);
    cairo_set_source_rgba(cr, 0.1, 0.45, 0.8, 0.3);
    each_option(mdp, [&](const Pose& from, const Pose& to) {
      cairo_move_to(cr, view.a.px(from[view.u]), view.a.py(from[view.v]));
      cairo_line_to(cr, view.a.px(to[view.u]), view.a.py(to[view.v]));
      cairo_stroke(cr);
    });
    viz::draw_regions(cr, view, scene);
    if (cone) {
      cairo_set_line_width(cr, 1.4);
      cairo_set_source_rgba(cr, 0.9, 0.35, 0.0, 0.75);
      for (const auto& f : cone->flights) viz::draw_trace(cr, view, f);
      cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
      const double dash[] = {4.0, 3.0};
      cairo_set_dash(cr, dash, 2, 0);
      viz::draw_body(cr, view, scene, cone->origin, false);
      viz::draw_body(cr, view, scene, cone->target, false);
      cairo_set_dash(cr, nullptr, 0, 0);
      viz::draw_point(cr, view, cone->origin, 4);
      cairo_set_source_rgb(cr, 0.85, 0.1, 0.1);
      viz::draw_point(cr, view, cone->target, 4);
    }
  });
  viz::title(c, opt.title);
  viz::legend(cr, sheet.legend_x, sheet.legend_y, kLegend);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 11);
  viz::text(cr, sheet.legend_x, sheet.legend_y + 125, std::to_string(mdp.option_target.size()) + " options");
  if (option_stride(mdp) > 1)
    viz::text(cr, sheet.legend_x, sheet.legend_y + 140, "(1 in " + std::to_string(option_stride(mdp)) + " drawn)");
  if (mdp.option_target.empty()) no_options_message(cr, sheet.views.front().a);
  c.finish();
  return sheet.views.front().a.frame();
}

}  // namespace

PlotFrame plot_options(const std::string& file, const Scene& scene, const Mdp& mdp, const OptionCone* cone,
                  const PlotOptions& opt) {
  if (scene.space->drawing() == StateSpace::Drawing::Views3d) return plot_options_views(file, scene, mdp, cone, opt);
  viz::Canvas c(file, opt.width, opt.height);
  cairo_t* cr = c.cr();
  const Region ext = viz::scene_extent(scene);
  const viz::Axes a = viz::equal_aspect(80, 50, opt.width - 170.0, opt.height - 60.0, ext.axis[se2::kX], ext.axis[se2::kY]);
  cairo_save(cr);
  viz::clip_to(cr, a);
  viz::draw_obstacles(cr, a, scene);
  // The cloud, faint, for reference.
  cairo_set_source_rgba(cr, 0.3, 0.3, 0.3, 0.35);
  for (const Pose& s : mdp.states) {
    cairo_arc(cr, a.px(s[se2::kX]), a.py(s[se2::kY]), 1.2, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  // Options: surface point -> target, one thin segment each.
  cairo_set_line_width(cr, 0.7);
  cairo_set_source_rgba(cr, 0.1, 0.45, 0.8, 0.3);
  each_option(mdp, [&](const Pose& from, const Pose& to) {
    cairo_move_to(cr, a.px(from[se2::kX]), a.py(from[se2::kY]));
    cairo_line_to(cr, a.px(to[se2::kX]), a.py(to[se2::kY]));
    cairo_stroke(cr);
  });
  viz::draw_regions(cr, a, scene);
  if (cone) {
    cairo_set_line_width(cr, 1.6);
    cairo_set_source_rgba(cr, 0.9, 0.35, 0.0, 0.75);
    for (const auto& f : cone->flights) viz::draw_trace(cr, a, f);
    cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    cairo_set_line_width(cr, 1.5);
    const double dash[] = {4.0, 3.0};
    cairo_set_dash(cr, dash, 2, 0);
    viz::draw_body(cr, a, scene, cone->origin, false);
    viz::draw_body(cr, a, scene, cone->target, false);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_arc(cr, a.px(cone->origin[se2::kX]), a.py(cone->origin[se2::kY]), 4, 0, 2 * M_PI);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.85, 0.1, 0.1);
    cairo_arc(cr, a.px(cone->target[se2::kX]), a.py(cone->target[se2::kY]), 4, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  cairo_restore(cr);
  viz::frame(cr, viz::in_scene_units(a, scene), viz::length_label(scene, "x"), viz::length_label(scene, "y"));
  viz::title(c, opt.title);
  viz::legend(cr, a.right + 20, a.top + 20, kLegend);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 11);
  viz::text(cr, a.right + 20, a.top + 145, std::to_string(mdp.option_target.size()) + " options");
  if (option_stride(mdp) > 1)
    viz::text(cr, a.right + 20, a.top + 160, "(1 in " + std::to_string(option_stride(mdp)) + " drawn)");
  if (mdp.option_target.empty()) no_options_message(cr, a);
  c.finish();
  return a.frame();
}

}  // namespace cmdp
