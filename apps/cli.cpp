#include "cli.hpp"
#include "command_line.hpp"

#include <iostream>

#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/parameters.hpp"
#include "cmdp/scene.hpp"

namespace cmdp_app {

constexpr const char* kRobustHelp =
    "plan over a spread of worlds, KEY=LO,HI, repeatable, in place of the scene's robust block: "
    "shift_x, shift_y (the fixture), rotate (RAD, about the first goal's centre), friction, sigma";

constexpr const char* kLocalizeHelp =
    "find the fixture by touch as the plan runs, KEY=LO,HI over shift_x, shift_y, rotate (RAD), and step=S "
    "(the candidates' spacing; default: the widest range / 20), repeatable, in place of the scene's localize block "
    "(none: without it)";

constexpr const char* kPerturbHelp =
    "evaluate in a changed world, KEY=VALUE, repeatable: friction=F, shift=DX,DY (obstacles and goals), "
    "rotate=RAD (about the first goal's centre; SE2 only), body_scale=K, sigma=S (every axis) or one per axis "
    "(SE2: S,S,S; SE3: S,S,S,S,S,S), noise=MODEL (with nu=N, "
    "contact_sigma=S or bias=B as the model needs), substeps=N, step_budget=N (the trials' length)";

using cmdp::Method;

namespace {

// --method's text, checked against `allowed`.
Method method_from(const std::string& text, const std::vector<Method>& allowed) {
  const std::optional<Method> m = cmdp::parse_method(text);
  std::string names;
  for (Method a : allowed) {
    if (m && *m == a) return a;
    names += (names.empty() ? "" : ", ") + std::string(cmdp::to_string(a));
  }
  throw cmdp::InputError("cmdp", 0, "--method must be one of " + names + ", got '" + text + "'");
}

// --engine's help: the registry's engines by space, and the default.
std::string engine_help() {
  std::string text = "physics engine by name:";
  std::string space;
  for (const cmdp::EngineEntry& e : cmdp::engine_registry()) {
    if (e.space != space) text += std::string(space.empty() ? " " : "; ") + e.space + ":";
    text += std::string(e.space == space ? ", " : " ") + e.name;
    space = e.space;
  }
  return text + "; A+B mixes engines of one space, each simulating a share of every step (bullet+mujoco)" +
         " (default: the scene's engine, else box2d for SE2, bullet for SE3)";
}

// Scene, trials, seed, threads and quiet: what every run and experiment takes.
void add_common(CLI::App* cmd, RunArgs& r, ParameterFlags& flags, const std::vector<Method>& methods) {
  cmd->add_option("--scene", r.scene, "scene file or built-in name")->capture_default_str();
  cmd->add_option("--trials", r.trials, "evaluation trials")->capture_default_str();
  flags.add(cmd, methods, {"seed"});
  cmd->add_option("--threads", r.settings.threads, "worker threads (0: all cores)")->capture_default_str();
  cmd->add_flag("--quiet", r.quiet, "no progress bars");
}

// Every other planning flag of `methods`, from the registry.
void add_planning(CLI::App* cmd, ParameterFlags& flags, const std::vector<Method>& methods) {
  std::vector<std::string> names;
  for (const cmdp::Parameter& p : cmdp::parameters())
    if (p.name != "seed") names.push_back(p.name);
  flags.add(cmd, methods, names);
}

// The run-time settings given with the flags, resolved for the method.
void resolve_run(RunArgs& r, ParameterFlags& flags, const std::string& method, const std::vector<Method>& allowed) {
  flags.collect();
  r.method = method_from(method, allowed);
  r.plan = flags.resolve(r.method);
  r.flags = flags;
}


}  // namespace

Cli::Cli() : app("cmdp: near-optimal contact-leveraging manipulation policies under action uncertainty") {
  app.set_version_flag("--version", std::string("cmdp ") + CMDP_VERSION);
  app.require_subcommand(1);

  app.add_subcommand("scenes", "list the built-in scenes");

  auto* simulate = app.add_subcommand("simulate", "propagate one pose under a constant noisy command");
  simulate->add_option("--scene", sim.scene, "scene file or built-in name")->required();
  simulate->add_option("--pose", sim.pose, "start pose in the scene's units: SE2 X,Y,THETA; SE3 X,Y,Z,RX,RY,RZ (RX,RY,RZ a rotation vector, radians)")->required();
  simulate->add_option("--command", sim.command, "commanded twist in units of a unit command (physics.speed; rotation speed / scale rad/s): SE2 VX,VY,OMEGA; SE3 VX,VY,VZ,WX,WY,WZ (unit norm in the paper)")->required();
  simulate->add_option("--steps", sim.steps, "number of steps of length dt")->capture_default_str();
  simulate->add_option("--seed", sim.seed, "noise seed")->capture_default_str()->check(CLI::NonNegativeNumber);
  sigma_opt = simulate->add_option("--sigma", sim.sigma, "override the scene's noise sigma (all axes)");
  simulate->add_flag("--json", sim.json, "print one JSON object");
  simulate->add_option("--engine", sim.engine, engine_help());
  simulate->add_flag("--engine-only", sim.engine_only, "run every step through the physics engine (no analytic free-space path)");

  auto* run_cmd = app.add_subcommand("run", "plan (where the method plans) and evaluate in one process");
  add_common(run_cmd, run, run_flags, {Method::Full, Method::Composite, Method::Sarsa, Method::Waypoint});
  run_cmd->add_option("--method", run_method_name, cmdp::method_names())->capture_default_str();
  add_planning(run_cmd, run_flags, planning);
  run_cmd->add_option("-o,--output", run.output, "also write the plan file (full, composite)");
  run_cmd->add_flag("--json", run.json, "print one JSON object");
  run_cmd->add_option("--plot", run.plot, "write the value function and one executed path (.png or .svg)");
  run_cmd->add_option("--rollout-plot", run.rollout_plot, "write the scene with the body along one executed path");
  run_cmd->add_option("--plot-learning", run.learning_plot, "sarsa: write the learning curve (.png or .svg)");
  run_cmd->add_option("--engine", run.engine.name, engine_help());
  run_cmd->add_flag("--engine-only", run.engine_only, "every step through the physics engine (no analytic free-space path)");
  run_cmd->add_option("--perturb", run.perturb, kPerturbHelp)
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run_cmd->add_option("--robust", run.robust, kRobustHelp)->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run_cmd->add_option("--localize", run.localize, kLocalizeHelp)->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run_cmd->add_option("--waypoint-margin", run.waypoint_margin, "waypoint: clearance of the pre-insertion waypoint")
      ->capture_default_str();
  run_cmd->add_option("--waypoint-arrive", run.waypoint_arrive, "waypoint: distance at which it is reached")
      ->capture_default_str();
  run_cmd->add_option("--waypoint-retry", run.waypoint_retry,
                      "waypoint: back up and retry after this many steps without progress (0: never)")
      ->capture_default_str();

  auto* plan_cmd = app.add_subcommand("plan", "plan and write the plan file (resumable: Ctrl-C saves, --resume continues)");
  plan_cmd->add_option("--scene", plan_args.run.scene, "scene file or built-in name")->capture_default_str();
  plan_cmd->add_option("--method", plan_method_name, "full | composite")->capture_default_str();
  plan_flags.add(plan_cmd, mdps, {"seed"});
  plan_cmd->add_option("--threads", plan_args.run.settings.threads, "worker threads (0: all cores)")->capture_default_str();
  plan_cmd->add_flag("--quiet", plan_args.run.quiet, "no progress bars or summary");
  plan_cmd->add_option("--robust", plan_args.run.robust, kRobustHelp)
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  plan_cmd->add_option("--localize", plan_args.run.localize, kLocalizeHelp)
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  plan_cmd->add_flag("--json", plan_args.run.json, "print the plan report as JSON");
  plan_cmd->add_option("--engine", plan_args.run.engine.name, engine_help());
  plan_cmd->add_flag("--engine-only", plan_args.run.engine_only, "every step through the physics engine (no analytic free-space path)");
  add_planning(plan_cmd, plan_flags, mdps);
  plan_cmd->add_option("-o,--output", plan_args.run.output, "plan file to write (.h5)");
  plan_cmd->add_option("--resume", plan_args.resume, "continue the interrupted build in this plan file");

  auto* evaluate_cmd = app.add_subcommand("evaluate", "evaluate a plan file (the same JSON as cmdp run)");
  evaluate_cmd->add_option("plan", evaluate_args.file, "plan file")->required();
  evaluate_cmd->add_option("--trials", evaluate_args.trials, "evaluation trials")->capture_default_str();
  evaluate_seed = evaluate_cmd->add_option("--seed", evaluate_args.seed, "evaluation seed (default: the plan's)")
                            ->check(CLI::NonNegativeNumber);
  evaluate_cmd->add_option("--threads", evaluate_args.threads, "worker threads (0: all cores)")->capture_default_str();
  evaluate_cmd->add_flag("--json", evaluate_args.json, "print one JSON object");
  evaluate_cmd->add_flag("--quiet", evaluate_args.quiet, "no progress bars");
  evaluate_cmd->add_option("--engine", evaluate_args.engine, "run the trials in this physics engine (default: the plan's)");
  evaluate_cmd->add_option("--plot", evaluate_args.plot, "write the value function and one executed path (.png or .svg)");
  evaluate_cmd->add_option("--perturb", evaluate_args.perturb, kPerturbHelp)
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  evaluate_cmd->add_option("--localize", evaluate_args.localize,
                           "in place of the plan's localization: KEY=LO,HI and step=S as plan's --localize, or none")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);

  auto* info_cmd = app.add_subcommand("info", "what a plan file holds: counts, parameters, provenance, digest");
  info_cmd->add_option("plan", info_args.file, "plan file")->required();
  info_cmd->add_flag("--json", info_args.json, "print one JSON object");

  auto* resolve_cmd = app.add_subcommand("resolve", "solve a plan file's transitions for another goal (no simulation)");
  resolve_cmd->add_option("plan", resolve_args.file, "plan file")->required();
  resolve_cmd->add_option("--goal", resolve_args.goal, "a goal region of the scene by name, or X0,X1,Y0,Y1,T0,T1")->required();
  resolve_cmd->add_option("-o,--output", resolve_args.output, "plan file to write")->required();
  resolve_cmd->add_option("--threads", resolve_args.threads, "worker threads (0: all cores)")->capture_default_str();
  resolve_cmd->add_flag("--json", resolve_args.json, "print one JSON object");

  auto* plot_cmd = app.add_subcommand("plot", "pictures of a plan file: value, rollout, options, animation");
  plot_seed = add_plot_options(plot_cmd, plot_args);
  plot_cmd->add_option("--perturb", plot_args.perturb,
                       std::string("rollout, animation, value: the path in a changed world (as evaluate's) -- ") +
                           kPerturbHelp);
  auto* plot_sweep_cmd = app.add_subcommand("plot-sweep", "the paper's Fig. 5 from the CSV of cmdp sweep");
  add_plot_sweep_options(plot_sweep_cmd, plot_sweep_args);
  auto* plot_curves_cmd = app.add_subcommand("plot-curves", "success curves with 95% intervals from a CSV (cmdp robustness's, or your own)");
  add_plot_curves_options(plot_curves_cmd, plot_curves_args);
  auto* view_cmd = app.add_subcommand("view", "plans in 3D in the browser: one HTML page that opens from disk");
  view_seed = add_view_options(view_cmd, view_args);
  view_cmd->add_option("--perturb", view_args.perturb, std::string("the rollouts in a changed world (as evaluate's) -- ") + kPerturbHelp)
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);

  table.base.run.quiet = true;
  auto* table_cmd = app.add_subcommand("table", "the paper's Table I: waypoint, full MDP and composite MDP");
  add_common(table_cmd, table.base.run, table.base.flags, planning);
  table_cmd->add_option("-o,--out", table.out, "prefix of the .md, .json and .csv files (default: table_SCENE)");
  table_cmd->add_flag("--skip-engine-only", table.skip_engine_only, "leave out the full MDP run without the free-space path");
  table_cmd->add_flag("--skip-sarsa", table.skip_sarsa, "leave out SARSA");
  table_cmd->add_option("--full-samples", table.full_samples,
                        "the full MDP rows' states (default: the paper's 25000), e.g. to match the composite plan's time")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}));
  table_cmd->add_option("--plots", table.plots, "directory for each method's value and rollout pictures");

  sweep.base.run.quiet = true;
  auto* sweep_cmd = app.add_subcommand("sweep", "the paper's Fig. 5 data: composite over samples x depth, and full");
  add_common(sweep_cmd, sweep.base.run, sweep.base.flags, mdps);
  sweep_cmd->add_option("--samples", sweep.samples, "sample counts")->capture_default_str();
  sweep_cmd->add_option("--depths", sweep.depths, "composite depths n (sigmas)")->capture_default_str();
  sweep_cmd->add_option("-o,--out", sweep.out, "CSV file (default: sweep_SCENE.csv)");
  sweep_cmd->add_flag("--no-full", sweep.no_full, "composite runs only");
  sweep_cmd->add_option("--plots", sweep.plots, "directory for the Fig. 5 picture (sweep_SCENE.png)");

  scaling.base.run.quiet = true;
  auto* scaling_cmd = app.add_subcommand("scaling", "plan cost against free-space volume, full vs composite");
  add_common(scaling_cmd, scaling.base.run, scaling.base.flags, mdps);
  scaling_cmd->add_option("--factors", scaling.factors, "free-space factors")->capture_default_str();
  scaling_cmd->add_option("--full-samples", scaling.full_samples, "full MDP samples at factor 1")->capture_default_str();
  scaling_cmd->add_option("--composite-samples", scaling.composite_samples, "composite samples")->capture_default_str();
  scaling_cmd->add_option("-o,--out", scaling.out, "CSV file (default: scaling_SCENE.csv)");

  corridor.base.run.scene = "narrow_corridor";
  corridor.base.run.quiet = true;
  auto* corridor_cmd = app.add_subcommand("corridor", "the narrow-corridor choice: which way the composite policy enters");
  add_common(corridor_cmd, corridor.base.run, corridor.base.flags, {Method::Composite});
  corridor.base.flags.add(corridor_cmd, {Method::Composite}, {"samples", "refine_rounds", "refine_trials", "refine_radius"});
  corridor_cmd->add_option("--sigma", corridor.sigma, "noise for the noisy runs (default: the scene's)");
  corridor_cmd->add_flag("--json", corridor.base.run.json, "also print the runs as JSON");
  corridor_cmd->add_option("--reference-starts", corridor.reference_starts,
                           "noise-free ground truth: beam-search shortest paths from this many starts per goal (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  corridor_cmd->add_option("--beam", corridor.beam, "poses kept per depth by that beam search")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));

  auto* tune_cmd = app.add_subcommand("tune-waypoint", "grid-search the waypoint controller's parameters");
  tune_cmd->add_option("--scene", tune.scene, "scene file or built-in name")->capture_default_str();
  tune_cmd->add_option("--trials", tune.trials, "trials per grid point")->capture_default_str();
  tune_cmd->add_option("--seed", tune.seed, "evaluation seed (use another than the one you report)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  tune_cmd->add_option("--threads", tune.threads, "worker threads (0: all cores)")->capture_default_str();

  auto* robust_cmd =
      app.add_subcommand("robustness", "plans and the waypoint controller along one or two perturbation axes (CSV, PNG)");
  robust_cmd->add_option("plans", robustness.files, "plan files (each its own curve)")->required();
  robust_cmd->add_option("--sweep", robustness.sweep,
                         "AXIS=V1,V2,... (once or twice; AXIS: friction, shift_x, shift_y, rotate, body_scale, sigma, "
                         "nu, contact_sigma, bias, substeps, step_budget)")
      ->required()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  robust_cmd->add_option("--perturb", robustness.perturb,
                         "KEY=VALUE held at every point, repeatable (evaluate's --perturb; not an axis's key)");
  robust_cmd->add_option("--trials", robustness.trials, "trials per point")->capture_default_str();
  robust_cmd->add_option("--seed", robustness.seed, "evaluation seed")->capture_default_str()->check(CLI::NonNegativeNumber);
  robust_cmd->add_option("--threads", robustness.threads, "worker threads (0: all cores)")->capture_default_str();
  robust_cmd->add_flag("--no-waypoint", robustness.no_waypoint, "leave out the waypoint controller");
  robust_cmd->add_option("--engine", robustness.engines,
                         "run the trials in this physics engine too, repeatable, each its own curve (default: the plan's own)");
  robust_cmd->add_option("-o,--output", robustness.out, "prefix of the .csv and .png (default robustness_SCENE_AXIS)");

}

void Cli::resolve() {
  if (app.got_subcommand("simulate")) sim.has_sigma = sigma_opt->count() > 0;
  if (app.got_subcommand("run"))
    resolve_run(run, run_flags, run_method_name, {Method::Full, Method::Composite, Method::Sarsa, Method::Waypoint});
  if (app.got_subcommand("plan")) resolve_run(plan_args.run, plan_flags, plan_method_name, mdps);
  if (app.got_subcommand("evaluate")) evaluate_args.has_seed = evaluate_seed->count() > 0;
  if (app.got_subcommand("plot")) plot_args.has_seed = plot_seed->count() > 0;
  if (app.got_subcommand("view")) view_args.has_seed = view_seed->count() > 0;
  for (ExperimentArgs* e : {&table.base, &sweep.base, &scaling.base, &corridor.base}) e->flags.collect();
}

int Cli::execute() {
  if (app.got_subcommand("scenes")) return cmd_scenes();
  if (app.got_subcommand("simulate")) return cmd_simulate(sim);
  if (app.got_subcommand("run")) {
    const cmdp::Scene scene = planning_scene(run);  // resolves run.plan with the scene's plan block
    const RunReport report = run_method(scene, run);
    if (run.json) std::cout << to_json(report).dump(2) << "\n";
    else print_summary(report);
    return 0;
  }
  if (app.got_subcommand("plan")) return cmd_plan(plan_args);
  if (app.got_subcommand("evaluate")) return cmd_evaluate(evaluate_args);
  if (app.got_subcommand("info")) return cmd_info(info_args);
  if (app.got_subcommand("resolve")) return cmd_resolve(resolve_args);
  if (app.got_subcommand("plot")) return cmd_plot(plot_args);
  if (app.got_subcommand("plot-sweep")) return cmd_plot_sweep(plot_sweep_args);
  if (app.got_subcommand("plot-curves")) return cmd_plot_curves(plot_curves_args);
  if (app.got_subcommand("view")) return cmd_view(view_args);
  if (app.got_subcommand("table")) return run_table(table);
  if (app.got_subcommand("sweep")) return run_sweep(sweep);
  if (app.got_subcommand("scaling")) return run_scaling(scaling);
  if (app.got_subcommand("corridor")) return run_corridor(corridor);
  if (app.got_subcommand("tune-waypoint")) return run_tune_waypoint(tune);
  if (app.got_subcommand("robustness")) return run_robustness(robustness);
  return 0;
}

int run_command_line(int argc, char** argv, int rank, int ranks) {
  const bool root = rank == 0;
  Cli cli;
  try {
    cli.app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (root) std::cerr << "cmdp: error: " << e.what() << "\n(run 'cmdp --help' for usage)\n";
    return 2;
  }
  try {
    if (ranks > 1 && !cli.app.got_subcommand("plan"))
      throw cmdp::InputError("cmdp", 0,
                             "under mpirun with " + std::to_string(ranks) +
                                 " ranks only 'cmdp plan' runs (it spreads its transition build over them); "
                                 "run the other commands as one process");
    cli.resolve();
    return cli.execute();
  } catch (const cmdp::InputError& e) {
    if (root) std::cerr << e.what() << "\n";  // every rank meets the same input, and fails alike
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cmdp" << (root ? "" : " (rank " + std::to_string(rank) + ")") << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace cmdp_app
