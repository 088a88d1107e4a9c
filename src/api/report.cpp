#include "cmdp/api/report.hpp"

#include <cmath>
#include <cstdio>

#include "cmdp/mdp/persistence.hpp"
#include "cmdp/parameters.hpp"

namespace cmdp {
namespace {
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
}  // namespace

PlanSummary summarize(const cmdp::Scene& scene, const cmdp::Plan& p) {
  PlanSummary s;
  s.states = p.mdp.num_states();
  s.goal_states = p.mdp.num_goal_states();
  s.primitive_actions = p.mdp.actions.size();
  s.options = p.mdp.option_target.size();
  s.transitions = p.mdp.num_outcomes();
  s.mdp_bytes = p.mdp.bytes();
  s.stats = p.stats;
  s.timing = p.timing;
  s.status = p.solution.status;
  s.iterations = p.solution.iterations;
  s.residual = p.solution.residual;
  s.surface_points = p.composite.surface_points;
  s.dropped_rows = p.composite.dropped_rows;
  s.accepted_coerced = p.accepted_coerced;
  s.accepted_probe = p.accepted_probe;
  s.decimated = p.decimated;
  s.refined = p.refined;
  s.entry = p.entry;
  s.refine_successes = p.refine_successes;
  s.refine_trials = p.refine_trials;
  s.sizing_stopped = p.sizing_stopped;
  s.round_trials = p.round_trials;
  s.warnings = cmdp::plan_warnings(scene, p);
  s.persistence_failures = p.persistence_failures;
  s.persistence_trapped = p.persistence_trapped;
  s.episodes = p.sarsa.episodes;
  s.learning_successes = p.sarsa.successes;
  s.start_episodes = p.sarsa.start_episodes;
  s.start_successes = p.sarsa.start_successes;
  s.learning_curve = p.sarsa.curve;
  if (cmdp::builds_transitions(p.method)) s.reach = cmdp::goal_reach(p.mdp, p.solution, scene.start);
  return s;
}

RunReport plan_report(const cmdp::Scene& scene, const cmdp::Engine& engine, cmdp::Method method,
                      const cmdp::PlanOptions& options, const cmdp::Plan* plan) {
  RunReport r;
  r.scene = scene.name;
  r.method = method;
  r.options = options;
  r.engine_only = !engine.analytic_free_space();
  r.engine = engine.info().name;
  if (plan) r.robust = scene.robust;
  if (plan && !scene.localize.empty()) {
    r.localize = scene.localize;
    r.localize_candidates = cmdp::localization_grid(scene, scene.localize, scene.source).size();
  }
  for (const auto& g : scene.goals) r.goal_names.push_back(g.name);
  if (plan) r.plan = summarize(scene, *plan);
  return r;
}

json to_json(const cmdp::GoalReach& g) {
  return {{"goal_states", g.goal_states},   {"other_states", g.other_states},
          {"reaching", g.reaching},         {"start_states", g.start_states},
          {"start_reaching", g.start_reaching}, {"targets", g.targets},
          {"targets_reaching", g.targets_reaching}};
}

json to_json(const cmdp::WorldSpread& spread) {
  json out = json::object();
  for (const auto& [key, range] : spread.ranges()) out[key] = {range.lo, range.hi};
  return out;
}

json to_json(const cmdp::Localization& loc, std::size_t candidates) {
  json out = to_json(loc.fixture);
  out["step"] = loc.grid_step();
  out["candidates"] = candidates;
  return out;
}

std::string ranges_text(const cmdp::WorldSpread& spread) {
  std::string out;
  for (const auto& [key, iv] : spread.ranges()) {
    char b[96];
    std::snprintf(b, sizeof b, "%s%s %g to %g", out.empty() ? "" : ", ", key.c_str(), iv.lo, iv.hi);
    out += b;
  }
  return out;
}

json to_json(const RunReport& r) {
  const PlanSummary empty;
  const PlanSummary& p = r.plan ? *r.plan : empty;
  json out;
  if (!r.label.empty()) out["label"] = r.label;
  out["scene"] = r.scene;
  out["method"] = cmdp::to_string(r.method);
  out["seed"] = r.options.seed;
  out["threads"] = r.threads;
  out["num_states"] = p.states;
  out["num_goal_states"] = p.goal_states;
  out["num_primitive_actions"] = p.primitive_actions;
  out["num_options"] = p.options;
  out["sim_calls"] = p.stats.calls;
  out["engine_calls"] = p.stats.engine_calls;
  out["engine"] = r.engine;
  if (!r.evaluation_engine.empty()) out["evaluation_engine"] = r.evaluation_engine;
  out["engine_only"] = r.engine_only;
  out["samples"] = r.plan ? r.options.samples : 0;
  out["samples_per_action"] = r.plan ? r.options.samples_per_action : 0;
  out["num_transitions"] = p.transitions;
  out["mdp_bytes"] = p.mdp_bytes;
  if (r.plan) out["parameters"] = parameters_json(r.options, r.method);
  if (r.plan && r.method == cmdp::Method::Sarsa) {
    json curve = json::array();
    for (const auto& b : p.learning_curve)
      curve.push_back({{"episodes", b.episodes},
                       {"successes", b.successes},
                       {"start_episodes", b.start_episodes},
                       {"start_successes", b.start_successes}});
    out["sarsa"] = {{"budget_sim_calls", p.stats.calls},
                    {"episodes", p.episodes},
                    {"learning_successes", p.learning_successes},
                    {"start_episodes", p.start_episodes},
                    {"start_successes", p.start_successes},
                    {"learning_curve", curve}};
  }
  if (r.plan && r.method == cmdp::Method::Composite) {
    out["num_surface_points"] = p.surface_points;
    out["composite"] = {{"accepted_coerced", p.accepted_coerced},
                        {"accepted_probe", p.accepted_probe},
                        {"decimated", p.decimated},
                        {"dropped_rows", p.dropped_rows},
                        {"refined_states", p.refined},
                        {"entry_states", p.entry},
                        {"refine_successes", p.refine_successes},
                        {"refine_trials", p.round_trials},  // each round's rollouts
                        {"refine_s", p.timing.refine_s}};
    if (const json sizing = sizing_json(p.sizing_stopped, p.refine_successes, p.round_trials, r.options);
        !sizing.is_null())
      out["composite"]["sizing"] = sizing;
    if (!p.persistence_failures.empty())
      out["composite"]["persistence"] = {{"failed_rollouts", p.persistence_failures},
                                         {"scaled_rows", p.persistence_trapped}};
  }
  if (!r.robust.empty()) out["robust"] = to_json(r.robust);
  if (!r.localize.empty()) out["localize"] = to_json(r.localize, r.localize_candidates);
  out["timing"] = {{"sampling_s", p.timing.sampling_s},
                   {"transitions_s", p.timing.transitions_s},
                   {"solve_s", p.timing.solve_s},
                   {"plan_s", p.timing.plan_s}};
  if (r.plan && cmdp::builds_transitions(r.method))
    out["solve"] = {{"status", cmdp::to_string(p.status)}, {"iterations", p.iterations}, {"residual", p.residual}};
  if (r.plan && p.reach) out["reach"] = cmdp::to_json(*p.reach);
  if (r.plan) out["warnings"] = p.warnings;
  if (r.evaluation) {
    const cmdp::Evaluation& ev = r.evaluation->result;
    out["timing"]["evaluate_s"] = r.evaluation->seconds;
    json goals = json::object();
    for (std::size_t g = 0; g < r.goal_names.size() && g < ev.goal_counts.size(); ++g)
      goals[r.goal_names[g]] = ev.goal_counts[g];
    out["evaluation"] = {{"trials", ev.trials},
                         {"seed", r.evaluation->seed},
                         {"successes", ev.successes},
                         {"success_rate", ev.success_rate},
                         {"success_ci95", {ev.ci_lo, ev.ci_hi}},
                         {"mean_steps", number_or_null(ev.mean_steps)},
                         {"median_steps", number_or_null(ev.median_steps)},
                         {"goal_counts", goals},
                         {"feedback_searches", ev.searches},
                         {"late_steps", ev.late_steps},
                         {"late_successes", ev.late_successes}};
  }
  if (r.perturbation) {
    const cmdp::Perturbation& q = *r.perturbation;
    json p = json::object();
    if (q.friction) p["friction"] = *q.friction;
    if (q.shift.x != 0.0 || q.shift.y != 0.0) p["shift"] = {q.shift.x, q.shift.y};
    if (q.rotate != 0.0) p["rotate"] = q.rotate;
    if (q.body_scale != 1.0) p["body_scale"] = q.body_scale;
    if (q.sigma) p["sigma"] = *q.sigma;
    if (q.noise) p["noise"] = *q.noise;
    if (q.nu) p["nu"] = *q.nu;
    if (q.contact_sigma) p["contact_sigma"] = *q.contact_sigma;
    if (q.bias) p["bias"] = *q.bias;
    if (q.substeps) p["substeps"] = *q.substeps;
    if (q.step_budget) p["step_budget"] = *q.step_budget;
    out["perturbation"] = p;
  }
  if (r.waypoint) {
    const cmdp::WaypointPlan& w = *r.waypoint;
    const cmdp::StateSpace& space = *w.space;
    json pose, goal, approach = json::array();
    for (int i = 0; i < space.dim(); ++i) {
      pose[space.axis_name(i)] = w.waypoint[i];
      goal[space.axis_name(i)] = w.goal[i];
    }
    for (int i = 0; i < space.twist_dim(); ++i) approach.push_back(w.approach[i]);
    out["waypoint"] = {{"pose", pose},          {"goal", goal},
                       {"approach", approach},  {"arrive", w.arrive},
                       {"retry_after", w.retry_after}, {"progress", w.progress}};
  }
  if (!r.plot.empty()) out["plot"] = r.plot;
  if (!r.rollout_plot.empty()) out["rollout_plot"] = r.rollout_plot;
  if (!r.learning_plot.empty()) out["learning_plot"] = r.learning_plot;
  if (!r.plan_file.empty()) out["plan_file"] = r.plan_file;
  return out;
}

json parameters_json(const PlanOptions& o, Method method) {
  json out = json::object();
  for (const Parameter& p : parameters()) {
    if (!p.applies_to(method)) continue;
    const ParamValue v = p.get(o);
    if (to_text(p, v) == "auto") out[p.name] = "auto";
    else std::visit([&](const auto& x) { out[p.name] = x; }, v);
  }
  return out;
}

json sizing_json(const std::string& stopped, const std::vector<std::uint64_t>& successes,
                 const std::vector<std::uint64_t>& round_trials, const PlanOptions& o) {
  if (stopped.empty() || successes.empty() || round_trials.size() != successes.size()) return nullptr;
  double lo = 0.0, hi = 0.0;
  const std::uint64_t reached = successes.back(), trials = round_trials.back();
  wilson95(static_cast<int>(reached), static_cast<int>(trials), lo, hi);
  return {{"rounds", successes.size()},
          {"stopped", stopped},
          {"trials_per_round", round_trials},
          {"trials", trials},
          {"successes", reached},
          {"estimate", trials ? static_cast<double>(reached) / static_cast<double>(trials) : 0.0},
          {"ci", {lo, hi}},
          {"target", o.composite.target_success},
          {"samples", o.samples},
          {"samples_per_action", o.samples_per_action}};
}

json parameter_lengths_json(const PlanOptions& o, Method method, const SceneUnits& units) {
  json out = json::object();
  for (const Parameter& p : parameters())
    if (p.applies_to(method) && p.length) {
      const ParamValue v = p.get(o);
      if (const double* d = std::get_if<double>(&v)) out[p.name] = units.to_scene(*d);
    }
  return out;
}

json units_json(const Scene& s) {
  json out = {{"length", s.units.length},
              {"scale", s.units.scale},
              {"scale_from", s.units.scale_given ? "scene" : "body"},
              {"speed", s.units.speed},
              {"angular_speed", s.units.angular_speed()},
              {"dt_s", s.units.seconds(s.physics.dt)}};
  if (s.units.clearance > 0) out["clearance"] = s.units.to_scene(s.units.clearance);
  return out;
}

json region_json(const StateSpace& space, const Region& r) {
  json out = {{"name", r.name}};
  for (int i = 0; i < space.dim(); ++i) out[space.axis_name(i)] = {r.axis[i].lo, r.axis[i].hi};
  return out;
}

json noise_json(const NoiseSpec& n) {
  json out = {{"model", n.model}, {"sigma", n.sigma}};
  if (n.model == "student_t") out["nu"] = n.nu;
  if (n.model == "contact_gaussian") {
    out["contact_sigma"] = n.contact_sigma;
    out["contact_distance"] = n.contact_distance;
  }
  if (n.model == "biased_gaussian") out["bias"] = n.bias;
  return out;
}

}  // namespace cmdp
