#include "cmdp/artifact.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "cmdp/eval/perturbation.hpp"
#include "cmdp/parameters.hpp"
#include "cmdp/policy/composite_executor.hpp"
#include "io/hdf5_file.hpp"

namespace cmdp {
namespace {

constexpr const char* kFormat = "cmdp-plan";
constexpr const char* kChunkFormat = "cmdp-plan-chunk";

// The option targets and the CSR arrays, with their dataset paths, once: written, read and digested
// in this order (Mdp or const Mdp).
template <class M, class Visitor>
void visit_transition_arrays(M& m, Visitor&& v) {
  v("/options/target", m.option_target);
  v("/transitions/state_rows", m.state_rows);
  v("/transitions/row_action", m.row_action);
  v("/transitions/row_outcomes", m.row_outcomes);
  v("/transitions/next", m.next);
  v("/transitions/prob", m.prob);
  v("/transitions/tau", m.tau);
}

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

// Each value checked against the registry as it is read: a damaged file fails naming the parameter.
PlanOptions read_parameters(const h5::File& f) {
  PlanOptions o;
  for (const Parameter& p : parameters()) {
    if (!p.in_plan_file()) continue;
    const char* name = p.name.c_str();
    try {
      switch (p.type) {
        case ParamType::Flag: {
          const std::int64_t b = f.get_int("/parameters", name);
          if (b != 0 && b != 1) throw std::invalid_argument("must be 0 or 1, got " + std::to_string(b));
          set_parameter(o, p, b == 1);
          break;
        }
        case ParamType::Integer: set_parameter(o, p, f.get_int("/parameters", name)); break;
        case ParamType::Count: set_parameter(o, p, f.get_uint("/parameters", name)); break;
        case ParamType::Real: set_parameter(o, p, f.get_double("/parameters", name)); break;
        case ParamType::Choice: set_parameter(o, p, f.get_string("/parameters", name)); break;
      }
    } catch (const std::invalid_argument& e) {
      f.fail(std::string("parameter ") + name + " out of range: it " + e.what());
    }
  }
  return o;
}

// The first `dim` coordinates of each value, one row each (the layout of /states, /actions and
// the digests).
template <class Value>
std::vector<double> flatten(const std::vector<Value>& values, int dim) {
  if (dim < 1 && !values.empty()) throw std::logic_error("flatten: the dimension of the values is not set");
  std::vector<double> out;
  out.reserve(values.size() * static_cast<std::size_t>(std::max(dim, 0)));
  for (const Value& v : values)
    for (int i = 0; i < dim; ++i) out.push_back(v[i]);
  return out;
}

template <class Value>
std::vector<Value> unflatten(const std::vector<double>& flat, std::size_t n, int dim) {
  std::vector<Value> out(n);
  for (std::size_t k = 0; k < n; ++k)
    for (int i = 0; i < dim; ++i) out[k][i] = flat[k * static_cast<std::size_t>(dim) + static_cast<std::size_t>(i)];
  return out;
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

std::vector<Region> read_goals(const h5::File& f, const StateSpace& space) {
  const int dim = space.dim();
  const std::size_t width = 2 * static_cast<std::size_t>(dim);
  std::vector<double> bounds;
  const std::size_t G = f.read("/goals/bounds", bounds, width);
  std::vector<std::string> names;
  std::stringstream ss(f.read_text("/goals/names"));
  for (std::string line; std::getline(ss, line);) names.push_back(line);
  if (names.size() != G || G == 0) f.fail("/goals: " + std::to_string(G) + " regions but " + std::to_string(names.size()) + " names");
  std::vector<Region> goals(G);
  for (std::size_t g = 0; g < G; ++g) {
    const double* b = &bounds[width * g];
    goals[g] = space.region(names[g]);
    for (int i = 0; i < dim; ++i) {
      const double lo = b[2 * i], hi = b[2 * i + 1];
      if (!std::isfinite(lo) || !std::isfinite(hi)) f.fail("/goals/bounds holds a number that is not finite");
      if (lo > hi) f.fail("goal region '" + names[g] + "' has a lower bound above its upper bound");
      goals[g].axis[i] = {lo, hi};
    }
  }
  return goals;
}

void write_engine(h5::File& f, const EngineInfo& engine) {
  f.ensure_group("/engine");
  f.set_string("/engine", "name", engine.name);
  for (const auto& [name, value] : engine.parameters) f.set_double("/engine", name.c_str(), value);
}

EngineInfo read_engine(const h5::File& f) {
  EngineInfo e;
  e.name = f.get_string("/engine", "name");
  for (const std::string& name : f.attribute_names("/engine"))
    if (name != "name") e.parameters.emplace_back(name, f.get_double("/engine", name.c_str()));
  return e;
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

namespace {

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

class Sha256 {
 public:
  Sha256() : ctx_(EVP_MD_CTX_new()) { EVP_DigestInit_ex(ctx_, EVP_sha256(), nullptr); }
  ~Sha256() { EVP_MD_CTX_free(ctx_); }
  template <class T>
  void add(const std::vector<T>& v) {
    const std::uint64_t n = v.size() * sizeof(T);
    EVP_DigestUpdate(ctx_, &n, sizeof n);  // length first: arrays cannot run into each other
    if (n) EVP_DigestUpdate(ctx_, v.data(), n);
  }
  void add(const std::string& s) { add(std::vector<char>(s.begin(), s.end())); }
  std::string hex() {
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int len = 0;
    EVP_DigestFinal_ex(ctx_, md, &len);
    std::string out;
    char buf[3];
    for (unsigned i = 0; i < len; ++i) {
      std::snprintf(buf, sizeof buf, "%02x", md[i]);
      out += buf;
    }
    return out;
  }

 private:
  EVP_MD_CTX* ctx_;
};

void check_solution(const h5::File& f, const Mdp& mdp, const Solution& sol) {
  const std::size_t S = mdp.num_states();
  if (sol.value.size() != S || sol.policy.size() != S)
    f.fail("/solution: value and policy must have one entry per state (" + std::to_string(S) + ")");
  for (std::size_t s = 0; s < S; ++s) {
    if (!std::isfinite(sol.value[s]) || sol.value[s] < 0.0 || sol.value[s] > 1.0 + 1e-9)
      f.fail("/solution/value of state " + std::to_string(s) + " is out of [0, 1]");
    const std::int64_t r = sol.policy[s];
    if (r != -1 && (r < static_cast<std::int64_t>(mdp.state_rows[s]) || r >= static_cast<std::int64_t>(mdp.state_rows[s + 1])))
      f.fail("/solution/policy of state " + std::to_string(s) + " names row " + std::to_string(r) +
             ", which is not one of its rows");
  }
}

}  // namespace

std::string transitions_digest(const Mdp& mdp) {
  Sha256 h;
  h.add(flatten(mdp.states, mdp.state_dim));
  h.add(flatten(mdp.actions, mdp.action_dim));
  visit_transition_arrays(mdp, [&](const char*, const auto& array) { h.add(array); });
  return h.hex();
}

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
    f.set_uint("/provenance", "resumed_chunks", prov.resumed_chunks);
    f.set_double("/provenance", "transitions_s", plan.timing.transitions_s);
    f.set_double("/provenance", "transitions_compute_s", plan.timing.transitions_compute_s);
    f.set_double("/provenance", "solve_s", plan.timing.solve_s);
    f.set_double("/provenance", "plan_s", plan.timing.plan_s);
    f.set_uint("/provenance", "sim_calls", plan.stats.calls);
    f.set_uint("/provenance", "engine_calls", plan.stats.engine_calls);
    f.set_uint("/provenance", "surface_points", plan.composite.surface_points);
    f.set_uint("/provenance", "dropped_rows", plan.composite.dropped_rows);
    f.set_string("/provenance", "transitions_digest", digest);
  });
}

PlanArtifact read_plan_file(const std::string& path) {
  const h5::File f = h5::File::open(path);
  if (!f.has("/", "format") || f.get_string("/", "format") != kFormat)
    f.fail("an HDF5 file but not a cmdp plan (no format = \"cmdp-plan\" attribute on /)");
  const std::int64_t version = f.get_int("/", "format_version");
  if (version != kArtifactFormatVersion && version != 4)
    f.fail("format version " + std::to_string(version) + " is not supported (this cmdp reads version " +
           std::to_string(kArtifactFormatVersion) + ")");

  PlanArtifact a;
  a.format_version = static_cast<int>(version);
  a.complete = f.get_int("/", "complete") != 0;
  const std::string method_name = f.get_string("/", "method");
  const std::optional<Method> method = parse_method(method_name);
  if (!method || !builds_transitions(*method))
    f.fail("method '" + method_name + "' is not one that writes plan files (full, composite)");
  const std::string scene_source = f.get_string("/scene", "source");
  try {
    a.scene = parse_scene(f.read_text("/scene/text"), scene_source);
  } catch (const InputError& e) {
    f.fail(std::string("the stored scene does not parse: ") + e.what());
  }
  if (f.has("/scene", "robust")) {
    std::vector<std::string> items;
    const std::string text = f.get_string("/scene", "robust");
    for (std::size_t at = 0; at <= text.size();) {
      const std::size_t semi = std::min(text.find(';', at), text.size());
      items.push_back(text.substr(at, semi - at));
      at = semi + 1;
    }
    try {
      a.scene.robust = parse_world_spread(items, "/scene robust");
    } catch (const InputError& e) {
      f.fail(std::string("the stored world spread does not parse: ") + e.what());
    }
  }
  a.scene.goals = read_goals(f, *a.scene.space);
  a.options = read_parameters(f);
  a.engine = read_engine(f);

  a.plan = std::make_unique<Plan>();
  Plan& p = *a.plan;
  p.method = *method;
  Mdp& m = p.mdp;
  std::vector<double> flat;
  m.state_dim = a.scene.space->dim();
  m.action_dim = a.scene.space->twist_dim();
  const std::size_t S = f.read("/states", flat, static_cast<std::size_t>(m.state_dim));
  m.states = unflatten<Pose>(flat, S, m.state_dim);
  for (double v : flat)
    if (!std::isfinite(v)) f.fail("/states holds a number that is not finite");
  if (f.read("/goal", m.goal) != S) f.fail("/goal must have one entry per state (" + std::to_string(S) + ")");
  for (std::int32_t g : m.goal)
    if (g < -1 || g >= static_cast<std::int32_t>(a.scene.goals.size())) f.fail("/goal names a goal region that does not exist");
  const std::size_t A = f.read("/actions", flat, static_cast<std::size_t>(m.action_dim));
  if (A == 0) f.fail("/actions is empty");
  m.actions = unflatten<Twist>(flat, A, m.action_dim);

  p.timing.sampling_s = f.get_double("/provenance", "sampling_s");
  p.sampling_stats = {f.get_uint("/provenance", "sampling_sim_calls"), f.get_uint("/provenance", "sampling_engine_calls")};
  p.stats = p.sampling_stats;
  p.candidates = f.get_uint("/provenance", "candidates");
  p.accepted_coerced = f.get_uint("/provenance", "accepted_coerced");
  p.accepted_probe = f.get_uint("/provenance", "accepted_probe");
  p.decimated = f.get_uint("/provenance", "decimated");
  if (!a.complete) return a;

  visit_transition_arrays(m, [&](const char* path, auto& array) { f.read(path, array); });
  const std::string why = m.check(/*partial_rows=*/!a.scene.robust.empty());
  if (!why.empty()) f.fail("inconsistent transitions: " + why);
  for (std::uint32_t t : m.option_target)
    if (t >= S) f.fail("/options/target names state " + std::to_string(t) + " of " + std::to_string(S));

  f.read("/solution/value", p.solution.value);
  f.read("/solution/policy", p.solution.policy);
  check_solution(f, m, p.solution);
  const std::string status = f.get_string("/solution", "status");
  const std::optional<SolveStatus> solved = parse_solve_status(status);
  if (!solved) f.fail("/solution status '" + status + "' is neither converged nor iteration_limit");
  p.solution.status = *solved;
  p.solution.iterations = static_cast<int>(f.get_int("/solution", "iterations"));
  p.solution.residual = f.get_double("/solution", "residual");

  a.provenance.cmdp_version = f.get_string("/provenance", "cmdp_version");
  a.provenance.git_revision = f.get_string("/provenance", "git_revision");
  a.provenance.threads = static_cast<int>(f.get_int("/provenance", "threads"));
  a.provenance.resumed_chunks = f.get_uint("/provenance", "resumed_chunks");
  p.timing.transitions_s = f.get_double("/provenance", "transitions_s");
  p.timing.transitions_compute_s = f.get_double("/provenance", "transitions_compute_s");
  p.timing.refine_s = f.get_double("/provenance", "refine_s");
  f.read("/refined", p.refined);
  if (f.exists("/persistence/failures")) {
    f.read("/persistence/failures", p.persistence_failures);
    f.read("/persistence/trapped_rows", p.persistence_trapped);
    if (p.persistence_trapped.size() != p.persistence_failures.size())
      f.fail("/persistence/failures and /persistence/trapped_rows differ in length");
  }
  std::uint64_t refined = 0;
  for (std::uint64_t n : p.refined) refined += n;
  if (refined > m.states.size()) f.fail("/refined counts more added states than /states holds");
  p.timing.solve_s = f.get_double("/provenance", "solve_s");
  p.timing.plan_s = f.get_double("/provenance", "plan_s");
  p.stats = {f.get_uint("/provenance", "sim_calls"), f.get_uint("/provenance", "engine_calls")};
  p.composite.surface_points = f.get_uint("/provenance", "surface_points");
  p.composite.dropped_rows = f.get_uint("/provenance", "dropped_rows");
  a.digest = transitions_digest(m);
  if (f.get_string("/provenance", "transitions_digest") != a.digest)
    f.fail("the stored transitions_digest does not match the stored arrays (the file was altered)");
  p.tree = std::make_unique<KdTree>(m.states, a.scene.space);
  set_executor_options(a.scene, a.options, p);
  return a;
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

ChunkDirectory::ChunkDirectory(std::string plan_path, std::string tag) : dir_(plan_path + ".parts"), tag_(std::move(tag)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw InputError(dir_, 0, "cannot create the directory for saved chunks: " + ec.message());
}

// Stage 0 (the sampled states): chunk-NNNNNN.h5; refinement round k: refine-K-chunk-NNNNNN.h5.
std::string ChunkDirectory::chunk_path(std::size_t stage, std::size_t index) const {
  char name[64];
  if (stage == 0) std::snprintf(name, sizeof name, "/chunk-%06zu.h5", index);
  else std::snprintf(name, sizeof name, "/refine-%zu-chunk-%06zu.h5", stage, index);
  return dir_ + name;
}

bool ChunkDirectory::load(RowChunk& chunk) {
  const std::string path = chunk_path(chunk.stage, chunk.index);
  if (!std::filesystem::exists(path)) return false;
  const h5::File f = h5::File::open(path);
  if (!f.has("/", "format") || f.get_string("/", "format") != kChunkFormat) f.fail("not a cmdp chunk file");
  if (f.get_string("/", "build") != tag_)
    f.fail("this chunk belongs to another build (other states or parameters); remove " + dir_ + " to start over");
  if (f.get_uint("/", "begin") != chunk.begin || f.get_uint("/", "end") != chunk.end)
    f.fail("this chunk covers other states than expected");
  const std::size_t n = chunk.end - chunk.begin;
  std::vector<std::uint32_t> rows_per_state, options_per_state, dropped, count, next, targets, raw_per_state;
  std::vector<std::int32_t> action;
  std::vector<float> prob, tau, raw;
  if (f.read("/rows_per_state", rows_per_state) != n || f.read("/options_per_state", options_per_state) != n ||
      f.read("/dropped", dropped) != n || f.read("/raw_per_state", raw_per_state) != n)
    f.fail("per-state arrays do not have one entry per state");
  f.read("/raw", raw);
  const std::size_t R = f.read("/action", action);
  if (f.read("/count", count) != R) f.fail("/count and /action differ in length");
  const std::size_t K = f.read("/next", next);
  if (f.read("/prob", prob) != K || f.read("/tau", tau) != K) f.fail("outcome arrays differ in length");
  f.read("/option_targets", targets);
  chunk.rows.assign(n, StateRows{});
  std::size_t r = 0, k = 0, o = 0, w = 0;
  for (std::size_t i = 0; i < n; ++i) {
    StateRows& sr = chunk.rows[i];
    sr.dropped = dropped[i];
    if (w + raw_per_state[i] > raw.size()) f.fail("raw outcome counts exceed the stored outcomes");
    sr.raw.assign(raw.begin() + w, raw.begin() + w + raw_per_state[i]);
    w += raw_per_state[i];
    if (r + rows_per_state[i] > R || o + options_per_state[i] > targets.size()) f.fail("row counts exceed the stored rows");
    for (std::uint32_t j = 0; j < rows_per_state[i]; ++j, ++r) {
      if (k + count[r] > K) f.fail("outcome counts exceed the stored outcomes");
      sr.action.push_back(action[r]);
      sr.count.push_back(count[r]);
      sr.next.insert(sr.next.end(), next.begin() + k, next.begin() + k + count[r]);
      sr.prob.insert(sr.prob.end(), prob.begin() + k, prob.begin() + k + count[r]);
      sr.tau.insert(sr.tau.end(), tau.begin() + k, tau.begin() + k + count[r]);
      k += count[r];
    }
    sr.option_targets.assign(targets.begin() + o, targets.begin() + o + options_per_state[i]);
    o += options_per_state[i];
  }
  if (r != R || k != K || o != targets.size() || w != raw.size()) f.fail("stored rows left over after the last state");
  ++loaded_;
  chunk.stats = {f.get_uint("/", "sim_calls"), f.get_uint("/", "engine_calls")};
  chunk.compute_s = f.get_double("/", "compute_s");
  return true;
}

void ChunkDirectory::save(const RowChunk& chunk) {
  std::vector<std::uint32_t> rows_per_state, options_per_state, dropped, count, next, targets, raw_per_state;
  std::vector<std::int32_t> action;
  std::vector<float> prob, tau, raw;
  for (const StateRows& sr : chunk.rows) {
    raw_per_state.push_back(static_cast<std::uint32_t>(sr.raw.size()));
    raw.insert(raw.end(), sr.raw.begin(), sr.raw.end());
    rows_per_state.push_back(static_cast<std::uint32_t>(sr.action.size()));
    options_per_state.push_back(static_cast<std::uint32_t>(sr.option_targets.size()));
    dropped.push_back(sr.dropped);
    action.insert(action.end(), sr.action.begin(), sr.action.end());
    count.insert(count.end(), sr.count.begin(), sr.count.end());
    next.insert(next.end(), sr.next.begin(), sr.next.end());
    prob.insert(prob.end(), sr.prob.begin(), sr.prob.end());
    tau.insert(tau.end(), sr.tau.begin(), sr.tau.end());
    targets.insert(targets.end(), sr.option_targets.begin(), sr.option_targets.end());
  }
  write_to_then_rename(chunk_path(chunk.stage, chunk.index), [&](h5::File& f) {
    f.set_string("/", "format", kChunkFormat);
    f.set_string("/", "build", tag_);
    f.set_uint("/", "begin", chunk.begin);
    f.set_uint("/", "end", chunk.end);
    f.set_uint("/", "sim_calls", chunk.stats.calls);
    f.set_uint("/", "engine_calls", chunk.stats.engine_calls);
    f.set_double("/", "compute_s", chunk.compute_s);
    f.write("/rows_per_state", rows_per_state);
    f.write("/options_per_state", options_per_state);
    f.write("/dropped", dropped);
    f.write("/action", action);
    f.write("/count", count);
    f.write("/next", next);
    f.write("/prob", prob);
    f.write("/tau", tau);
    f.write("/option_targets", targets);
    f.write("/raw_per_state", raw_per_state);
    f.write("/raw", raw);
  });
}

void ChunkDirectory::remove_all() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

}  // namespace cmdp
