#include "plan_commands.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cmdp/api/describe.hpp"
#include "cmdp/api/evaluation.hpp"
#include "cmdp/api/plan_files.hpp"
#include "cmdp/artifact.hpp"
#include "cmdp/cluster.hpp"
#include "cmdp/error.hpp"
#include "cmdp/interrupt.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/progress.hpp"
#include "parameter_flags.hpp"

namespace cmdp_app {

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

namespace {

// A build (plan_to_file, resume_plan_file) with Ctrl-C and SIGTERM saving its chunks: what an
// interruption saved and how to resume on stderr, exit code 130.
template <class Build>
int interruptible(const std::string& path, cmdp::RunSettings& run, Build&& build) {
  cmdp::install_stop_handlers();
  run.stop = &cmdp::stop_requested();
  run.cluster = g_cluster;  // the ranks share the candidates and the rows
  try {
    build();
  } catch (const cmdp::BuildInterrupted& e) {
    if (is_root()) std::fprintf(stderr, "\n%s\n", cmdp::interrupted_message(path, e).c_str());
    return 130;
  }
  return 0;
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

}  // namespace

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
    if (!a.run.engine.name.empty())
      throw cmdp::InputError("cmdp", 0, "--resume continues with the engine the plan file records: leave out --engine");
    cmdp::PlanArtifact art = cmdp::read_plan_file(a.resume);
    if (art.complete) {
      std::printf("%s is complete: nothing to resume\n", a.resume.c_str());
      return 0;
    }
    cmdp::RunSettings run;
    run.threads = plan_threads(a.run.settings.threads);
    run.progress = cmdp::Progress::wanted(a.run.quiet);
    if (!a.run.quiet) {
      const cmdp::BuildProgress progress = cmdp::build_progress(a.resume, art);
      std::printf("resuming %s: %zu of %zu chunks saved\n", a.resume.c_str(), progress.saved, progress.total);
    }
    std::size_t loaded = 0;
    const int rc = interruptible(a.resume, run, [&] { loaded = cmdp::resume_plan_file(a.resume, art, run); });
    if (rc != 0) return rc;
    if (!a.run.quiet && loaded) std::printf("resumed: %zu chunks came from the interrupted build\n", loaded);
    const auto engine = cmdp::make_engine(art.scene, art.engine, a.resume);
    const RunReport report = plan_report(art.scene, *engine, art.plan->method, art.options, art.plan.get());
    if (!a.run.quiet) print_plan(report, a.resume);
    print_warnings(report);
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
  cmdp::check_plan_target(r.output);
  const cmdp::Scene scene = planning_scene(r);
  const auto engine = cmdp::make_engine(scene, r.engine);
  std::unique_ptr<cmdp::Plan> plan;
  const int rc = interruptible(r.output, r.settings, [&] {
    plan = cmdp::plan_to_file(r.output, scene, *engine, r.plan, r.method, r.settings);
  });
  if (rc != 0) return rc;
  RunReport report = plan_report(scene, *engine, r.method, r.plan, plan.get());
  report.threads = r.settings.threads;
  if (r.json) std::cout << to_json(report).dump(2) << "\n";
  else if (!r.quiet) print_plan(report, r.output);
  print_warnings(report);
  if (g_cluster && !r.quiet && !r.json) std::printf("cluster: %s\n", g_cluster->report().c_str());
  return 0;
}

cmdp::EvaluateRequest EvaluateArgs::request() const {
  cmdp::EvaluateRequest r;
  r.file = file;
  r.trials = trials;
  if (has_seed) r.seed = seed;
  r.threads = threads;
  r.progress = cmdp::Progress::wanted(quiet);
  r.plot = plot;
  r.perturb = perturb;
  r.localize = localize;
  r.engine = engine;
  return r;
}

int cmd_evaluate(const EvaluateArgs& a) {
  const cmdp::PlanArtifact art = cmdp::read_complete_plan(a.file);
  const RunReport out = cmdp::evaluate_plan(art, a.request());
  if (a.json) std::cout << to_json(out).dump(2) << "\n";
  else print_summary(out);
  print_warnings(out);
  return 0;
}

int cmd_info(const InfoArgs& a) {
  const cmdp::PlanArtifact art = cmdp::read_plan_file(a.file);
  const cmdp::Plan& p = *art.plan;
  const cmdp::Mdp& m = p.mdp;
  const cmdp::PlanOptions& o = art.options;
  const json out = cmdp::describe_plan(art, a.file);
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
  const cmdp::SceneUnits& u = art.scene.units;
  std::printf("units %s, scale %g%s (%s); a unit command moves %g%s/s and turns %g rad/s; dt %g s\n",
              u.length.c_str(), u.scale, u.suffix().c_str(), u.scale_given ? "the scene's" : "the body's largest side",
              u.speed, u.suffix().c_str(), u.angular_speed(), u.seconds(art.scene.physics.dt));
  if (out.contains("parameter_lengths")) {
    std::string lengths;
    for (const auto& [name, value] : out["parameter_lengths"].items()) {
      if (value.get<double>() == 0.0) continue;  // 0: chosen by the planner (decimate_radius)
      char v[48];
      std::snprintf(v, sizeof v, "%g%s", value.get<double>(), u.suffix().c_str());
      lengths += (lengths.empty() ? "" : " ") + name + "=" + v;
    }
    std::printf("planning lengths (parameters x scale) %s\n", lengths.c_str());
  }
  std::string engine_text = art.engine.name;
  for (const auto& [name, value] : art.engine.parameters) {
    char v[32];
    std::snprintf(v, sizeof v, "%g", value);
    engine_text += " " + name + "=" + v;
  }
  std::printf("engine %s\n", engine_text.c_str());
  for (const auto& g : art.scene.goals)
    std::printf("goal %s: %s\n", g.name.c_str(), region_text(*art.scene.space, cmdp::region_to_scene(art.scene, g)).c_str());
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
  if (out.contains("refined_states") && !out["refined_states"].empty())
    std::printf("refinement: states added per round %s; its rollouts reached the goal in %s of %s\n",
                out["refined_states"].dump().c_str(), out["refine_successes"].dump().c_str(),
                out["refine_trials"].dump().c_str());  // per round
  if (out.contains("sizing")) print_sizing(out["sizing"]);
  if (out.contains("entry_states") && !out["entry_states"].empty())
    std::printf("grown where the goal is entered (its rollouts failed): states added per round %s\n",
                out["entry_states"].dump().c_str());
  std::printf("planned in %.1f s with %d threads (%.2fM simulator calls, %.2fM in %s), cmdp %s, revision %s\n",
              p.timing.plan_s, art.provenance.threads, p.stats.calls / 1e6, p.stats.engine_calls / 1e6,
              art.engine.name.c_str(),
              art.provenance.cmdp_version.c_str(), art.provenance.git_revision.c_str());
  std::printf("transitions: %.1f thread-seconds in all (every session of the build)\n", p.timing.transitions_compute_s);
  if (art.provenance.resumed_chunks)
    std::printf("resumed: %zu chunks came from an interrupted build\n", art.provenance.resumed_chunks);
  std::printf("transitions_digest %s\n", art.digest.c_str());
  if (out.contains("warnings")) print_warnings(out["warnings"].get<std::vector<std::string>>());
  std::printf("file size %.1f MB\n", out["file_bytes"].get<double>() / 1e6);
  return 0;
}

int cmd_resolve(const ResolveArgs& a) {
  if (a.output.empty()) throw cmdp::InputError("cmdp", 0, "cmdp resolve needs -o NEW.h5");
  cmdp::PlanArtifact art = cmdp::read_complete_plan(a.file);
  const json result = cmdp::resolve_plan(art, a.goal, a.threads);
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
