#include "plan_commands.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cmdp/artifact.hpp"
#include "cmdp/cluster.hpp"
#include "cmdp/error.hpp"
#include "cmdp/interrupt.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/progress.hpp"
#include "parameter_flags.hpp"

namespace cmdp_app {
namespace {

// Chunks of a transition build (as build_rows splits it).
std::size_t chunk_count(std::size_t states, std::size_t chunk_states) { return (states + chunk_states - 1) / chunk_states; }

std::size_t saved_chunks(const std::string& plan_path) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(plan_path + ".parts", ec))
    if (e.path().extension() == ".h5" && e.path().filename().string().rfind("chunk-", 0) == 0) ++n;  // stage 0
  return n;
}

// build_plan_file, saying on stderr what an interruption saved and how to resume (exit code 130).
int build_and_write(const std::string& path, const cmdp::Scene& scene, const cmdp::Engine& engine,
                    const cmdp::PlanOptions& opt, cmdp::RunSettings run, cmdp::Plan& plan, bool quiet) {
  cmdp::install_stop_handlers();
  run.stop = &cmdp::stop_requested();
  std::size_t loaded = 0;
  try {
    loaded = build_plan_file(path, scene, engine, opt, run, plan);
  } catch (const cmdp::BuildInterrupted& e) {
    if (is_root()) std::fprintf(stderr, "\n%s\n", interrupted_message(path, e).c_str());
    return 130;
  }
  if (!quiet && loaded) std::printf("resumed: %zu chunks came from the interrupted build\n", loaded);
  return 0;
}

// {"name": ..., axis: [lo, hi], ...} over the space's axes.
json region_json(const cmdp::StateSpace& space, const cmdp::Region& r) {
  json out = {{"name", r.name}};
  for (int i = 0; i < space.dim(); ++i) out[space.axis_name(i)] = {r.axis[i].lo, r.axis[i].hi};
  return out;
}

// "x [lo, hi], y [lo, hi], ..."
std::string region_text(const cmdp::StateSpace& space, const cmdp::Region& r) {
  std::string out;
  char buf[96];
  for (int i = 0; i < space.dim(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%s [%g, %g]", i ? ", " : "", space.axis_name(i), r.axis[i].lo, r.axis[i].hi);
    out += buf;
  }
  return out;
}

// "x0,x1,y0,y1,t0,t1" (lo, hi per axis of the space) -> a region, or false if `text` is not that.
bool parse_region(const cmdp::StateSpace& space, const std::string& text, cmdp::Region& out) {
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
  for (int i = 0; i < space.dim(); ++i) out.axis[i] = {v[2 * i], v[2 * i + 1]};
  return true;
}

}  // namespace

namespace {
cmdp::Cluster* g_cluster = nullptr;
int g_local_ranks = 1;
}  // namespace

void set_cluster(cmdp::Cluster* c, int local_ranks) {
  g_cluster = c;
  g_local_ranks = std::max(1, local_ranks);
}
cmdp::Cluster* cluster() { return g_cluster; }
bool is_root() { return !g_cluster || g_cluster->rank() == 0; }

std::size_t build_plan_file(const std::string& path, const cmdp::Scene& scene, const cmdp::Engine& engine,
                            const cmdp::PlanOptions& opt, cmdp::RunSettings run, cmdp::Plan& plan) {
  run.cluster = g_cluster;
  if (!is_root()) {  // simulates its share; rank 0 keeps the journal and writes the file
    run.journal = nullptr;
    cmdp::finish_plan(scene, engine, opt, plan, run);
    return 0;
  }
  cmdp::ChunkDirectory journal(path, cmdp::build_tag(plan, engine.info(), opt));
  run.journal = &journal;
  cmdp::finish_plan(scene, engine, opt, plan, run);
  cmdp::Provenance prov = provenance(run.threads);
  prov.ranks = g_cluster ? g_cluster->size() : 1;
  prov.resumed_chunks = journal.loaded();
  cmdp::write_plan_file(path, scene, engine.info(), opt, plan, prov);
  journal.remove_all();
  return prov.resumed_chunks;
}

std::string interrupted_message(const std::string& path, const cmdp::BuildInterrupted& e) {
  const std::string stage = e.stage ? " (refinement round " + std::to_string(e.stage) + ")" : "";
  return "interrupted: " + std::to_string(e.saved_chunks) + " of " + std::to_string(e.total_chunks) +
         " chunks of transitions" + stage + " are saved in " + path + ".parts\nresume with: cmdp plan --resume " + path;
}

void check_plan_target(const std::string& path) {
  check_output_directory(path);
  cmdp::check_plan_output(path);
  if (!std::filesystem::exists(path)) return;
  bool partial = false;
  try {
    partial = !cmdp::read_plan_file(path).complete;
  } catch (const cmdp::InputError&) {
    // not a plan (or damaged): overwritten like any output file
  }
  if (partial)
    throw cmdp::InputError(path, 0,
                           "holds an unfinished build: resume it with 'cmdp plan --resume " + path +
                               "', or delete it and " + path + ".parts to start over");
}

cmdp::PlanArtifact read_complete(const std::string& path) {
  cmdp::PlanArtifact a = cmdp::read_plan_file(path);
  if (!a.complete)
    throw cmdp::InputError(path, 0,
                           "this plan is unfinished (its transition build was interrupted): run 'cmdp plan --resume " +
                               path + "' first");
  return a;
}


// Threads per rank: 0 shares the node's cores among the ranks on it.
int plan_threads(int requested) {
  if (requested > 0 || !g_cluster) return cmdp::resolve_threads(requested);
  return std::max(1, cmdp::resolve_threads(0) / g_local_ranks);
}

int cmd_plan(PlanArgs a) {
  if (!is_root()) a.run.quiet = true;
  if (!a.resume.empty()) {
    if (!a.run.output.empty() && a.run.output != a.resume)
      throw cmdp::InputError("cmdp", 0, "--resume continues the build in place: leave out -o");
    if (!a.run.robust.empty())
      throw cmdp::InputError("cmdp", 0, "--resume continues with the spread the plan file records: leave out --robust");
    if (!a.run.localize.empty())
      throw cmdp::InputError("cmdp", 0, "--resume continues with the localization the plan file records: leave out --localize");
    cmdp::PlanArtifact art = cmdp::read_plan_file(a.resume);
    if (art.complete) {
      std::printf("%s is complete: nothing to resume\n", a.resume.c_str());
      return 0;
    }
    cmdp::RunSettings run;
    run.threads = plan_threads(a.run.settings.threads);
    run.progress = cmdp::Progress::wanted(a.run.quiet);
    if (!a.run.quiet)
      std::printf("resuming %s: %zu of %zu chunks saved\n", a.resume.c_str(), saved_chunks(a.resume), chunk_count(art.plan->mdp.num_states(), art.options.chunk_states));
    const auto engine = cmdp::make_engine(art.scene, art.engine, a.resume);
    const int rc = build_and_write(a.resume, art.scene, *engine, art.options, run, *art.plan, a.run.quiet);
    if (rc != 0) return rc;
    if (!a.run.quiet)
      print_plan(plan_report(art.scene, *engine, art.plan->method, art.options, art.plan.get()), a.resume);
    if (g_cluster && !a.run.quiet) std::printf("cluster: %s\n", g_cluster->report().c_str());
    return 0;
  }
  RunArgs& r = a.run;
  if (r.output.empty()) throw cmdp::InputError("cmdp", 0, "cmdp plan needs -o PLAN.h5 (or --resume PLAN.h5)");
  if (!cmdp::builds_transitions(r.method))
    throw cmdp::InputError("cmdp", 0, std::string("cmdp plan makes full or composite plans, got --method ") +
                                          cmdp::to_string(r.method));
  r.settings.threads = plan_threads(r.settings.threads);
  prepare(r);
  check_plan_target(r.output);
  std::error_code ec;
  if (is_root()) std::filesystem::remove_all(r.output + ".parts", ec);  // chunks of an older, overwritten plan
  const cmdp::Scene scene = planning_scene(r);
  const auto engine = cmdp::make_engine(scene, r.engine);
  r.settings.cluster = g_cluster;  // the ranks share the candidates too
  auto plan = cmdp::sample_plan(scene, *engine, r.plan, r.method, r.settings);
  if (is_root()) cmdp::write_partial_plan_file(r.output, scene, engine->info(), r.plan, *plan);
  const int rc = build_and_write(r.output, scene, *engine, r.plan, r.settings, *plan, r.quiet);
  if (rc != 0) return rc;
  RunReport report = plan_report(scene, *engine, r.method, r.plan, plan.get());
  report.threads = r.settings.threads;
  if (r.json) std::cout << to_json(report).dump(2) << "\n";
  else if (!r.quiet) print_plan(report, r.output);
  if (g_cluster && !r.quiet && !r.json) std::printf("cluster: %s\n", g_cluster->report().c_str());
  return 0;
}

RunReport evaluate_plan(const cmdp::PlanArtifact& art, const EvaluateArgs& a) {
  if (a.trials < 1) throw cmdp::InputError("cmdp", 0, "--trials must be at least 1");
  const cmdp::Plan& plan = *art.plan;
  cmdp::Scene believed = art.scene;  // what the executor believes, with --localize's ranges if given
  if (!a.localize.empty()) set_localization(believed, a.localize);
  const cmdp::Scene& scene = believed;
  const auto engine = cmdp::make_engine(scene, art.engine, a.file);
  RunReport out = plan_report(scene, *engine, plan.method, art.options, &plan);
  out.threads = art.provenance.threads;
  // The executor believes the plan's scene; the trials run in `world` (the same unless perturbed).
  out.perturbation = parse_perturb(a.perturb);
  const cmdp::Scene world = evaluation_world(scene, out.perturbation);
  std::unique_ptr<cmdp::Engine> world_engine;  // the plan's engine in a changed world, or another engine
  if (!a.engine.empty()) {
    cmdp::EngineOptions other;
    other.name = a.engine;
    other.analytic_free_space = engine->analytic_free_space();
    world_engine = cmdp::make_engine(world, other);
    out.evaluation_engine = world_engine->info().name;
  } else if (out.perturbation) {
    world_engine = cmdp::make_engine(world, art.engine, a.file);
  }
  out.plan_file = a.file;
  EvalArgs e;
  e.trials = a.trials;
  e.seed = a.has_seed ? a.seed : art.options.seed;
  e.threads = cmdp::resolve_threads(a.threads);
  e.progress = cmdp::Progress::wanted(a.quiet);
  e.plot = a.plot;
  add_evaluation(out, world, world_engine ? *world_engine : *engine,
                 [&] { return cmdp::make_executor(scene, *engine, plan); }, &plan, e);
  return out;
}

int cmd_evaluate(const EvaluateArgs& a) {
  const cmdp::PlanArtifact art = read_complete(a.file);
  const RunReport out = evaluate_plan(art, a);
  if (a.json) std::cout << to_json(out).dump(2) << "\n";
  else print_summary(out);
  return 0;
}

int cmd_info(const InfoArgs& a) {
  const cmdp::PlanArtifact art = cmdp::read_plan_file(a.file);
  const cmdp::Plan& p = *art.plan;
  const cmdp::Mdp& m = p.mdp;
  json out;
  out["file"] = a.file;
  out["file_bytes"] = std::filesystem::file_size(a.file);
  out["format_version"] = art.format_version;
  out["complete"] = art.complete;
  out["method"] = cmdp::to_string(p.method);
  out["scene"] = art.scene.name;
  out["scene_source"] = art.scene.source;
  json goals = json::array();
  for (const auto& g : art.scene.goals)
    goals.push_back(region_json(*art.scene.space, g));
  out["goals"] = goals;
  const cmdp::NoiseSpec& noise = art.scene.noise;
  out["noise"] = {{"model", noise.model}, {"sigma", noise.sigma}};
  if (!art.scene.robust.empty()) out["robust"] = to_json(art.scene.robust);
  if (!art.scene.localize.empty())
    out["localize"] = to_json(art.scene.localize, cmdp::localization_grid(art.scene, art.scene.localize, a.file).size());
  if (!p.persistence_failures.empty())
    out["persistence"] = {{"failed_rollouts", p.persistence_failures}, {"scaled_rows", p.persistence_trapped}};
  if (noise.model == "student_t") out["noise"]["nu"] = noise.nu;
  if (noise.model == "contact_gaussian") {
    out["noise"]["contact_sigma"] = noise.contact_sigma;
    out["noise"]["contact_distance"] = noise.contact_distance;
  }
  out["num_states"] = m.num_states();
  out["num_goal_states"] = m.num_goal_states();
  out["num_primitive_actions"] = m.actions.size();
  const cmdp::PlanOptions& o = art.options;
  out["parameters"] = parameters_json(o, p.method);
  json engine = {{"name", art.engine.name}};
  for (const auto& [name, value] : art.engine.parameters) engine[name] = value;
  out["engine"] = engine;
  if (!art.complete) {
    out["chunks_saved"] = saved_chunks(a.file);
    out["chunks_total"] = chunk_count(art.plan->mdp.num_states(), art.options.chunk_states);
    out["resume"] = "cmdp plan --resume " + a.file;
  } else {
    out["num_options"] = m.option_target.size();
    out["num_rows"] = m.num_rows();
    out["num_transitions"] = m.num_outcomes();
    out["num_surface_points"] = p.composite.surface_points;
    out["solve"] = {{"status", cmdp::to_string(p.solution.status)},
                    {"iterations", p.solution.iterations},
                    {"residual", p.solution.residual}};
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
  if (a.json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("%s: cmdp plan, format %d, %s\n", a.file.c_str(), art.format_version,
              art.complete ? "complete" : "UNFINISHED");
  std::printf("scene %s (%s), method %s\n", art.scene.name.c_str(), art.scene.source.c_str(),
              cmdp::to_string(p.method));
  std::string params;
  for (const auto& [name, value] : out["parameters"].items())
    params += (params.empty() ? "" : " ") + name + "=" + (value.is_string() ? value.get<std::string>() : value.dump());
  std::printf("parameters %s\n", params.c_str());
  std::string engine_text = art.engine.name;
  for (const auto& [name, value] : art.engine.parameters) {
    char v[32];
    std::snprintf(v, sizeof v, "%g", value);
    engine_text += " " + name + "=" + v;
  }
  std::printf("engine %s\n", engine_text.c_str());
  for (const auto& g : art.scene.goals)
    std::printf("goal %s: %s\n", g.name.c_str(), region_text(*art.scene.space, g).c_str());
  std::printf("noise %s\n", out["noise"].dump().c_str());
  if (!art.scene.robust.empty()) std::printf("robust %s\n", out["robust"].dump().c_str());
  if (out.contains("localize")) std::printf("localize %s\n", out["localize"].dump().c_str());
  if (out.contains("persistence")) std::printf("persistence rounds %s\n", out["persistence"].dump().c_str());
  std::printf("%zu states (%zu in the goal), %zu primitive actions, %d outcomes per action\n", m.num_states(),
              m.num_goal_states(), m.actions.size(), o.samples_per_action);
  if (!art.complete) {
    std::printf("transitions: %zu of %zu chunks saved; resume with: cmdp plan --resume %s\n",
                out["chunks_saved"].get<std::size_t>(), out["chunks_total"].get<std::size_t>(), a.file.c_str());
    return 0;
  }
  std::printf("%zu options, %zu rows, %zu transitions; value iteration %s after %d iterations\n", m.option_target.size(),
              m.num_rows(), m.num_outcomes(), cmdp::to_string(p.solution.status), p.solution.iterations);
  std::printf("planned in %.1f s with %d threads (%.2fM simulator calls, %.2fM in %s), cmdp %s, revision %s\n",
              p.timing.plan_s, art.provenance.threads, p.stats.calls / 1e6, p.stats.engine_calls / 1e6,
              art.engine.name.c_str(),
              art.provenance.cmdp_version.c_str(), art.provenance.git_revision.c_str());
  std::printf("transitions: %.1f thread-seconds in all (every session of the build)\n", p.timing.transitions_compute_s);
  if (art.provenance.resumed_chunks)
    std::printf("resumed: %zu chunks came from an interrupted build\n", art.provenance.resumed_chunks);
  std::printf("transitions_digest %s\n", art.digest.c_str());
  std::printf("file size %.1f MB\n", out["file_bytes"].get<double>() / 1e6);
  return 0;
}

json resolve_plan(cmdp::PlanArtifact& art, const std::string& goal_text, int threads) {
  cmdp::Plan& plan = *art.plan;
  cmdp::Mdp& m = plan.mdp;
  // The goal: a region of the scene file by name, or six numbers.
  cmdp::Region goal;
  if (!parse_region(*art.scene.space, goal_text, goal)) {
    const cmdp::Scene original = cmdp::parse_scene(art.scene.text, art.scene.source);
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
      throw cmdp::InputError("cmdp", 0, "--goal '" + goal_text + "' is neither a goal region of scene " + original.name +
                                            " (" + names + ") nor six numbers x0,x1,y0,y1,theta0,theta1");
  }
  for (int i = 0; i < goal.dim; ++i)
    if (goal.axis[i].lo > goal.axis[i].hi)
      throw cmdp::InputError("cmdp", 0, "--goal: each lower bound must not exceed its upper bound");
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
    throw cmdp::InputError("cmdp", 0, "goal region '" + goal.name + "' holds none of the plan's " +
                                          std::to_string(m.num_states()) +
                                          " states: the stored transitions cannot reach it (plan again with this goal)");
  m.goal = std::move(flags);
  art.scene.goals = {goal};
  cmdp::RunSettings run;
  run.threads = cmdp::resolve_threads(threads);
  const double original_plan_s = plan.timing.plan_s;
  const double original_solve_s = plan.timing.solve_s;
  const auto t0 = std::chrono::steady_clock::now();
  const double sampling = plan.timing.sampling_s, transitions = plan.timing.transitions_s;
  cmdp::solve_plan(art.scene, art.options, plan, run);
  const double resolve_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The plan's cost stays that of the original build; only the solve is new.
  plan.timing.sampling_s = sampling;
  plan.timing.transitions_s = transitions;
  plan.timing.plan_s = original_plan_s - original_solve_s + plan.timing.solve_s;
  return {{"goal", region_json(*art.scene.space, goal)},
          {"goal_states", inside},
          {"dead_end_states", dead},
          {"solve", {{"status", cmdp::to_string(plan.solution.status)}, {"iterations", plan.solution.iterations}}},
          {"resolve_s", resolve_s},
          {"original_plan_s", original_plan_s},
          {"ratio", original_plan_s > 0 ? resolve_s / original_plan_s : 0.0}};
}

int cmd_resolve(const ResolveArgs& a) {
  if (a.output.empty()) throw cmdp::InputError("cmdp", 0, "cmdp resolve needs -o NEW.h5");
  cmdp::PlanArtifact art = read_complete(a.file);
  const json result = resolve_plan(art, a.goal, a.threads);
  if (const std::size_t dead = result["dead_end_states"]; dead)
    std::fprintf(stderr,
                 "note: %zu states of the old goal have no stored actions (planned without --goal-rows); they are "
                 "dead ends for the new goal\n",
                 dead);
  cmdp::write_plan_file(a.output, art.scene, art.engine, art.options, *art.plan, art.provenance);
  json out = {{"file", a.output}, {"from", a.file}};
  out.update(result);
  const cmdp::Plan& plan = *art.plan;
  if (a.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("resolved %s for goal %s (%zu states inside): value iteration %s after %d iterations\n", a.file.c_str(),
                art.scene.goals[0].name.c_str(), out["goal_states"].get<std::size_t>(), cmdp::to_string(plan.solution.status),
                plan.solution.iterations);
    std::printf("resolve %.3f s against the original plan's %.1f s (%.2f%%), no new simulation\n",
                out["resolve_s"].get<double>(), out["original_plan_s"].get<double>(), 100.0 * out["ratio"].get<double>());
    std::printf("plan file: %s\n", a.output.c_str());
  }
  return 0;
}

}  // namespace cmdp_app
