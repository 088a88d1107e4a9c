#include <algorithm>
#include <cmath>
#include <map>

#include "cmdp/error.hpp"
#include "cmdp/viz/plots.hpp"
#include "viz/canvas.hpp"

namespace cmdp {

void plot_sweep(const std::string& file, const std::vector<SweepPoint>& points, const PlotOptions& opt) {
  if (points.empty()) throw InputError(file, 0, "no sweep results to plot");
  viz::Canvas c(file, opt.width, opt.height);
  cairo_t* cr = c.cr();
  // Lines: one per composite depth, one for the full MDP; samples on a log axis.
  std::map<std::pair<int, double>, std::vector<SweepPoint>> lines;  // (0 composite / 1 full, depth)
  double smin = 1e300, smax = 0, ymax = 0;
  for (const auto& p : points) {
    const bool full = p.method == Method::Full;
    lines[{full ? 1 : 0, full ? 0.0 : p.depth}].push_back(p);
    smin = std::min(smin, p.samples);
    smax = std::max(smax, p.samples);
    if (std::isfinite(p.mean_steps)) ymax = std::max(ymax, p.mean_steps);
  }
  if (ymax <= 0) ymax = 1;
  const double lx0 = std::log10(smin) - 0.08, lx1 = std::log10(std::max(smax, smin * 1.01)) + 0.08;
  const viz::Axes a{80, 50, opt.width - 190.0, opt.height - 70.0, lx0, lx1, 0.0, ymax * 1.15};
  std::vector<viz::Tick> ticks;
  for (const auto& p : points) {
    const double at = std::log10(p.samples);
    if (std::none_of(ticks.begin(), ticks.end(), [&](const viz::Tick& t) { return std::abs(t.at - at) < 1e-9; }))
      ticks.push_back({at, std::to_string(static_cast<long long>(std::llround(p.samples)))});
  }
  std::vector<viz::LegendEntry> entries;
  int k = 0;
  const int n = static_cast<int>(lines.size());
  for (auto& [key, pts] : lines) {
    std::sort(pts.begin(), pts.end(), [](const SweepPoint& p, const SweepPoint& q) { return p.samples < q.samples; });
    double r, g, b;
    if (key.first == 1) {
      r = g = b = 0.15;
    } else {
      viridis(n > 1 ? 0.85 * k / std::max(1, n - 2) : 0.0, r, g, b);
    }
    const bool dashed = key.first == 1;
    cairo_set_source_rgb(cr, r, g, b);
    cairo_set_line_width(cr, 2.2);
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, dashed ? 2 : 0, 0);
    bool drawing = false;
    for (const auto& p : pts) {
      if (!std::isfinite(p.mean_steps)) {
        drawing = false;
        continue;
      }
      const double x = a.px(std::log10(p.samples)), y = a.py(p.mean_steps);
      if (drawing) cairo_line_to(cr, x, y);
      else cairo_move_to(cr, x, y);
      drawing = true;
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    for (const auto& p : pts) {
      if (!std::isfinite(p.mean_steps)) continue;
      const double x = a.px(std::log10(p.samples)), y = a.py(p.mean_steps);
      cairo_set_source_rgb(cr, r, g, b);
      cairo_arc(cr, x, y, 4.5, 0, 2 * M_PI);
      if (p.success_rate >= 0.95) cairo_fill(cr);  // hollow: below 95% success
      else {
        cairo_set_line_width(cr, 1.5);
        cairo_stroke(cr);
      }
      cairo_set_font_size(cr, 9);
      cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
      viz::text(cr, x + 6, y - 6, viz::number(std::round(100 * p.success_rate)) + "%");
    }
    entries.push_back({r, g, b, dashed, key.first == 1 ? "full MDP" : "composite " + viz::number(key.second) + " sigma"});
    if (key.first == 0) ++k;
  }
  viz::frame(cr, a, "samples (states, log scale)", "mean steps to the goal (successful trials)", 0, 0, &ticks);
  viz::title(c, opt.title.empty() ? "solution length against samples (the paper's Fig. 5)" : opt.title);
  viz::legend(cr, a.right + 20, a.top + 20, entries);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_font_size(cr, 10);
  const double ly = a.top + 30 + 16.0 * static_cast<double>(entries.size());
  viz::text(cr, a.right + 20, ly, "labels: success rate");
  viz::text(cr, a.right + 20, ly + 14, "hollow: below 95% success");
  c.finish();
}

}  // namespace cmdp
