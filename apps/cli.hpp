#pragma once
// The command line: every command's flags (the planning ones from the parameter registry), parsed
// into that command's arguments; resolve() turns them into what the command runs (an InputError
// for a refused value), execute() runs it. main() and the CLI fuzz target share it.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "experiments/experiments.hpp"
#include "parameter_flags.hpp"
#include "plan_commands.hpp"
#include "plot_commands.hpp"
#include "run_method.hpp"
#include "scene_commands.hpp"

namespace cmdp_app {

class Cli {
 public:
  Cli();
  Cli(const Cli&) = delete;
  Cli& operator=(const Cli&) = delete;

  CLI::App app;
  void resolve();
  int execute();
  // The --perturb items of the parsed run or evaluate command (empty for other commands).
  const std::vector<std::string>& perturbation() const {
    return app.got_subcommand("evaluate") ? evaluate_args.perturb : run.perturb;
  }
  // The --robust items of the parsed run or plan command (empty for other commands).
  const std::vector<std::string>& robust_items() const {
    return app.got_subcommand("plan") ? plan_args.run.robust : run.robust;
  }
  // The --localize items of the parsed run, plan or evaluate command (empty for other commands).
  const std::vector<std::string>& localize_items() const {
    if (app.got_subcommand("evaluate")) return evaluate_args.localize;
    return app.got_subcommand("plan") ? plan_args.run.localize : run.localize;
  }

 private:
  const std::vector<cmdp::Method> planning = {cmdp::Method::Full, cmdp::Method::Composite, cmdp::Method::Sarsa};
  const std::vector<cmdp::Method> mdps = {cmdp::Method::Full, cmdp::Method::Composite};
  SimulateArgs sim;
  CLI::Option* sigma_opt = nullptr;
  RunArgs run;
  ParameterFlags run_flags;
  std::string run_method_name = "full";
  PlanArgs plan_args;
  ParameterFlags plan_flags;
  std::string plan_method_name = "full";
  EvaluateArgs evaluate_args;
  CLI::Option* evaluate_seed = nullptr;
  InfoArgs info_args;
  ResolveArgs resolve_args;
  PlotArgs plot_args;
  CLI::Option* plot_seed = nullptr;
  PlotSweepArgs plot_sweep_args;
  PlotCurvesArgs plot_curves_args;
  ViewArgs view_args;
  CLI::Option* view_seed = nullptr;
  TableArgs table;
  SweepArgs sweep;
  ScalingArgs scaling;
  CorridorArgs corridor;
  TuneArgs tune;
  RobustnessArgs robustness;
};

}  // namespace cmdp_app
