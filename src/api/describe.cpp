#include "cmdp/api/describe.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "cmdp/api/plan_files.hpp"
#include "cmdp/error.hpp"
#include "cmdp/parallel.hpp"

namespace cmdp {
namespace {

// "x0,x1,y0,y1,t0,t1" (lo, hi per axis of the space, lengths in the scene's units) -> a region in
// planner units, or false if `text` is not that.
bool parse_region(const Scene& scene, const std::string& text, Region& out) {
  const StateSpace& space = *scene.space;
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    try {
      v.push_back(std::stod(item, &used));
    } catch (const std::exception&) {
      return false;
    }
    if (used != item.size() || !std::isfinite(v.back())) return false;
  }
  if (v.size() != 2 * static_cast<std::size_t>(space.dim())) return false;
  out = space.region("custom");
  for (int i = 0; i < space.dim(); ++i) {
    const double k = i < space.length_axes() ? scene.units.scale : 1.0;
    out.axis[i] = {v[2 * i] / k, v[2 * i + 1] / k};
  }
  return true;
}

}  // namespace

json describe_plan(const PlanArtifact& art, const std::string& file) {
  const Plan& p = *art.plan;
  const Mdp& m = p.mdp;
  json out;
  if (!file.empty()) {
    out["file"] = file;
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(file, ec);
    if (!ec) out["file_bytes"] = bytes;
  }
  out["format_version"] = art.format_version;
  out["complete"] = art.complete;
  out["method"] = to_string(p.method);
  out["scene"] = art.scene.name;
  out["scene_source"] = art.scene.source;
  out["units"] = units_json(art.scene);
  json goals = json::array();
  for (const auto& g : art.scene.goals)
    goals.push_back(region_json(*art.scene.space, region_to_scene(art.scene, g)));  // the scene's units
  out["goals"] = goals;
  out["noise"] = noise_json(art.scene.noise);
  if (!art.scene.robust.empty()) out["robust"] = to_json(art.scene.robust);
  if (!art.scene.localize.empty())
    out["localize"] = to_json(art.scene.localize, localization_grid(art.scene, art.scene.localize, file).size());
  if (!p.persistence_failures.empty())
    out["persistence"] = {{"failed_rollouts", p.persistence_failures}, {"scaled_rows", p.persistence_trapped}};
  out["num_states"] = m.num_states();
  out["num_goal_states"] = m.num_goal_states();
  out["num_primitive_actions"] = m.actions.size();
  const PlanOptions& o = art.options;
  out["parameters"] = parameters_json(o, p.method);
  if (const json lengths = parameter_lengths_json(o, p.method, art.scene.units); !lengths.empty())
    out["parameter_lengths"] = lengths;  // the same in the scene's units
  json engine = {{"name", art.engine.name}};
  for (const auto& [name, value] : art.engine.parameters) engine[name] = value;
  out["engine"] = engine;
  if (!art.complete) {
    const BuildProgress progress = build_progress(file, art);
    out["chunks_saved"] = progress.saved;
    out["chunks_total"] = progress.total;
    out["resume"] = "cmdp plan --resume " + file;
  } else {
    out["num_options"] = m.option_target.size();
    out["num_rows"] = m.num_rows();
    out["num_transitions"] = m.num_outcomes();
    out["num_surface_points"] = p.composite.surface_points;
    if (p.method == Method::Composite) {
      out["refined_states"] = p.refined;  // per refinement round
      out["entry_states"] = p.entry;      // per round that grew where the goal is entered
      out["refine_successes"] = p.refine_successes;  // of each round's refine_trials rollouts
      out["refine_trials"] = p.round_trials;  // each round's rollouts
      if (const json sizing = sizing_json(p.sizing_stopped, p.refine_successes, p.round_trials, o); !sizing.is_null())
        out["sizing"] = sizing;
    }
    out["solve"] = {{"status", to_string(p.solution.status)},
                    {"iterations", p.solution.iterations},
                    {"residual", p.solution.residual}};
    if (builds_transitions(p.method)) {
      const GoalReach reach = goal_reach(m, p.solution, art.scene.start);
      out["reach"] = to_json(reach);
      out["warnings"] = plan_warnings(art.scene, p);
    }
    out["provenance"] = {{"cmdp_version", art.provenance.cmdp_version},
                         {"git_revision", art.provenance.git_revision},
                         {"threads", art.provenance.threads},
                         {"ranks", art.provenance.ranks},
                         {"resumed_chunks", art.provenance.resumed_chunks},
                         {"sim_calls", p.stats.calls},
                         {"engine_calls", p.stats.engine_calls},
                         {"timing", {{"sampling_s", p.timing.sampling_s},
                                     {"transitions_s", p.timing.transitions_s},
                                     {"transitions_compute_s", p.timing.transitions_compute_s},
                                     {"rows_s", p.timing.rows_s},
                                     {"rollouts_s", p.timing.rollouts_s},
                                     {"refine_s", p.timing.refine_s},
                                     {"solve_s", p.timing.solve_s},
                                     {"plan_s", p.timing.plan_s}}}};
    out["transitions_digest"] = art.digest;
  }
  return out;
}

json resolve_plan(PlanArtifact& art, const std::string& goal_text, int threads) {
  Plan& plan = *art.plan;
  Mdp& m = plan.mdp;
  // The goal: a region of the scene file by name, or six numbers.
  Region goal;
  if (!parse_region(art.scene, goal_text, goal)) {
    const Scene original = parse_scene(art.scene.text, art.scene.source, art.scene.units.scale);
    std::string names;
    bool found = false;
    for (const auto& g : original.goals) {
      names += (names.empty() ? "" : ", ") + g.name;
      if (g.name == goal_text) {
        goal = g;
        found = true;
      }
    }
    if (!found)
      throw InputError("cmdp", 0, "--goal '" + goal_text + "' is neither a goal region of scene " + original.name +
                                            " (" + names + ") nor six numbers x0,x1,y0,y1,theta0,theta1");
  }
  for (int i = 0; i < goal.dim; ++i)
    if (goal.axis[i].lo > goal.axis[i].hi)
      throw InputError("cmdp", 0, "--goal: each lower bound must not exceed its upper bound");
  std::size_t inside = 0, dead = 0;
  std::vector<std::int32_t> flags(m.num_states(), -1);
  for (std::size_t s = 0; s < m.num_states(); ++s) {
    if (goal.contains(m.states[s])) {
      flags[s] = 0;
      ++inside;
    } else if (m.is_goal(s) && m.state_rows[s] == m.state_rows[s + 1]) {
      ++dead;
    }
  }
  if (inside == 0)
    throw InputError("cmdp", 0, "goal region '" + goal.name + "' holds none of the plan's " +
                                          std::to_string(m.num_states()) +
                                          " states: the stored transitions cannot reach it (plan again with this goal)");
  m.goal = std::move(flags);
  art.scene.goals = {goal};
  RunSettings run;
  run.threads = resolve_threads(threads);
  const double original_plan_s = plan.timing.plan_s;
  const double original_solve_s = plan.timing.solve_s;
  const auto t0 = std::chrono::steady_clock::now();
  const double sampling = plan.timing.sampling_s, transitions = plan.timing.transitions_s;
  solve_plan(art.scene, art.options, plan, run);
  const double resolve_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The plan's cost stays that of the original build; only the solve is new.
  plan.timing.sampling_s = sampling;
  plan.timing.transitions_s = transitions;
  plan.timing.plan_s = original_plan_s - original_solve_s + plan.timing.solve_s;
  return {{"goal", region_json(*art.scene.space, region_to_scene(art.scene, goal))},
          {"goal_states", inside},
          {"dead_end_states", dead},
          {"solve", {{"status", to_string(plan.solution.status)}, {"iterations", plan.solution.iterations}}},
          {"resolve_s", resolve_s},
          {"original_plan_s", original_plan_s},
          {"ratio", original_plan_s > 0 ? resolve_s / original_plan_s : 0.0}};
}

}  // namespace cmdp
