#include <algorithm>
#include <cmath>

#include "cmdp/error.hpp"
#include "cmdp/viz/plots.hpp"
#include "viz/canvas.hpp"

namespace cmdp {

void plot_success_curves(const std::string& file, const std::vector<SuccessCurve>& curves, const std::string& xlabel,
                         const PlotOptions& opt, bool log_x) {
  // On a log axis the plot is drawn in log10 x, ticked at the data's own values.
  const auto at = [log_x](double x) { return log_x ? std::log10(x) : x; };
  double x0 = 1e300, x1 = -1e300;
  std::vector<viz::Tick> ticks;
  for (const auto& c : curves)
    for (double x : c.x) {
      if (log_x && !(x > 0)) throw InputError(file, 0, "a logarithmic x axis needs positive x, got " + viz::number(x));
      x0 = std::min(x0, at(x));
      x1 = std::max(x1, at(x));
      if (log_x && std::none_of(ticks.begin(), ticks.end(), [&](const viz::Tick& t) { return t.at == at(x); }))
        ticks.push_back({at(x), viz::number(x)});
    }
  if (x0 > x1) throw InputError(file, 0, "no results to plot");
  if (x1 - x0 < 1e-12) {
    x0 -= 0.5;
    x1 += 0.5;
  }
  const double pad = 0.04 * (x1 - x0);
  viz::Canvas c(file, opt.width, opt.height);
  cairo_t* cr = c.cr();
  const viz::Axes a{80, 50, opt.width - 250.0, opt.height - 70.0, x0 - pad, x1 + pad, 0.0, 105.0};
  std::vector<viz::LegendEntry> entries;
  const int n = static_cast<int>(curves.size());
  for (int k = 0; k < n; ++k) {
    const SuccessCurve& s = curves[k];
    double r, g, b;
    viridis(n > 1 ? 0.85 * k / (n - 1) : 0.0, r, g, b);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_set_line_width(cr, 2.2);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (i == 0) cairo_move_to(cr, a.px(at(s.x[i])), a.py(100 * s.rate[i]));
      else cairo_line_to(cr, a.px(at(s.x[i])), a.py(100 * s.rate[i]));
    }
    cairo_stroke(cr);
    cairo_set_line_width(cr, 1.2);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double x = a.px(at(s.x[i]));
      cairo_move_to(cr, x, a.py(100 * s.lo[i]));
      cairo_line_to(cr, x, a.py(100 * s.hi[i]));
      cairo_stroke(cr);
      cairo_arc(cr, x, a.py(100 * s.rate[i]), 3.5, 0, 2 * M_PI);
      cairo_fill(cr);
    }
    entries.push_back({r, g, b, false, s.label});
  }
  viz::frame(cr, a, log_x ? xlabel + " (log scale)" : xlabel, "success (%), bars: 95% interval", 0, 20,
             log_x ? &ticks : nullptr);
  viz::title(c, opt.title.empty() ? "success against " + xlabel : opt.title);
  viz::legend(cr, a.right + 20, a.top + 20, entries);
  c.finish();
}

}  // namespace cmdp
