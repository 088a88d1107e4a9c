// Reading plan files (docs/artifact-format.md): every array and attribute checked as it is read. The
// runtime (cmdp_runtime) links this and not the writer.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "cmdp/artifact.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/parameters.hpp"
#include "io/plan_layout.hpp"

namespace cmdp {
using namespace plan_layout;
namespace {

// Each value checked against the registry as it is read: a damaged file fails naming the parameter.
PlanOptions read_parameters(const h5::File& f, std::int64_t version) {
  PlanOptions o;
  for (const Parameter& p : parameters()) {
    if (!p.in_plan_file()) continue;
    const char* name = p.name.c_str();
    if (version < p.since_format) {  // not in files of this format: what they were planned at
      set_parameter(o, p, p.before);
      continue;
    }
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

EngineInfo read_engine(const h5::File& f) {
  EngineInfo e;
  e.name = f.get_string("/engine", "name");
  for (const std::string& name : f.attribute_names("/engine"))
    if (name != "name") e.parameters.emplace_back(name, f.get_double("/engine", name.c_str()));
  return e;
}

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

PlanArtifact read_plan_file(const std::string& path) {
  const h5::File f = h5::File::open(path);
  if (!f.has("/", "format") || f.get_string("/", "format") != kFormat)
    f.fail("an HDF5 file but not a cmdp plan (no format = \"cmdp-plan\" attribute on /)");
  const std::int64_t version = f.get_int("/", "format_version");
  if (version < 4 || version > kArtifactFormatVersion)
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
    // Before format 6 a scene had no scale: its lengths were the planner's (scale 1).
    a.scene = parse_scene(f.read_text("/scene/text"), scene_source, version < 6 ? 1.0 : 0.0);
  } catch (const InputError& e) {
    f.fail(std::string("the stored scene does not parse: ") + e.what());
  }
  // Spreads stored as "KEY=LO,HI;KEY=LO,HI" (WorldSpread::text, Localization::text).
  const auto stored_items = [&](const char* name) {
    std::vector<std::string> items;
    const std::string text = f.get_string("/scene", name);
    for (std::size_t at = 0; at <= text.size();) {
      const std::size_t semi = std::min(text.find(';', at), text.size());
      items.push_back(text.substr(at, semi - at));
      at = semi + 1;
    }
    return items;
  };
  if (f.has("/scene", "robust")) {
    try {
      a.scene.robust = parse_world_spread(stored_items("robust"), "/scene robust");
    } catch (const InputError& e) {
      f.fail(std::string("the stored world spread does not parse: ") + e.what());
    }
  }
  if (f.has("/scene", "localize")) {
    try {
      a.scene.localize = parse_localization(stored_items("localize"), "/scene localize");
    } catch (const InputError& e) {
      f.fail(std::string("the stored localization does not parse: ") + e.what());
    }
  }
  a.scene.goals = read_goals(f, *a.scene.space);
  a.options = read_parameters(f, version);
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
  if (f.has("/provenance", "ranks")) a.provenance.ranks = static_cast<int>(f.get_int("/provenance", "ranks"));
  p.timing.transitions_s = f.get_double("/provenance", "transitions_s");
  p.timing.transitions_compute_s = f.get_double("/provenance", "transitions_compute_s");
  p.timing.refine_s = f.get_double("/provenance", "refine_s");
  if (f.has("/provenance", "rows_s")) p.timing.rows_s = f.get_double("/provenance", "rows_s");
  if (f.has("/provenance", "rollouts_s")) p.timing.rollouts_s = f.get_double("/provenance", "rollouts_s");
  f.read("/refined", p.refined);
  if (f.exists("/entry")) f.read("/entry", p.entry);
  if (f.exists("/refine_successes")) {
    f.read("/refine_successes", p.refine_successes);
    p.refine_trials = static_cast<std::uint64_t>(a.options.composite.refine_trials);
    if (p.refine_successes.size() != p.refined.size()) f.fail("/refine_successes and /refined differ in length");
    if (f.exists("/sizing")) {
      p.sizing_stopped = f.get_string("/sizing", "stopped");
      f.read("/sizing/trials", p.round_trials);
      if (p.round_trials.size() != p.refine_successes.size() || p.round_trials.empty())
        f.fail("/sizing/trials and /refine_successes differ in length, or are empty");
      p.refine_trials = p.round_trials.back();
    } else {
      p.round_trials.assign(p.refine_successes.size(), p.refine_trials);
    }
    for (std::size_t i = 0; i < p.refine_successes.size(); ++i)
      if (p.refine_successes[i] > p.round_trials[i])
        f.fail("/refine_successes counts more successes than its round's rollouts");
  }
  if (f.exists("/persistence/failures")) {
    f.read("/persistence/failures", p.persistence_failures);
    f.read("/persistence/trapped_rows", p.persistence_trapped);
    if (p.persistence_trapped.size() != p.persistence_failures.size())
      f.fail("/persistence/failures and /persistence/trapped_rows differ in length");
  }
  std::uint64_t refined = 0;
  for (std::uint64_t n : p.refined) refined += n;
  for (std::uint64_t n : p.entry) refined += n;
  if (refined > m.states.size()) f.fail("/refined and /entry count more added states than /states holds");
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

PlanArtifact read_complete_plan(const std::string& path) {
  PlanArtifact a = read_plan_file(path);
  if (!a.complete)
    throw InputError(path, 0,
                     "this plan is unfinished (its transition build was interrupted): run 'cmdp plan --resume " + path +
                         "' first");
  return a;
}

}  // namespace cmdp
