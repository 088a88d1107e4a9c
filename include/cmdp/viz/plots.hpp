#pragma once
// cmdp's pictures, drawn with Cairo to PNG or SVG by the file's extension (animations to GIF).
// Every picture has a title, labelled axes with units and a legend; value maps use viridis, which
// stays monotone in greyscale. Each throws InputError if the file cannot be written.
#include <cstdint>
#include <string>
#include <vector>

#include "cmdp/baselines/sarsa.hpp"
#include "cmdp/mdp/mdp.hpp"
#include "cmdp/method.hpp"
#include "cmdp/mdp/value_iteration.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

struct PlotOptions {
  int width = 900;
  int height = 700;
  std::string title;
};

// Where a picture put its plot box: pixels [left, right] x [top, bottom] show data [x0, x1] x [y0, y1]
// (y up). Returned by the plots drawn over the scene, e.g. to overlay them or to check them.
struct PlotFrame {
  double left = 0, top = 0, right = 0, bottom = 0;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  double px(double x) const { return left + (x - x0) / (x1 - x0) * (right - left); }
  double py(double y) const { return bottom - (y - y0) / (y1 - y0) * (bottom - top); }
};

enum class Projection { XY, XTheta };
Projection parse_projection(const std::string& name);  // "xy" | "xtheta"

// The paper's Fig. 6/7: sampled states coloured by value over the obstacles (x-y) or in x-theta,
// goal and start regions, and one executed path with the body drawn along it. `value`: per state
// (cmdp::state_values).
PlotFrame plot_value(const std::string& file, const Scene& scene, const Mdp& mdp, const std::vector<double>& value,
                const std::vector<Pose>& path, const PlotOptions& options, Projection projection = Projection::XY);

// The paper's Fig. 1 and Fig. 6 (right): the scene to scale, the body at intervals along one
// executed path (lighter early, darker late), goal and start regions.
PlotFrame plot_rollout(const std::string& file, const Scene& scene, const std::vector<Pose>& path,
                       const PlotOptions& options);

// Noisy flights of the feedback law from one start to one target: the cone of likely
// trajectories (Fig. 2).
struct OptionCone {
  Pose origin, target;
  std::vector<std::vector<Pose>> flights;
};
// The paper's Fig. 4 and Fig. 2: every feedback option as a segment from its surface point to its
// target, and a cone of feedback flights if given. A plan without options gets a picture
// that says so.
PlotFrame plot_options(const std::string& file, const Scene& scene, const Mdp& mdp, const OptionCone* cone,
                  const PlotOptions& options);

// One rollout as an animated GIF: a frame per step, the body and the trace so far.
void animate_rollout(const std::string& file, const Scene& scene, const std::vector<Pose>& path,
                     const PlotOptions& options, int frame_ms = 120);

// The paper's Fig. 5: mean steps against samples, one line per composite depth and one for the full
// MDP; each point labelled with its success rate.
struct SweepPoint {
  Method method = Method::Composite;  // composite or full
  double depth = 0.0;
  double samples = 0.0;
  double success_rate = 0.0;
  double mean_steps = 0.0;  // NaN when no trial succeeded
};
void plot_sweep(const std::string& file, const std::vector<SweepPoint>& points, const PlotOptions& options);

// SARSA's learning curve: the share of learning episodes that reached the goal per block of
// episodes, of all of them and of those that began in the start region.
void plot_learning(const std::string& file, const std::vector<LearningBlock>& curve, const PlotOptions& options);

// Success rate against a perturbation axis (cmdp robustness) or any other quantity (cmdp
// plot-curves): one line per series, each point with its 95% interval as a bar. With log_x the x
// axis is logarithmic, ticked at the points' own values (every x must then be positive).
struct SuccessCurve {
  std::string label;
  std::vector<double> x, rate, lo, hi;  // rates and interval bounds in [0, 1]
};
void plot_success_curves(const std::string& file, const std::vector<SuccessCurve>& curves, const std::string& xlabel,
                         const PlotOptions& options, bool log_x = false);

// Viridis colour map, t in [0, 1] -> r, g, b in [0, 1].
void viridis(double t, double& r, double& g, double& b);

}  // namespace cmdp
