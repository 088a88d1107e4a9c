#pragma once
// The paper's experiments, each a sequence of runs (run_method) on one scene whose reports it
// tabulates: Table I, the Fig. 5 sweep, the free-space scaling, the narrow-corridor choice, and the
// waypoint controller's tuning grid; and robustness against a changed world.
#include <string>
#include <vector>

#include "../parameter_flags.hpp"
#include "../run_method.hpp"

namespace cmdp_app {

// What every experiment takes from the command line: the scene, trials, seed, threads, and the
// planning flags given (resolved per method for each run).
struct ExperimentArgs {
  RunArgs run;
  ParameterFlags flags;
  // A run of `method`: the method's defaults, the flags given that shape it, these run settings.
  RunArgs for_method(cmdp::Method method, const cmdp::Scene& scene) const;
};

struct TableArgs {
  ExperimentArgs base;
  std::string out;    // prefix of the .md, .json and .csv files
  std::string plots;  // directory for each method's value and rollout pictures
  bool skip_engine_only = false;
  bool skip_sarsa = false;
  std::size_t full_samples = 0;  // the full MDP rows' states (0: the paper's 25000)
};
int run_table(const TableArgs& args);

struct SweepArgs {
  ExperimentArgs base;
  std::string samples = "1000,2000,5000,10000,25000";
  std::string depths = "1,2,3,4";
  std::string out;
  std::string plots;  // directory for the Fig. 5 picture
  bool no_full = false;
};
int run_sweep(const SweepArgs& args);

struct ScalingArgs {
  ExperimentArgs base;
  std::string factors = "1,2,4";
  std::size_t full_samples = 25000, composite_samples = 5000;
  std::string out;
};
int run_scaling(const ScalingArgs& args);

struct CorridorArgs {
  ExperimentArgs base;
  double sigma = -1.0;        // < 0: the scene's
  int reference_starts = 20;  // noise-free beam searches per goal region (0: none)
  std::size_t beam = 1000;
};
int run_corridor(const CorridorArgs& args);

struct TuneArgs {
  std::string scene = "peg_in_hole";
  int trials = 500;
  unsigned long long seed = 1;
  int threads = 0;
};
int run_tune_waypoint(const TuneArgs& args);

// Plans (and the waypoint controller) evaluated along one or two perturbation axes.
struct RobustnessArgs {
  std::vector<std::string> files;  // plan files, each a line per value of the second axis
  std::vector<std::string> sweep;  // AXIS=V1,V2,...: one or two axes
  std::vector<std::string> perturb;  // KEY=VALUE held at every point (evaluate's --perturb)
  int trials = 300;
  unsigned long long seed = 0;
  int threads = 0;
  bool no_waypoint = false;
  std::vector<std::string> engines;  // run every point in each of these engines (empty: the plan's)
  std::string out;  // prefix of the .csv and .png
};
int run_robustness(const RobustnessArgs& args);

}  // namespace cmdp_app
