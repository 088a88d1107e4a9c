// cmdp: the command-line tool. It only wires the library together; see docs/ for the concepts.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cmdp/baselines/waypoint.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/eval/noise_free_search.hpp"
#include "cmdp/mdp/actions.hpp"
#include "cmdp/engine/sim_pool.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/policy/mdp_policy.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/engines/box2d.hpp"
#include "cmdp/viz/plots.hpp"

#include "plan_commands.hpp"
#include "plot_commands.hpp"
#include "run_method.hpp"

using json = nlohmann::ordered_json;
using cmdp_app::print_summary;
using cmdp_app::run_method;
using cmdp_app::RunArgs;

namespace {

// "A,B,C" -> three finite numbers, or an InputError naming the option.
std::vector<double> parse_triple(const std::string& text, const std::string& option, const std::string& form) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw cmdp::InputError("cmdp", 0, option + " expects " + form + ", got '" + text + "' ('" + item + "' is not a finite number)");
    out.push_back(v);
  }
  if (out.size() != 3 || (!text.empty() && text.back() == ','))
    throw cmdp::InputError("cmdp", 0, option + " expects " + form + " (three numbers), got '" + text + "'");
  return out;
}

int cmd_scenes() {
  for (const auto& b : cmdp::builtin_scenes()) {
    const cmdp::Scene s = cmdp::parse_scene(b.text, b.file);
    std::printf("%-16s %s (%zu goal region%s; %s)\n", b.name, s.description.c_str(), s.goals.size(),
                s.goals.size() == 1 ? "" : "s", b.file);
  }
  return 0;
}

struct SimulateArgs {
  std::string scene, pose, command;
  int steps = 10;
  unsigned long long seed = 0;
  double sigma = 0.0;
  bool has_sigma = false;
  bool json = false, engine_only = false;
};

int cmd_simulate(const SimulateArgs& a) {
  cmdp::Scene scene = cmdp::load_scene(a.scene);
  const auto p = parse_triple(a.pose, "--pose", "X,Y,THETA");
  const auto c = parse_triple(a.command, "--command", "VX,VY,OMEGA");
  if (a.steps < 0) throw cmdp::InputError("cmdp", 0, "--steps must not be negative");
  if (a.has_sigma) {
    if (!(a.sigma >= 0) || !std::isfinite(a.sigma)) throw cmdp::InputError("cmdp", 0, "--sigma must be a finite number >= 0");
    scene.noise.sigma.assign(scene.noise.sigma.size(), a.sigma);
  }
  const auto noise = cmdp::make_noise_model(scene);
  cmdp::Box2DDef def;
  def.analytic_free_space = !a.engine_only;
  const auto engine = cmdp::make_box2d_engine(scene, def);
  const auto simulator = engine->make_simulator();
  cmdp::Simulator& sim = *simulator;
  cmdp::Pose pose{p[0], p[1], p[2]};
  const cmdp::Twist command{c[0], c[1], c[2]};

  json steps = json::array();
  auto record = [&](int k, bool engine) {
    json row;
    row["step"] = k;
    for (int i = 0; i < scene.space->dim(); ++i) row[scene.space->axis_name(i)] = pose[i];
    row["valid"] = sim.is_valid(pose);
    row["in_contact"] = sim.in_contact(pose);
    row["clearance"] = sim.clearance(pose);
    row["engine"] = engine;
    row["goal"] = scene.goal_index(pose) >= 0 ? json(scene.goals[scene.goal_index(pose)].name) : json(nullptr);
    steps.push_back(row);
  };
  record(0, false);
  for (int k = 1; k <= a.steps; ++k) {
    cmdp::CounterRng rng(a.seed, cmdp::Stream::Simulate, static_cast<std::uint64_t>(k));
    const cmdp::Twist w = noise->sample(pose, command, rng);
    const auto before = sim.stats().engine_calls;
    pose = sim.propagate(pose, command, w, scene.physics.dt);
    record(k, sim.stats().engine_calls > before);
  }

  if (a.json) {
    json out;
    out["scene"] = scene.name;
    out["seed"] = a.seed;
    out["dt"] = scene.physics.dt;
    out["sigma"] = scene.noise.sigma;
    json cmd = json::array();
    for (int i = 0; i < scene.space->twist_dim(); ++i) cmd.push_back(command[i]);
    out["command"] = cmd;
    out["steps"] = steps;
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("%4s %10s %10s %10s %6s %8s %10s %6s\n", "step", "x", "y", "theta", "valid", "contact", "clearance",
                "engine");
    for (const auto& r : steps)
      std::printf("%4d %10.5f %10.5f %10.5f %6s %8s %10.5f %6s\n", r["step"].get<int>(), r["x"].get<double>(),
                  r["y"].get<double>(), r["theta"].get<double>(), r["valid"].get<bool>() ? "yes" : "no",
                  r["in_contact"].get<bool>() ? "yes" : "no", r["clearance"].get<double>(),
                  r["engine"].get<bool>() ? "yes" : "no");
  }
  return 0;
}


int cmd_run(const RunArgs& a) {
  const json report = run_method(cmdp::load_scene(a.scene), a);
  if (a.json) std::cout << report.dump(2) << "\n";
  else print_summary(report);
  return 0;
}

// Comma-separated list of numbers for --samples / --depths.
template <class T>
std::vector<T> parse_list(const std::string& text, const std::string& option) {
  std::vector<T> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(v) || v <= 0) throw std::invalid_argument(item);
      out.push_back(static_cast<T>(v));
    } catch (const std::exception&) {
      throw cmdp::InputError("cmdp", 0, option + " expects positive numbers separated by commas, got '" + text + "'");
    }
  }
  if (out.empty()) throw cmdp::InputError("cmdp", 0, option + " needs at least one value");
  return out;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  if (!(f << text)) throw cmdp::InputError(path, 0, "cannot write this file");
}

std::string csv_number(const json& v) {
  if (v.is_null()) return "";
  std::ostringstream os;
  os << v.get<double>();
  return os.str();
}

struct TableArgs {
  RunArgs base;
  std::string out;
  std::string plots;  // directory for each method's value and rollout pictures
  bool skip_engine_only = false;
  bool skip_sarsa = false;
};

// The paper's Table I: waypoint, full MDP (25000), composite MDP (5000, 2 sigma), and the full MDP
// run as the paper ran it (every step in the engine), on the same trials.
// The directory for --plots, created if needed.
void make_plot_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw cmdp::InputError(dir, 0, "cannot create this directory: " + ec.message());
}

int cmd_table(TableArgs a) {
  const cmdp::Scene scene = cmdp::load_scene(a.base.scene);
  if (!a.plots.empty()) make_plot_dir(a.plots);
  struct Row {
    std::string label, method;
    std::size_t samples;
    bool engine_only;
    bool as_paper = false;  // composite: no refinement, nearest-state outcomes (else as given on the command line)
  };
  std::vector<Row> rows = {{"Waypoint controller", "waypoint", 0, false},
                           {"Full MDP", "full", 25000, false},
                           {"Full MDP, engine only", "full", 25000, true},
                           {"Composite MDP (2-sigma), as the paper (nearest state, no refinement)", "composite", 5000, false, true},
                           {"Composite MDP (2-sigma), cmdp (k-nearest outcomes, refined)", "composite", 5000, false},
                           {"SARSA (equal simulator budget)", "sarsa", 25000, false}};
  if (a.skip_sarsa) rows.pop_back();
  if (a.skip_engine_only) rows.erase(rows.begin() + 2);
  json reports = json::array();
  std::string md = "| Method | # Samples | Computation time (s) | % Success (95% CI) | Mean solution length (steps) |\n"
                   "|---|---|---|---|---|\n";
  std::string csv = "method,samples,plan_s,success_rate,ci_lo,ci_hi,mean_steps,num_states,sim_calls,engine_calls\n";
  for (const Row& row : rows) {
    RunArgs r = a.base;
    r.method = row.method;
    r.engine_only = row.engine_only;
    if (row.samples) r.plan.samples = row.samples;
    if (row.as_paper) {
      r.plan.composite.refine_rounds = 0;
      r.plan.composite.assign_k = 1;
    }
    r.plan.composite.depth = 2.0;
    if (!a.plots.empty()) {
      const std::string stem = a.plots + "/" + scene.name + "_" + row.method + (row.engine_only ? "_engine_only" : "") +
                               (row.as_paper ? "_as_paper" : "");
      if (row.method != "waypoint") r.plot = stem + "_value.png";
      r.rollout_plot = stem + "_rollout.png";
    }
    std::fprintf(stderr, "table: %s ...\n", row.label.c_str());
    json rep = run_method(scene, r);
    rep["label"] = row.label;
    const auto& e = rep["evaluation"];
    char line[512];
    std::snprintf(line, sizeof line, "| %s | %s | %.1f | %.1f (%.1f-%.1f) | %s |\n", row.label.c_str(),
                  row.samples ? std::to_string(row.samples).c_str() : "-", rep["timing"]["plan_s"].get<double>(),
                  100 * e["success_rate"].get<double>(), 100 * e["success_ci95"][0].get<double>(),
                  100 * e["success_ci95"][1].get<double>(),
                  e["mean_steps"].is_null() ? "-" : csv_number(e["mean_steps"]).c_str());
    md += line;
    csv += "\"" + row.label + "\"," + std::to_string(row.samples) + "," + csv_number(rep["timing"]["plan_s"]) + "," +
           csv_number(e["success_rate"]) + "," + csv_number(e["success_ci95"][0]) + "," +
           csv_number(e["success_ci95"][1]) + "," + csv_number(e["mean_steps"]) + "," +
           std::to_string(rep["num_states"].get<std::size_t>()) + "," +
           std::to_string(rep["sim_calls"].get<std::uint64_t>()) + "," +
           std::to_string(rep["engine_calls"].get<std::uint64_t>()) + "\n";
    reports.push_back(rep);
  }
  std::printf("%s", md.c_str());
  const std::string prefix = a.out.empty() ? "table_" + scene.name : a.out;
  write_text(prefix + ".json", reports.dump(2) + "\n");
  write_text(prefix + ".csv", csv);
  write_text(prefix + ".md", md);
  std::fprintf(stderr, "wrote %s.md, %s.json and %s.csv\n", prefix.c_str(), prefix.c_str(), prefix.c_str());
  return 0;
}

struct SweepArgs {
  RunArgs base;
  std::string samples = "1000,2000,5000,10000,25000";
  std::string depths = "1,2,3,4";
  std::string out;
  std::string plots;  // directory for the Fig. 5 picture
  bool no_full = false;
};

// The paper's Fig. 5 data: composite MDP over samples x depth, plus the full MDP over samples.
int cmd_sweep(SweepArgs a) {
  const cmdp::Scene scene = cmdp::load_scene(a.base.scene);
  const auto samples = parse_list<std::size_t>(a.samples, "--samples");
  const auto depths = parse_list<double>(a.depths, "--depths");
  if (!a.plots.empty()) make_plot_dir(a.plots);
  std::vector<cmdp::SweepPoint> points;
  std::string csv = "method,samples,depth,success_rate,mean_steps,plan_s,num_states,feedback_searches\n";
  const std::string path = a.out.empty() ? "sweep_" + scene.name + ".csv" : a.out;
  auto add = [&](const std::string& method, std::size_t n, double depth) {
    RunArgs r = a.base;
    r.method = method;
    r.plan.samples = n;
    r.plan.composite.depth = depth;
    std::fprintf(stderr, "sweep: %s, %zu samples%s ...\n", method.c_str(), n,
                 method == "composite" ? (", depth " + csv_number(depth)).c_str() : "");
    const json rep = run_method(scene, r);
    const auto& e = rep["evaluation"];
    csv += method + "," + std::to_string(n) + "," + (method == "composite" ? csv_number(depth) : "") + "," +
           csv_number(e["success_rate"]) + "," + csv_number(e["mean_steps"]) + "," +
           csv_number(rep["timing"]["plan_s"]) + "," + std::to_string(rep["num_states"].get<std::size_t>()) + "," +
           std::to_string(e["feedback_searches"].get<std::uint64_t>()) + "\n";
    write_text(path, csv);  // after every run: an interrupted sweep keeps what it measured
    cmdp::SweepPoint p;
    p.method = method;
    p.depth = depth;
    p.samples = static_cast<double>(n);
    p.success_rate = e["success_rate"].get<double>();
    p.mean_steps = e["mean_steps"].is_null() ? std::nan("") : e["mean_steps"].get<double>();
    points.push_back(p);
    if (!a.plots.empty()) {
      cmdp::PlotOptions po;
      po.width = 900;
      po.height = 650;
      po.title = scene.name + ": solution length against samples (the paper's Fig. 5)";
      cmdp::plot_sweep(a.plots + "/sweep_" + scene.name + ".png", points, po);
    }
  };
  for (std::size_t n : samples) {
    for (double d : depths) add("composite", n, d);
    if (!a.no_full) add("full", n, 0.0);
  }
  std::printf("%s", csv.c_str());
  std::fprintf(stderr, "wrote %s\n", path.c_str());
  return 0;
}

struct ScalingArgs {
  RunArgs base;
  std::string factors = "1,2,4";
  std::size_t full_samples = 25000, composite_samples = 5000;
  std::string out;
};

// Composite cost scales with the contact surface, the full MDP's with the volume: the workspace is
// made F times taller (F times the free space above the obstacles; start and goal unchanged), the
// full MDP gets F times the samples to keep its density, the composite MDP the same sample count.
int cmd_scaling(ScalingArgs a) {
  const cmdp::Scene base = cmdp::load_scene(a.base.scene);
  const auto factors = parse_list<double>(a.factors, "--factors");
  std::string csv = "factor,method,samples,num_states,plan_s,mdp_bytes,success_rate,mean_steps\n";
  std::printf("| free space | method | samples | states | plan (s) | MDP memory (MB) | success %% | mean steps |\n"
              "|---|---|---|---|---|---|---|---|\n");
  const std::string path = a.out.empty() ? "scaling_" + base.name + ".csv" : a.out;
  for (double f : factors) {
    cmdp::Scene scene = base;
    const cmdp::Interval& height = base.workspace.axis[cmdp::se2::kY];  // free space grows upwards
    scene.workspace.axis[cmdp::se2::kY].hi = height.lo + f * height.width();
    for (const std::string method : {"full", "composite"}) {
      RunArgs r = a.base;
      r.method = method;
      r.plan.samples = method == "full" ? static_cast<std::size_t>(std::llround(f * a.full_samples)) : a.composite_samples;
      std::fprintf(stderr, "scaling: x%g, %s ...\n", f, method.c_str());
      const json rep = run_method(scene, r);
      const auto& e = rep["evaluation"];
      std::printf("| x%g | %s | %zu | %zu | %.1f | %.1f | %.1f | %.2f |\n", f, method.c_str(), r.plan.samples,
                  rep["num_states"].get<std::size_t>(), rep["timing"]["plan_s"].get<double>(),
                  rep["mdp_bytes"].get<std::size_t>() / 1e6, 100 * e["success_rate"].get<double>(),
                  e["mean_steps"].is_null() ? NAN : e["mean_steps"].get<double>());
      std::fflush(stdout);
      csv += csv_number(f) + "," + method + "," + std::to_string(r.plan.samples) + "," +
             std::to_string(rep["num_states"].get<std::size_t>()) + "," + csv_number(rep["timing"]["plan_s"]) + "," +
             std::to_string(rep["mdp_bytes"].get<std::size_t>()) + "," + csv_number(e["success_rate"]) + "," +
             csv_number(e["mean_steps"]) + "\n";
      write_text(path, csv);
    }
  }
  std::fprintf(stderr, "wrote %s\n", path.c_str());
  return 0;
}

struct CorridorArgs {
  RunArgs base;
  double sigma = -1.0;  // < 0: the scene's
  int reference_starts = 20;  // noise-free beam searches per goal region (0: none)
  std::size_t beam = 1000;
};

// The noise-free ground truth for the corridor: the beam-search shortest primitive path
// (eval/noise_free_search.hpp) from the first `starts` evaluation start poses into goal g alone.
json noise_free_reference(const cmdp::Scene& scene, const CorridorArgs& a, const RunArgs& r, std::size_t g) {
  cmdp::Scene only = scene;
  only.goals = {scene.goals[g]};
  const int threads = cmdp::resolve_threads(r.plan.threads);
  cmdp::Box2DDef def;
  def.analytic_free_space = !r.engine_only;
  const auto engine = cmdp::make_box2d_engine(only, def);
  cmdp::SimPool sims(*engine, threads);
  const auto actions = only.space->actions(r.plan.action_resolution);
  cmdp::BeamSearchOptions bo;
  bo.beam = a.beam;
  std::vector<int> steps(static_cast<std::size_t>(a.reference_starts));
  cmdp::parallel_for(steps.size(), threads, [&](std::size_t t, int worker) {
    const cmdp::Pose start = cmdp::start_pose(only, sims[worker], r.plan.seed, t);
    steps[t] = cmdp::noise_free_shortest_path(only, sims[worker], start, actions, bo).steps;
  }, 1);
  double sum = 0.0;
  int found = 0;
  for (int s : steps)
    if (s >= 0) sum += s, ++found;
  return {{"goal", scene.goals[g].name}, {"starts", steps.size()}, {"found", found}, {"beam", a.beam},
          {"mean_steps", found ? sum / found : NAN}, {"steps", steps}};
}

// The narrow-corridor choice (paper V-B): from the neutral start, which way does the composite
// policy enter, and what does each way cost when the policy may use only that goal region?
// With the scene's noise and without noise.
int cmd_corridor(CorridorArgs a) {
  cmdp::Scene scene = cmdp::load_scene(a.base.scene);
  if (scene.goals.size() < 2) throw cmdp::InputError(scene.source, 0, "the corridor study needs two goal regions");
  a.base.method = "composite";
  json out;
  out["scene"] = scene.name;
  std::printf("| sigma | policy | success %% | angled first %% | mean steps |\n|---|---|---|---|---|\n");
  std::vector<double> sigmas = {a.sigma >= 0 ? a.sigma : scene.noise.sigma[0], 0.0};
  for (double sigma : sigmas) {
    cmdp::Scene s = scene;
    s.noise.sigma.assign(s.noise.sigma.size(), sigma);
    json runs = json::object();
    auto report = [&](const std::string& label, const cmdp::Scene& variant) {
      std::fprintf(stderr, "corridor: sigma %g, %s ...\n", sigma, label.c_str());
      const json rep = run_method(variant, a.base);
      const auto& e = rep["evaluation"];
      const int successes = e["successes"].get<int>();
      const int angled = e["goal_counts"].contains("angled_first") ? e["goal_counts"]["angled_first"].get<int>() : 0;
      const double angled_share = successes ? double(angled) / successes : 0.0;
      std::printf("| %g | %s | %.1f | %.1f | %.2f |\n", sigma, label.c_str(), 100 * e["success_rate"].get<double>(),
                  100 * angled_share, e["mean_steps"].is_null() ? NAN : e["mean_steps"].get<double>());
      std::fflush(stdout);
      json row = rep["evaluation"];
      row["angled_first_share"] = angled_share;
      row["plan_s"] = rep["timing"]["plan_s"];
      runs[label] = row;
    };
    report("both goals", s);
    for (const auto& g : scene.goals) {
      cmdp::Scene only = s;
      only.goals = {g};
      report("only " + g.name, only);
    }
    out[sigma == 0.0 ? "noise_free" : "noisy"] = {{"sigma", sigma}, {"runs", runs}};
  }
  if (a.reference_starts > 0) {
    // What the best noise-free primitive path costs each way, from the first trials' starts.
    RunArgs r = a.base;
    prepare(r);
    json refs = json::array();
    for (std::size_t g = 0; g < scene.goals.size(); ++g) {
      std::fprintf(stderr, "corridor: noise-free beam search into %s from %d starts ...\n", scene.goals[g].name.c_str(),
                   a.reference_starts);
      json ref = noise_free_reference(scene, a, r, g);
      std::printf("| 0 | best path, only %s (beam search, first %d starts) | %.1f | | %.2f |\n",
                  scene.goals[g].name.c_str(), a.reference_starts, 100.0 * ref["found"].get<int>() / a.reference_starts,
                  ref["mean_steps"].get<double>());
      std::fflush(stdout);
      refs.push_back(ref);
    }
    out["noise_free"]["best_paths"] = refs;
  }
  if (a.base.json) std::cout << out.dump(2) << "\n";
  return 0;
}

struct TuneArgs {
  std::string scene = "peg_in_hole";
  int trials = 500;
  unsigned long long seed = 1;
  int threads = 0;
};

int cmd_tune_waypoint(const TuneArgs& a) {
  const cmdp::Scene scene = cmdp::load_scene(a.scene);
  cmdp::EvalOptions eo;
  eo.trials = a.trials;
  eo.seed = a.seed;
  eo.threads = cmdp::resolve_threads(a.threads);
  const auto grid = cmdp::tune_waypoint(scene, *cmdp::make_box2d_engine(scene), eo, {0.0, 0.03, 0.06, 0.1, 0.2},
                                        {0.03, 0.05, 0.1, 0.2}, {0, 2, 3, 6});
  std::printf("%-8s %-10s %-7s %-6s %9s %10s\n", "margin", "waypoint_y", "arrive", "retry", "success%", "mean_steps");
  for (const auto& c : grid)
    std::printf("%-8.2f %-10.2f %-7.2f %-6d %9.1f %10.2f\n", c.margin, c.plan.waypoint[cmdp::se2::kY], c.plan.arrive,
                c.plan.retry_after, 100 * c.evaluation.success_rate, c.evaluation.mean_steps);
  return 0;
}

}  // namespace

// Policy-driven refinement of the composite cloud (mdp/refinement.hpp).
void add_refine_options(CLI::App* cmd, RunArgs& r) {
  cmd->add_option("--refine", r.plan.composite.refine_rounds,
                  "composite: refinement rounds (add the poses the policy visits that no state stands for; 0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0, 20));
  cmd->add_option("--refine-trials", r.plan.composite.refine_trials, "composite: policy rollouts per refinement round")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--refine-radius", r.plan.composite.refine_radius,
                  "composite: a visited pose farther than this from every state is added")
      ->capture_default_str()
      ->check(CLI::Range(1e-4, 10.0));
}

// Planning options shared by run and plan.
void add_plan_options(CLI::App* cmd, RunArgs& r, std::string& contact_test, std::string& tau) {
  cmd->add_option("--depth", r.plan.composite.depth, "composite: cloud depth n (sigmas)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 20.0));
  cmd->add_option("--contact-test", contact_test, "composite: probe (Alg. 1) | clearance")
      ->capture_default_str()
      ->check(CLI::IsMember({"probe", "clearance"}));
  cmd->add_option("--decimate-radius", r.plan.composite.decimate_radius,
                      "composite: decimation radius r (0: 0.04 sqrt(5000 / samples))")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--decimate-k", r.plan.composite.decimate_neighbours,
                      "composite: drop states with more than k neighbours within r (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--far-radius", r.plan.composite.far_radius, "composite: NUMTOOFAR distance")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 10.0));
  cmd->add_option("--max-targets", r.plan.composite.max_targets, "composite: options per surface point")
      ->capture_default_str();
  cmd->add_option("--assign-k", r.plan.composite.assign_k,
                  "composite: each primitive outcome goes to its k nearest states, weighted by inverse distance "
                  "(1: the nearest state, as the paper)")
      ->capture_default_str()
      ->check(CLI::Range(1, cmdp::kMaxAssignK));
  cmd->add_option("--tau", tau, "composite: distance (the paper) | measured")
      ->capture_default_str()
      ->check(CLI::IsMember({"distance", "measured"}));
  add_refine_options(cmd, r);
  cmd->add_option("--samples", r.plan.samples, "states (default: 25000 full, 5000 composite)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}));
  cmd->add_option("--goal-samples", r.plan.goal_samples, "explicit states per goal region")->capture_default_str();
  cmd->add_option("--sims", r.plan.samples_per_action,
                      "Monte Carlo outcomes per state and action (default: 24 full, 8 composite)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--action-resolution", r.plan.action_resolution, "1: 26 actions, 2: 98, 3: 218")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  cmd->add_flag("--goal-rows", r.plan.goal_rows,
                "also simulate goal states, so that cmdp resolve can route through the old goal region");
}

int main(int argc, char** argv) {
  CLI::App app{"cmdp: near-optimal contact-leveraging manipulation policies under action uncertainty"};
  app.set_version_flag("--version", std::string("cmdp ") + CMDP_VERSION);
  app.require_subcommand(1);

  app.add_subcommand("scenes", "list the built-in scenes");

  SimulateArgs sim;
  auto* simulate = app.add_subcommand("simulate", "propagate one pose under a constant noisy command");
  simulate->add_option("--scene", sim.scene, "scene file or built-in name")->required();
  simulate->add_option("--pose", sim.pose, "start pose X,Y,THETA")->required();
  simulate->add_option("--command", sim.command, "commanded twist VX,VY,OMEGA (unit norm in the paper)")->required();
  simulate->add_option("--steps", sim.steps, "number of steps of length dt")->capture_default_str();
  simulate->add_option("--seed", sim.seed, "noise seed")->capture_default_str()->check(CLI::NonNegativeNumber);
  auto* sigma_opt = simulate->add_option("--sigma", sim.sigma, "override the scene's noise sigma (all axes)");
  simulate->add_flag("--json", sim.json, "print one JSON object");
  simulate->add_flag("--engine-only", sim.engine_only, "run every step through Box2D (no analytic free-space path)");

  // Options shared by run, table, sweep and scaling.
  auto add_common = [](CLI::App* cmd, RunArgs& r) {
    cmd->add_option("--scene", r.scene, "scene file or built-in name")->capture_default_str();
    cmd->add_option("--trials", r.trials, "evaluation trials")->capture_default_str();
    cmd->add_option("--seed", r.plan.seed, "seed for planning and evaluation")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--threads", r.plan.threads, "worker threads (0: all cores)")->capture_default_str();
    cmd->add_flag("--quiet", r.quiet, "no progress bars");
  };  RunArgs run;
  auto* run_cmd = app.add_subcommand("run", "plan (where the method plans) and evaluate in one process");
  add_common(run_cmd, run);
  run_cmd->add_option("--method", run.method, "full | composite | sarsa | waypoint")->capture_default_str();
  run_cmd->add_option("--budget", run.plan.sarsa.budget,
                      "sarsa: simulator calls to learn from (0: as many as the full MDP's transitions)")
      ->capture_default_str();
  run_cmd->add_option("--epsilon", run.plan.sarsa.epsilon, "sarsa: exploration rate")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  run_cmd->add_option("--initial-q", run.plan.sarsa.initial_q, "sarsa: initial action values (1: optimistic)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  run_cmd->add_option("--alpha", run.plan.sarsa.alpha, "sarsa: learning rate")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  std::string contact_test = "probe", tau = "distance";
  add_plan_options(run_cmd, run, contact_test, tau);
  run_cmd->add_option("-o,--output", run.output, "also write the plan file (full, composite)");
  run_cmd->add_flag("--json", run.json, "print one JSON object");
  run_cmd->add_option("--plot", run.plot, "write the value function and one executed path (.png or .svg)");
  run_cmd->add_option("--rollout-plot", run.rollout_plot, "write the scene with the body along one executed path");
  run_cmd->add_flag("--engine-only", run.engine_only, "every step through Box2D (no analytic free-space path)");
  run_cmd->add_option("--waypoint-margin", run.waypoint_margin, "waypoint: clearance of the pre-insertion waypoint")
      ->capture_default_str();
  run_cmd->add_option("--waypoint-arrive", run.waypoint_arrive, "waypoint: distance at which it is reached")
      ->capture_default_str();
  run_cmd->add_option("--waypoint-retry", run.waypoint_retry,
                      "waypoint: back up and retry after this many steps without progress (0: never)")
      ->capture_default_str();


  cmdp_app::PlanArgs plan_args;
  std::string plan_contact_test = "probe", plan_tau = "distance";
  auto* plan_cmd = app.add_subcommand("plan", "plan and write the plan file (resumable: Ctrl-C saves, --resume continues)");
  plan_cmd->add_option("--scene", plan_args.run.scene, "scene file or built-in name")->capture_default_str();
  plan_cmd->add_option("--method", plan_args.run.method, "full | composite")->capture_default_str();
  plan_cmd->add_option("--seed", plan_args.run.plan.seed, "planning seed")->capture_default_str()->check(CLI::NonNegativeNumber);
  plan_cmd->add_option("--threads", plan_args.run.plan.threads, "worker threads (0: all cores)")->capture_default_str();
  plan_cmd->add_flag("--quiet", plan_args.run.quiet, "no progress bars or summary");
  plan_cmd->add_flag("--json", plan_args.run.json, "print the plan report as JSON");
  plan_cmd->add_flag("--engine-only", plan_args.run.engine_only, "every step through Box2D (no analytic free-space path)");
  plan_cmd->add_option("--chunk-states", plan_args.run.plan.chunk_states, "states per saved chunk of transitions")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  add_plan_options(plan_cmd, plan_args.run, plan_contact_test, plan_tau);
  plan_cmd->add_option("-o,--output", plan_args.run.output, "plan file to write (.h5)");
  plan_cmd->add_option("--resume", plan_args.resume, "continue the interrupted build in this plan file");

  cmdp_app::EvaluateArgs evaluate_args;
  auto* evaluate_cmd = app.add_subcommand("evaluate", "evaluate a plan file (the same JSON as cmdp run)");
  evaluate_cmd->add_option("plan", evaluate_args.file, "plan file")->required();
  evaluate_cmd->add_option("--trials", evaluate_args.trials, "evaluation trials")->capture_default_str();
  auto* evaluate_seed = evaluate_cmd->add_option("--seed", evaluate_args.seed, "evaluation seed (default: the plan's)")
                        ->check(CLI::NonNegativeNumber);
  evaluate_cmd->add_option("--threads", evaluate_args.threads, "worker threads (0: all cores)")->capture_default_str();
  evaluate_cmd->add_flag("--json", evaluate_args.json, "print one JSON object");
  evaluate_cmd->add_flag("--quiet", evaluate_args.quiet, "no progress bars");
  evaluate_cmd->add_option("--plot", evaluate_args.plot, "write the value function and one executed path (.png or .svg)");

  cmdp_app::InfoArgs info_args;
  auto* info_cmd = app.add_subcommand("info", "what a plan file holds: counts, parameters, provenance, digest");
  info_cmd->add_option("plan", info_args.file, "plan file")->required();
  info_cmd->add_flag("--json", info_args.json, "print one JSON object");

  cmdp_app::ResolveArgs resolve_args;
  auto* resolve_cmd = app.add_subcommand("resolve", "solve a plan file's transitions for another goal (no simulation)");
  resolve_cmd->add_option("plan", resolve_args.file, "plan file")->required();
  resolve_cmd->add_option("--goal", resolve_args.goal, "a goal region of the scene by name, or X0,X1,Y0,Y1,T0,T1")->required();
  resolve_cmd->add_option("-o,--output", resolve_args.output, "plan file to write")->required();
  resolve_cmd->add_option("--threads", resolve_args.threads, "worker threads (0: all cores)")->capture_default_str();
  resolve_cmd->add_flag("--json", resolve_args.json, "print one JSON object");

  cmdp_app::PlotArgs plot_args;
  auto* plot_cmd = app.add_subcommand("plot", "pictures of a plan file: value, rollout, options, animation");
  plot_cmd->add_option("plan", plot_args.file, "plan file")->required();
  plot_cmd->add_option("-o,--output", plot_args.output, "picture (.png or .svg; .gif for --kind animation)")->required();
  plot_cmd->add_option("--kind", plot_args.kind, "value | rollout | options | animation")
      ->capture_default_str()
      ->check(CLI::IsMember({"value", "rollout", "options", "animation"}));
  plot_cmd->add_option("--projection", plot_args.projection, "value: xy | xtheta")
      ->capture_default_str()
      ->check(CLI::IsMember({"xy", "xtheta"}));
  auto* plot_seed = plot_cmd->add_option("--seed", plot_args.seed, "seed of the executed path (default: the plan's)")
                        ->check(CLI::NonNegativeNumber);
  plot_cmd->add_option("--trial", plot_args.trial, "which evaluation trial to draw (value, rollout, animation)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  plot_cmd->add_option("--width", plot_args.width, "pixels")->capture_default_str()->check(CLI::Range(100, 10000));
  plot_cmd->add_option("--height", plot_args.height, "pixels")->capture_default_str()->check(CLI::Range(100, 10000));
  plot_cmd->add_option("--flights", plot_args.flights, "options: noisy flights drawn for one option")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));

  cmdp_app::PlotSweepArgs plot_sweep_args;
  auto* plot_sweep_cmd = app.add_subcommand("plot-sweep", "the paper's Fig. 5 from the CSV of cmdp sweep");
  plot_sweep_cmd->add_option("csv", plot_sweep_args.file, "CSV written by cmdp sweep")->required();
  plot_sweep_cmd->add_option("-o,--output", plot_sweep_args.output, "picture (.png or .svg)")->required();
  plot_sweep_cmd->add_option("--width", plot_sweep_args.width, "pixels")->capture_default_str()->check(CLI::Range(100, 10000));
  plot_sweep_cmd->add_option("--height", plot_sweep_args.height, "pixels")->capture_default_str()->check(CLI::Range(100, 10000));

  TableArgs table;
  table.base.quiet = true;
  auto* table_cmd = app.add_subcommand("table", "the paper's Table I: waypoint, full MDP and composite MDP");
  add_common(table_cmd, table.base);
  table_cmd->add_option("-o,--out", table.out, "prefix of the .md, .json and .csv files (default: table_SCENE)");
  table_cmd->add_flag("--skip-engine-only", table.skip_engine_only, "leave out the full MDP run without the free-space path");
  table_cmd->add_flag("--skip-sarsa", table.skip_sarsa, "leave out SARSA");
  table_cmd->add_option("--plots", table.plots, "directory for each method's value and rollout pictures");

  SweepArgs sweep;
  sweep.base.quiet = true;
  auto* sweep_cmd = app.add_subcommand("sweep", "the paper's Fig. 5 data: composite over samples x depth, and full");
  add_common(sweep_cmd, sweep.base);
  sweep_cmd->add_option("--samples", sweep.samples, "sample counts")->capture_default_str();
  sweep_cmd->add_option("--depths", sweep.depths, "composite depths n (sigmas)")->capture_default_str();
  sweep_cmd->add_option("-o,--out", sweep.out, "CSV file (default: sweep_SCENE.csv)");
  sweep_cmd->add_flag("--no-full", sweep.no_full, "composite runs only");
  sweep_cmd->add_option("--plots", sweep.plots, "directory for the Fig. 5 picture (sweep_SCENE.png)");

  ScalingArgs scaling;
  scaling.base.quiet = true;
  auto* scaling_cmd = app.add_subcommand("scaling", "plan cost against free-space volume, full vs composite");
  add_common(scaling_cmd, scaling.base);
  scaling_cmd->add_option("--factors", scaling.factors, "free-space factors")->capture_default_str();
  scaling_cmd->add_option("--full-samples", scaling.full_samples, "full MDP samples at factor 1")->capture_default_str();
  scaling_cmd->add_option("--composite-samples", scaling.composite_samples, "composite samples")->capture_default_str();
  scaling_cmd->add_option("-o,--out", scaling.out, "CSV file (default: scaling_SCENE.csv)");

  CorridorArgs corridor;
  corridor.base.scene = "narrow_corridor";
  corridor.base.quiet = true;
  auto* corridor_cmd = app.add_subcommand("corridor", "the narrow-corridor choice: which way the composite policy enters");
  add_common(corridor_cmd, corridor.base);
  corridor_cmd->add_option("--sigma", corridor.sigma, "noise for the noisy runs (default: the scene's)");
  corridor_cmd->add_option("--samples", corridor.base.plan.samples, "composite states (default 5000)");
  corridor_cmd->add_flag("--json", corridor.base.json, "also print the runs as JSON");
  corridor_cmd->add_option("--reference-starts", corridor.reference_starts,
                           "noise-free ground truth: beam-search shortest paths from this many starts per goal (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  corridor_cmd->add_option("--beam", corridor.beam, "poses kept per depth by that beam search")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  add_refine_options(corridor_cmd, corridor.base);

  TuneArgs tune;
  auto* tune_cmd = app.add_subcommand("tune-waypoint", "grid-search the waypoint controller's parameters");
  tune_cmd->add_option("--scene", tune.scene, "scene file or built-in name")->capture_default_str();
  tune_cmd->add_option("--trials", tune.trials, "trials per grid point")->capture_default_str();
  tune_cmd->add_option("--seed", tune.seed, "evaluation seed (use another than the one you report)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  tune_cmd->add_option("--threads", tune.threads, "worker threads (0: all cores)")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "cmdp: error: " << e.what() << "\n(run 'cmdp --help' for usage)\n";
    return 2;
  }

  try {
    if (app.got_subcommand("scenes")) return cmd_scenes();
    if (app.got_subcommand("run")) {
      run.plan.composite.test = cmdp::parse_contact_test(contact_test);
      run.plan.composite.tau = cmdp::parse_tau_mode(tau);
      return cmd_run(run);
    }
    if (app.got_subcommand("plan")) {
      plan_args.run.plan.composite.test = cmdp::parse_contact_test(plan_contact_test);
      plan_args.run.plan.composite.tau = cmdp::parse_tau_mode(plan_tau);
      return cmdp_app::cmd_plan(plan_args);
    }
    if (app.got_subcommand("evaluate")) {
      evaluate_args.has_seed = evaluate_seed->count() > 0;
      return cmdp_app::cmd_evaluate(evaluate_args);
    }
    if (app.got_subcommand("info")) return cmdp_app::cmd_info(info_args);
    if (app.got_subcommand("plot")) {
      plot_args.has_seed = plot_seed->count() > 0;
      return cmdp_app::cmd_plot(plot_args);
    }
    if (app.got_subcommand("plot-sweep")) return cmdp_app::cmd_plot_sweep(plot_sweep_args);
    if (app.got_subcommand("resolve")) return cmdp_app::cmd_resolve(resolve_args);
    if (app.got_subcommand("tune-waypoint")) return cmd_tune_waypoint(tune);
    if (app.got_subcommand("table")) return cmd_table(table);
    if (app.got_subcommand("sweep")) return cmd_sweep(sweep);
    if (app.got_subcommand("scaling")) return cmd_scaling(scaling);
    if (app.got_subcommand("corridor")) return cmd_corridor(corridor);
    if (app.got_subcommand("simulate")) {
      sim.has_sigma = sigma_opt->count() > 0;
      return cmd_simulate(sim);
    }
  } catch (const cmdp::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cmdp: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
