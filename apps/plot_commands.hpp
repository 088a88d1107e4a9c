#pragma once
// Pictures from files: `cmdp plot PLAN.h5`, `cmdp plot-sweep SWEEP.csv`, `cmdp plot-curves
// CURVES.csv` and the 3D page of
// `cmdp view PLAN.h5 [PLAN2.h5 ...]`.

#include <cstdint>
#include <string>
#include <vector>

#include "cmdp/viz/plots.hpp"

// CLI11 is parsed only where flags are declared (its header costs seconds per file).
namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace cmdp_app {

struct PlotArgs {
  std::string file, output;
  std::string kind = "value";        // value | rollout | options | animation
  std::string projection = "xy";     // value: xy | xtheta
  std::uint64_t seed = 0;
  bool has_seed = false;             // default: the plan's seed (the executed path is its evaluation trial)
  int trial = 0;                     // which evaluation trial is drawn
  int width = 900, height = 700;
  int flights = 40;                  // options: noisy flights in the cone
  std::vector<std::string> perturb;  // the path runs in this changed world (evaluate's --perturb)
  std::string engine;                // the path runs in this engine (default: the plan's)
};
int cmd_plot(const PlotArgs& args);
// cmdp plot's flags; returns the --seed option (to tell whether it was given).
CLI::Option* add_plot_options(CLI::App* cmd, PlotArgs& args);

struct PlotSweepArgs {
  std::string file, output;
  int width = 900, height = 650;
};
// Reads the CSV `cmdp sweep` writes; InputError with the line on anything else.
std::vector<cmdp::SweepPoint> read_sweep_csv(const std::string& path);
int cmd_plot_sweep(const PlotSweepArgs& args);
void add_plot_sweep_options(CLI::App* cmd, PlotSweepArgs& args);

struct PlotCurvesArgs {
  std::string file, output;
  std::string x;              // the column across (default: the CSV's second)
  // One curve per combination of these columns' values; columns the CSV lacks are left out (none:
  // one curve). The default fits cmdp robustness's CSV with and without --engine.
  std::vector<std::string> series = {"controller", "engine"};
  std::string xlabel, title;  // default: the column's name; "success against X"
  bool log_x = false;
  int width = 900, height = 600;
};
// Reads success curves from a CSV with a header: the x column, success_rate, ci_lo, ci_hi and,
// when present, the series columns (cmdp robustness writes these; so does bench/suite.py's
// clearance curve). InputError with the line on anything else.
std::vector<cmdp::SuccessCurve> read_curves_csv(const std::string& path, PlotCurvesArgs& args);
int cmd_plot_curves(PlotCurvesArgs args);
void add_plot_curves_options(CLI::App* cmd, PlotCurvesArgs& args);

struct ViewArgs {
  std::vector<std::string> files;
  std::string output;
  int trials = 20;
  std::uint64_t seed = 0;
  bool has_seed = false;  // default: each plan's own seed
  int threads = 0;
  std::vector<std::string> perturb;
  std::string engine;
  std::string rollouts = "all";  // all | failures | successes
  std::size_t max_options = 20000;
  bool quiet = false;
};
int cmd_view(const ViewArgs& args);
// cmdp view's flags but --perturb; returns the --seed option (to tell whether it was given).
CLI::Option* add_view_options(CLI::App* cmd, ViewArgs& args);

}  // namespace cmdp_app
