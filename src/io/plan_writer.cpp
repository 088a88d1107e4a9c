// Writing plan files, partial and complete, atomically (docs/artifact-format.md).
#include <filesystem>
#include <sstream>

#include "cmdp/artifact.hpp"
#include "cmdp/parameters.hpp"
#include "io/plan_layout.hpp"

namespace cmdp {
using namespace plan_layout;
namespace {

// Every parameter of the full and composite MDPs (the registry, cmdp/parameters.hpp), by name.
void write_parameters(h5::File& f, const PlanOptions& o) {
  f.ensure_group("/parameters");
  for (const Parameter& p : parameters()) {
    if (!p.in_plan_file()) continue;
    const ParamValue v = p.get(o);
    const char* name = p.name.c_str();
    switch (p.type) {
      case ParamType::Flag: f.set_int("/parameters", name, std::get<bool>(v) ? 1 : 0); break;
      case ParamType::Integer: f.set_int("/parameters", name, std::get<std::int64_t>(v)); break;
      case ParamType::Count: f.set_uint("/parameters", name, std::get<std::uint64_t>(v)); break;
      case ParamType::Real: f.set_double("/parameters", name, std::get<double>(v)); break;
      case ParamType::Choice: f.set_string("/parameters", name, std::get<std::string>(v)); break;
    }
  }
}

// Per goal region its bounds, lo and hi of each coordinate in turn.
void write_goals(h5::File& f, const Scene& scene) {
  const int dim = scene.space->dim();
  std::vector<double> bounds;
  std::string names;
  for (const Region& g : scene.goals) {
    for (int i = 0; i < dim; ++i) bounds.insert(bounds.end(), {g.axis[i].lo, g.axis[i].hi});
    names += (names.empty() ? "" : "\n") + g.name;
  }
  f.write("/goals/bounds", bounds, 2 * static_cast<std::size_t>(dim));
  f.write_text("/goals/names", names);
}

void write_engine(h5::File& f, const EngineInfo& engine) {
  f.ensure_group("/engine");
  f.set_string("/engine", "name", engine.name);
  for (const auto& [name, value] : engine.parameters) f.set_double("/engine", name.c_str(), value);
}

// The parts shared by partial and complete files.
void write_common(h5::File& f, const Scene& scene, const EngineInfo& engine, const PlanOptions& options,
                  const Plan& plan, bool complete) {
  f.set_string("/", "format", kFormat);
  f.set_int("/", "format_version", kArtifactFormatVersion);
  f.set_int("/", "complete", complete ? 1 : 0);
  f.set_string("/", "method", to_string(plan.method));
  f.write_text("/scene/text", scene.text);
  f.set_string("/scene", "source", scene.source);
  f.set_string("/scene", "name", scene.name);
  // The spread planned over, --robust's included (the stored text may lack it).
  if (!scene.robust.empty()) f.set_string("/scene", "robust", scene.robust.text());
  if (!scene.localize.empty()) f.set_string("/scene", "localize", scene.localize.text());  // --localize's too
  write_parameters(f, options);
  write_engine(f, engine);
  write_goals(f, scene);
  f.write("/states", flatten(plan.mdp.states, plan.mdp.state_dim), static_cast<std::size_t>(plan.mdp.state_dim));
  f.write("/goal", plan.mdp.goal);
  f.write("/actions", flatten(plan.mdp.actions, plan.mdp.action_dim), static_cast<std::size_t>(plan.mdp.action_dim));
  f.ensure_group("/provenance");
  f.set_double("/provenance", "sampling_s", plan.timing.sampling_s);
  f.set_uint("/provenance", "sampling_sim_calls", plan.sampling_stats.calls);
  f.set_uint("/provenance", "sampling_engine_calls", plan.sampling_stats.engine_calls);
  f.set_uint("/provenance", "candidates", plan.candidates);
  f.set_uint("/provenance", "accepted_coerced", plan.accepted_coerced);
  f.set_uint("/provenance", "accepted_probe", plan.accepted_probe);
  f.set_uint("/provenance", "decimated", plan.decimated);
}

}  // namespace

void check_plan_output(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw InputError(path, 0,
                     "exists and is not a regular file (a device, directory or pipe): a plan file is written "
                     "beside it and renamed over it, which would replace it");
}

namespace plan_layout {

void write_to_then_rename(const std::string& path, const std::function<void(h5::File&)>& body) {
  check_plan_output(path);
  const std::string tmp = path + ".tmp";
  try {
    h5::File f = h5::File::create(tmp);
    body(f);
    f.close();
  } catch (const InputError& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw InputError(path, 0, "cannot write this file (via " + tmp + "): " + e.reason());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError(path, 0, "cannot replace this file: " + ec.message());
}

}  // namespace plan_layout

void write_partial_plan_file(const std::string& path, const Scene& scene, const EngineInfo& engine,
                             const PlanOptions& options, const Plan& plan) {
  write_to_then_rename(path, [&](h5::File& f) { write_common(f, scene, engine, options, plan, false); });
}

void write_plan_file(const std::string& path, const Scene& scene, const EngineInfo& engine, const PlanOptions& options,
                     const Plan& plan, const Provenance& prov) {
  const Mdp& m = plan.mdp;
  const std::string digest = transitions_digest(m);
  write_to_then_rename(path, [&](h5::File& f) {
    write_common(f, scene, engine, options, plan, true);
    visit_transition_arrays(m, [&](const char* path, const auto& array) { f.write(path, array); });
    f.write("/solution/value", plan.solution.value);
    f.write("/solution/policy", plan.solution.policy);
    f.write("/refined", plan.refined);
    if (!plan.entry.empty()) f.write("/entry", plan.entry);
    if (!plan.refine_successes.empty()) f.write("/refine_successes", plan.refine_successes);
    if (!plan.sizing_stopped.empty()) {
      f.ensure_group("/sizing");
      f.set_string("/sizing", "stopped", plan.sizing_stopped);
      f.write("/sizing/trials", plan.round_trials);
    }
    if (!plan.persistence_failures.empty()) {
      f.write("/persistence/failures", plan.persistence_failures);
      f.write("/persistence/trapped_rows", plan.persistence_trapped);
    }
    f.set_double("/provenance", "refine_s", plan.timing.refine_s);
    f.set_string("/solution", "status", to_string(plan.solution.status));
    f.set_int("/solution", "iterations", plan.solution.iterations);
    f.set_double("/solution", "residual", plan.solution.residual);
    f.set_double("/solution", "gamma", scene.gamma);
    f.set_string("/provenance", "cmdp_version", prov.cmdp_version);
    f.set_string("/provenance", "git_revision", prov.git_revision);
    f.set_int("/provenance", "threads", prov.threads);
    f.set_int("/provenance", "ranks", prov.ranks);
    f.set_uint("/provenance", "resumed_chunks", prov.resumed_chunks);
    f.set_double("/provenance", "transitions_s", plan.timing.transitions_s);
    f.set_double("/provenance", "transitions_compute_s", plan.timing.transitions_compute_s);
    f.set_double("/provenance", "rows_s", plan.timing.rows_s);
    f.set_double("/provenance", "rollouts_s", plan.timing.rollouts_s);
    f.set_double("/provenance", "solve_s", plan.timing.solve_s);
    f.set_double("/provenance", "plan_s", plan.timing.plan_s);
    f.set_uint("/provenance", "sim_calls", plan.stats.calls);
    f.set_uint("/provenance", "engine_calls", plan.stats.engine_calls);
    f.set_uint("/provenance", "surface_points", plan.composite.surface_points);
    f.set_uint("/provenance", "dropped_rows", plan.composite.dropped_rows);
    f.set_string("/provenance", "transitions_digest", digest);
  });
}

std::string build_tag(const Plan& plan, const EngineInfo& engine, const PlanOptions& options) {
  Sha256 h;
  h.add(flatten(plan.mdp.states, plan.mdp.state_dim));
  h.add(plan.mdp.goal);
  h.add(flatten(plan.mdp.actions, plan.mdp.action_dim));
  h.add(std::string(to_string(plan.method)));
  std::ostringstream params;
  params.precision(17);
  for (const Parameter& p : parameters()) {
    if (!p.in_plan_file()) continue;
    const ParamValue v = p.get(options);
    params << p.name << '=' << (p.type == ParamType::Flag ? (std::get<bool>(v) ? "1" : "0") : to_text(v)) << ';';
  }
  params << "engine=" << engine.name << ';';
  for (const auto& [name, value] : engine.parameters) params << name << '=' << value << ';';
  h.add(params.str());
  return h.hex();
}

}  // namespace cmdp
