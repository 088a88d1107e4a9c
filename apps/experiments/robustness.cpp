// How far plans carry into a changed world (issue 19): each plan file's executor, and the waypoint
// controller of the first plan's scene, evaluated on the same trials at every point of one or two
// perturbation axes; a CSV and the success curves.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "../plan_commands.hpp"
#include "cmdp/api/evaluation.hpp"
#include "cmdp/baselines/waypoint.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/viz/plots.hpp"
#include "experiments.hpp"
#include "output.hpp"

namespace cmdp_app {
namespace {

struct Axis {
  std::string name;
  std::vector<double> values;
};

// "shift_x=0,0.025,0.05" -> the axis; the names are --perturb's scalar keys plus shift_x, shift_y.
Axis parse_axis(const std::string& text) {
  const std::size_t eq = text.find('=');
  Axis a;
  a.name = text.substr(0, eq);
  const char* known[] = {"friction", "shift_x", "shift_y", "rotate", "body_scale", "sigma", "nu", "contact_sigma", "bias", "substeps", "step_budget"};
  if (eq == std::string::npos || std::none_of(std::begin(known), std::end(known), [&](const char* k) { return a.name == k; }))
    throw cmdp::InputError("cmdp", 0,
                           "--sweep expects AXIS=V1,V2,... with AXIS one of friction, shift_x, shift_y, rotate, "
                           "body_scale, sigma, nu, contact_sigma, bias, substeps, step_budget; got '" + text + "'");
  std::size_t at = eq + 1;
  for (;;) {
    const std::size_t comma = text.find(',', at);
    const std::string item = text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size())
      throw cmdp::InputError("cmdp", 0, "--sweep " + a.name + ": '" + item + "' is not a number");
    a.values.push_back(v);
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return a;
}

// The --perturb items of one point: the fixed ones, then each axis at its value (shift_x and
// shift_y into one shift).
std::vector<std::string> point_items(const std::vector<std::string>& fixed, const std::vector<Axis>& axes,
                                     const std::vector<double>& at) {
  std::vector<std::string> items = fixed;
  double sx = 0, sy = 0;
  bool shift = false;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::string v = csv_number(at[i]);
    if (axes[i].name == "shift_x") sx = at[i], shift = true;
    else if (axes[i].name == "shift_y") sy = at[i], shift = true;
    else items.push_back(axes[i].name + "=" + v);
  }
  if (shift) items.push_back("shift=" + csv_number(sx) + "," + csv_number(sy));
  return items;
}

}  // namespace

int run_robustness(const RobustnessArgs& a) {
  if (a.files.empty()) throw cmdp::InputError("cmdp", 0, "cmdp robustness needs at least one plan file");
  if (a.sweep.empty() || a.sweep.size() > 2) throw cmdp::InputError("cmdp", 0, "give one or two --sweep axes");
  if (a.trials < 1) throw cmdp::InputError("cmdp", 0, "--trials must be at least 1");
  std::vector<Axis> axes;
  for (const std::string& s : a.sweep) axes.push_back(parse_axis(s));
  if (axes.size() == 2 && axes[0].name == axes[1].name) throw cmdp::InputError("cmdp", 0, "the two --sweep axes are the same");
  std::vector<cmdp::PlanArtifact> plans;
  for (const std::string& f : a.files) plans.push_back(cmdp::read_complete_plan(f));
  const cmdp::Scene& scene = plans[0].scene;

  // Every point of the grid, checked before any trial runs.
  std::vector<std::vector<double>> points;
  for (double v0 : axes[0].values) {
    if (axes.size() == 1) points.push_back({v0});
    else
      for (double v1 : axes[1].values) points.push_back({v0, v1});
  }
  for (const auto& p : points)
    for (const auto& art : plans) cmdp::perturbed(art.scene, cmdp::parse_perturbation(point_items(a.perturb, axes, p)));

  struct Controller {
    std::string label;
    std::size_t plan;  // the plan file it comes from (the waypoint controller: the first)
    bool waypoint;
  };
  std::vector<Controller> controllers;
  for (std::size_t i = 0; i < plans.size(); ++i)
    controllers.push_back({std::filesystem::path(a.files[i]).stem().string(), i, false});
  if (!a.no_waypoint) controllers.push_back({"waypoint controller", 0, true});

  cmdp::EvalOptions eo;
  eo.trials = a.trials;
  eo.seed = a.seed;
  eo.threads = cmdp::resolve_threads(a.threads);
  eo.late_steps = 0;  // the sweep reports success only
  // The engines the trials run in: each its own curve ("" is the plan's own, no column).
  const std::vector<std::string> engines = a.engines.empty() ? std::vector<std::string>{""} : a.engines;
  for (const std::string& name : engines) {
    cmdp::EngineOptions o;
    o.name = name;
    if (!name.empty()) cmdp::resolve_engines(scene, o);  // an unknown name refused before any trial
  }
  const bool engine_column = !a.engines.empty();
  std::string csv = std::string("controller,") + (engine_column ? "engine," : "") + axes[0].name + (axes.size() > 1 ? "," + axes[1].name : "") +
                    ",trials,successes,success_rate,ci_lo,ci_hi,mean_steps\n";
  std::map<std::string, cmdp::SuccessCurve> curves;  // by controller (and second-axis value)
  std::vector<std::string> order;
  std::printf("%-40s %12s%s %9s %16s %10s\n", "controller", axes[0].name.c_str(),
              axes.size() > 1 ? ("  " + axes[1].name).c_str() : "", "success%", "95% interval", "mean_steps");
  for (const Controller& ctl : controllers) {
    // The waypoint controller believes the first plan's scene and runs in its engine.
    const cmdp::PlanArtifact& src = plans[ctl.plan];
    const std::string& file = a.files[ctl.plan];
    const cmdp::Scene& belief = src.scene;
    const auto engine = cmdp::make_engine(belief, src.engine, file);
    cmdp::ControllerFactory factory;
    if (!ctl.waypoint) {
      factory = [&, engine = engine.get()] { return cmdp::make_executor(belief, *engine, *src.plan); };
    } else {
      const cmdp::WaypointPlan wp = cmdp::make_waypoint_plan(belief, *engine->make_checker());
      factory = [wp] { return std::make_unique<cmdp::WaypointController>(wp); };
    }
    for (const std::string& engine_name : engines) {
      for (const auto& p : points) {
        const cmdp::Scene world = cmdp::perturbed(belief, cmdp::parse_perturbation(point_items(a.perturb, axes, p)));
        const auto world_engine = cmdp::trials_engine(world, src, *engine, engine_name, "--engine", file);
        const cmdp::Evaluation e = cmdp::evaluate(world, *world_engine, factory, eo, nullptr);
        const std::string label = ctl.label + (engine_name.empty() ? "" : " in " + engine_name);
        const std::string key = label + (axes.size() > 1 ? ", " + axes[1].name + " " + csv_number(p[1]) : "");
        if (!curves.count(key)) order.push_back(key);
        cmdp::SuccessCurve& c = curves[key];
        c.label = key;
        c.x.push_back(p[0]);
        c.rate.push_back(e.success_rate);
        c.lo.push_back(e.ci_lo);
        c.hi.push_back(e.ci_hi);
        csv += "\"" + ctl.label + "\"," + (engine_column ? world_engine->info().name + "," : std::string()) +
               csv_number(p[0]) + (axes.size() > 1 ? "," + csv_number(p[1]) : "") + "," +
               std::to_string(e.trials) + "," + std::to_string(e.successes) + "," + csv_number(e.success_rate) + "," +
               csv_number(e.ci_lo) + "," + csv_number(e.ci_hi) + "," + csv_number(e.mean_steps) + "\n";
        char steps[32] = "-";
        if (e.successes) std::snprintf(steps, sizeof steps, "%.2f", e.mean_steps);
        std::printf("%-40s %12s%s %9.1f %7.1f-%-8.1f %10s\n", label.c_str(), csv_number(p[0]).c_str(),
                    axes.size() > 1 ? ("  " + csv_number(p[1])).c_str() : "", 100 * e.success_rate, 100 * e.ci_lo,
                    100 * e.ci_hi, steps);
      }
    }
  }
  const std::string prefix = a.out.empty() ? "robustness_" + scene.name + "_" + axes[0].name : a.out;
  write_text(prefix + ".csv", csv);
  std::vector<cmdp::SuccessCurve> series;
  for (const std::string& k : order) series.push_back(curves[k]);
  cmdp::PlotOptions po;
  po.title = scene.name + ": success against " + axes[0].name + " (" + std::to_string(a.trials) + " trials each)";
  cmdp::plot_success_curves(prefix + ".png", series, axes[0].name, po);
  std::fprintf(stderr, "wrote %s.csv and %s.png\n", prefix.c_str(), prefix.c_str());
  return 0;
}

}  // namespace cmdp_app
