#include <algorithm>

#include "cmdp/error.hpp"
#include "cmdp/viz/plots.hpp"
#include "viz/canvas.hpp"

namespace cmdp {

void plot_learning(const std::string& file, const std::vector<LearningBlock>& curve, const PlotOptions& opt) {
  if (curve.empty()) throw InputError(file, 0, "no learning curve to plot");
  viz::Canvas c(file, opt.width, opt.height);
  cairo_t* cr = c.cr();
  double episodes = 0;
  for (const auto& b : curve) episodes += static_cast<double>(b.episodes);
  const viz::Axes a{80, 50, opt.width - 230.0, opt.height - 70.0, 0.0, std::max(1.0, episodes), 0.0, 100.0};
  // One line per kind of episode, a point per block at its last episode; blocks without such
  // episodes (no exploring starts) are left out.
  struct Line {
    double r, g, b;
    bool dashed;
    std::string label;
    bool start_only;
  };
  const Line lines[] = {{0.15, 0.15, 0.15, true, "all learning episodes", false},
                        {0.85, 0.25, 0.2, false, "episodes from the start region", true}};
  std::vector<viz::LegendEntry> entries;
  for (const Line& l : lines) {
    cairo_set_source_rgb(cr, l.r, l.g, l.b);
    cairo_set_line_width(cr, 2.2);
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, l.dashed ? 2 : 0, 0);
    double at = 0;
    bool drawing = false;
    for (const auto& b : curve) {
      at += static_cast<double>(b.episodes);
      const double n = static_cast<double>(l.start_only ? b.start_episodes : b.episodes);
      const double k = static_cast<double>(l.start_only ? b.start_successes : b.successes);
      if (n <= 0) continue;
      const double x = a.px(at), y = a.py(100.0 * k / n);
      if (drawing) cairo_line_to(cr, x, y);
      else cairo_move_to(cr, x, y);
      drawing = true;
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    entries.push_back({l.r, l.g, l.b, l.dashed, l.label});
  }
  viz::frame(cr, a, "learning episodes", "episodes that reached the goal, per block (%)");
  viz::title(c, opt.title.empty() ? "SARSA learning curve" : opt.title);
  viz::legend(cr, a.right + 20, a.top + 20, entries);
  c.finish();
}

}  // namespace cmdp
