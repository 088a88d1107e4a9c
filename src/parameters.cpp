#include "cmdp/parameters.hpp"

#include "cmdp/error.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace cmdp {
namespace {

// A field's value as a ParamValue and back (enums as their names).
ParamValue to_value(bool v) { return v; }
ParamValue to_value(int v) { return static_cast<std::int64_t>(v); }
ParamValue to_value(std::size_t v) { return static_cast<std::uint64_t>(v); }
ParamValue to_value(double v) { return v; }
ParamValue to_value(ContactTest v) { return std::string(to_string(v)); }
ParamValue to_value(TauMode v) { return std::string(to_string(v)); }
void from_value(const ParamValue& v, bool& f) { f = std::get<bool>(v); }
void from_value(const ParamValue& v, int& f) { f = static_cast<int>(std::get<std::int64_t>(v)); }
void from_value(const ParamValue& v, std::size_t& f) { f = static_cast<std::size_t>(std::get<std::uint64_t>(v)); }
void from_value(const ParamValue& v, double& f) { f = std::get<double>(v); }
void from_value(const ParamValue& v, ContactTest& f) { f = parse_contact_test(std::get<std::string>(v)); }
void from_value(const ParamValue& v, TauMode& f) { f = parse_tau_mode(std::get<std::string>(v)); }

template <class T>
constexpr ParamType type_of() {
  if constexpr (std::is_same_v<T, bool>) return ParamType::Flag;
  else if constexpr (std::is_same_v<T, int>) return ParamType::Integer;
  else if constexpr (std::is_same_v<T, std::size_t>) return ParamType::Count;
  else if constexpr (std::is_same_v<T, double>) return ParamType::Real;
  else return ParamType::Choice;
}

constexpr Method F = Method::Full, C = Method::Composite, S = Method::Sarsa, W = Method::Waypoint;

// One registry entry: FIELD(x) names PlanOptions::x and gives its type and accessors.
#define CMDP_FIELD(field)                                                               \
  type_of<std::decay_t<decltype(std::declval<PlanOptions&>().field)>>(),               \
      [](const PlanOptions& o) { return to_value(o.field); },                          \
      [](PlanOptions& o, const ParamValue& v) { from_value(v, o.field); }

Parameter entry(std::string name, std::string flag, std::string help, std::vector<Method> methods, double lo,
                double hi, ParamType type, ParamValue (*get)(const PlanOptions&),
                void (*put)(PlanOptions&, const ParamValue&), std::vector<std::string> choices = {}) {
  Parameter p;
  p.name = std::move(name);
  p.flag = std::move(flag);
  p.help = std::move(help);
  p.methods = std::move(methods);
  p.lo = lo;
  p.hi = hi;
  p.type = type;
  p.get = get;
  p.put = put;
  p.choices = std::move(choices);
  return p;
}

// An integer that also takes the text "auto" (kAutoRounds).
Parameter automatic(Parameter p) {
  p.automatic = true;
  return p;
}

// A parameter first recorded by plan-file format `format`; older files were planned at `before`.
Parameter since(int format, ParamValue before, Parameter p) {
  p.since_format = format;
  p.before = std::move(before);
  return p;
}

std::vector<Parameter> make_registry() {
  // The order is the plan file's and the build tag's (io/plan_writer.cpp): new entries go at the end.
  return {
      entry("samples", "--samples", "sampled states (goal states come on top)", {F, C, S}, 1, 1e8, CMDP_FIELD(samples)),
      entry("goal_samples", "--goal-samples", "explicit states per goal region", {F, C, S}, 0, 1e6,
            CMDP_FIELD(goal_samples)),
      entry("action_resolution", "--action-resolution", "primitive action set: 1 is the coarsest (SE2: 26 actions, 2: 98, 3: 218)",
            {F, C, S}, 1, 8, CMDP_FIELD(action_resolution)),
      entry("samples_per_action", "--sims", "Monte Carlo outcomes per state and action (M)", {F, C}, 1, 1e5,
            CMDP_FIELD(samples_per_action)),
      entry("seed", "--seed", "seed of every random draw of the plan and of its evaluation", {F, C, S, W}, 0,
            static_cast<double>(std::numeric_limits<std::uint64_t>::max()), CMDP_FIELD(seed)),
      entry("goal_rows", "--goal-rows", "also simulate goal states, so that cmdp resolve can route through the old goal",
            {F, C}, 0, 1, CMDP_FIELD(goal_rows)),
      entry("chunk_states", "--chunk-states", "states per saved chunk of the transition build", {F, C}, 1, 1e6,
            CMDP_FIELD(chunk_states)),
      entry("tolerance", "--tolerance", "value iteration stops when no value changes by more than this", {F, C}, 1e-15,
            1, CMDP_FIELD(tolerance)),
      entry("max_iterations", "--max-iterations", "value iteration sweeps at most", {F, C}, 1, 1e8,
            CMDP_FIELD(max_iterations)),
      entry("depth", "--depth", "cloud depth n: the contact cloud reaches (1 + n sigma) dt above contact", {C}, 0, 20,
            CMDP_FIELD(composite.depth)),
      entry("contact_test", "--contact-test", "probe (Alg. 1) | clearance (its fast equivalent)", {C}, 0, 0,
            CMDP_FIELD(composite.test), {"probe", "clearance"}),
      entry("decimate_radius", "--decimate-radius", "decimation radius r (0: 0.04 sqrt(5000 / samples))", {C}, 0, 10,
            CMDP_FIELD(composite.decimate_radius)),
      entry("decimate_neighbours", "--decimate-k", "drop states with more than k kept neighbours within r (0: off)",
            {C}, 0, 1000, CMDP_FIELD(composite.decimate_neighbours)),
      entry("far_radius", "--far-radius", "NUMTOOFAR distance; also 'free space' and 'close' for flights", {C}, 1e-6,
            10, CMDP_FIELD(composite.far_radius)),
      entry("too_far_share", "--too-far-share", "mu: share of outcomes too far from the cloud that drops a row", {C},
            0, 1, CMDP_FIELD(composite.too_far_share)),
      entry("occlusion_radius", "--occlusion-radius", "Alg. 2 cone radius", {C}, 0, 10,
            CMDP_FIELD(composite.occlusion_radius)),
      entry("max_targets", "--max-targets", "feedback options per surface point (nearest reachable first)", {C}, 1,
            1e6, CMDP_FIELD(composite.max_targets)),
      entry("max_option_distance", "--max-option-distance", "options reach at most this far (planning metric)", {C},
            1e-6, 1e3, CMDP_FIELD(composite.max_option_distance)),
      entry("option_samples", "--option-samples", "noisy flights simulated per option", {C}, 1, 1e5,
            CMDP_FIELD(composite.option_samples)),
      entry("tau", "--tau", "option duration: distance (the paper) | measured", {C}, 0, 0, CMDP_FIELD(composite.tau),
            {"distance", "measured"}),
      entry("assign_k", "--assign-k",
            "each primitive outcome goes to its k nearest states, weighted by inverse distance (1: the paper's nearest "
            "state)",
            {C}, 1, kMaxAssignK, CMDP_FIELD(composite.assign_k)),
      automatic(entry("refine_rounds", "--refine",
                      "rounds of policy-driven refinement (add the poses the policy visits that no state stands for; "
                      "0: off; auto: rounds until --target-success, a plateau, --max-refine-rounds or a budget)",
                      {C}, 0, 20, CMDP_FIELD(composite.refine_rounds))),
      entry("refine_trials", "--refine-trials", "policy rollouts per refinement round (auto: at least)", {C}, 1, 1e6,
            CMDP_FIELD(composite.refine_trials)),
      entry("refine_radius", "--refine-radius", "a visited pose farther than this from every state is added", {C},
            1e-4, 10, CMDP_FIELD(composite.refine_radius)),
      since(7, std::int64_t{0},
            entry("entry_rounds", "--entry-rounds",
                  "rounds of states found backwards from the goal, where it is entered, when the plan has no way in "
                  "or its refinement rollouts fail (0: off)",
                  {C}, 0, 20, CMDP_FIELD(composite.entry_rounds))),
      entry("budget", "--budget", "simulator calls to learn from (0: as many as the full MDP's transitions)", {S}, 0,
            1e15, CMDP_FIELD(sarsa.budget)),
      entry("alpha", "--alpha", "learning rate", {S}, 0, 1, CMDP_FIELD(sarsa.alpha)),
      entry("epsilon", "--epsilon", "exploration rate", {S}, 0, 1, CMDP_FIELD(sarsa.epsilon)),
      entry("initial_q", "--initial-q", "initial action values (1: optimistic)", {S}, 0, 1, CMDP_FIELD(sarsa.initial_q)),
      entry("epsilon_end", "--epsilon-end", "exploration rate at the end of the budget (linear decay from --epsilon)",
            {S}, 0, 1, CMDP_FIELD(sarsa.epsilon_end)),
      entry("lambda", "--lambda", "eligibility trace decay: SARSA(lambda) (0: one-step SARSA)", {S}, 0, 1,
            CMDP_FIELD(sarsa.lambda)),
      entry("explore", "--explore", "share of learning episodes that start at a sampled state (exploring starts)",
            {S}, 0, 1, CMDP_FIELD(sarsa.explore)),
      entry("episode_steps", "--episode-steps", "learning episodes' length in steps (0: the task's step budget)", {S},
            0, 1e6, CMDP_FIELD(sarsa.episode_steps)),
      since(8, 0.99,
            entry("target_success", "--target-success",
                  "--refine auto: stop once the 95% lower bound of the plan's own rollouts' success reaches this", {C},
                  0.5, 0.999, CMDP_FIELD(composite.target_success))),
      since(8, std::int64_t{12},
            entry("max_refine_rounds", "--max-refine-rounds", "--refine auto: rounds of rollouts at most", {C}, 1, 100,
                  CMDP_FIELD(composite.max_refine_rounds))),
      since(8, std::uint64_t{0},
            entry("plan_budget", "--plan-budget",
                  "--refine auto: no new round once the plan's engine calls reach this (0: none)", {C}, 0, 1e15,
                  CMDP_FIELD(composite.plan_budget))),
      since(8, 0.0,
            entry("plan_seconds", "--plan-seconds",
                  "--refine auto: no new round once planning took this many seconds (0: none; a clock: the plan "
                  "then depends on the machine)",
                  {C}, 0, 1e9, CMDP_FIELD(composite.plan_seconds))),
  };
}
#undef CMDP_FIELD

std::string describe_range(const Parameter& p) {
  if (p.type == ParamType::Choice) {
    std::string out = "one of";
    for (std::size_t i = 0; i < p.choices.size(); ++i) out += (i ? ", " : " ") + p.choices[i];
    return out;
  }
  if (p.type == ParamType::Flag) return "true or false";
  const char* what = p.type == ParamType::Real ? "a number" : "a whole number";
  char buf[96];
  if (p.hi >= 1e15) std::snprintf(buf, sizeof buf, "%s of at least %.10g", what, p.lo);
  else std::snprintf(buf, sizeof buf, "%s from %.10g to %.10g", what, p.lo, p.hi);
  return p.automatic ? "auto or " + std::string(buf) : std::string(buf);
}

}  // namespace

bool Parameter::applies_to(Method m) const {
  for (Method x : methods)
    if (x == m) return true;
  return false;
}

// The planning lengths: multiples of the scene's scale (planner units, cmdp/scene.hpp SceneUnits).
bool is_planning_length(const std::string& name) {
  return name == "decimate_radius" || name == "far_radius" || name == "occlusion_radius" ||
         name == "max_option_distance" || name == "refine_radius";
}

const std::vector<Parameter>& parameters() {
  static const std::vector<Parameter> registry = [] {
    std::vector<Parameter> r = make_registry();
    for (Parameter& p : r)
      if (is_planning_length(p.name)) p.length = true, p.help += " (in scales: a multiple of the scene's scale)";
    return r;
  }();
  return registry;
}

const Parameter* find_parameter(const std::string& name) {
  for (const Parameter& p : parameters())
    if (p.name == name) return &p;
  return nullptr;
}

void set_parameter(PlanOptions& o, const Parameter& p, const ParamValue& v) {
  const auto fail = [&] { throw std::invalid_argument("must be " + describe_range(p) + ", got " + to_text(v)); };
  switch (p.type) {
    case ParamType::Flag:
      if (!std::holds_alternative<bool>(v)) fail();
      break;
    case ParamType::Integer:
      if (!std::holds_alternative<std::int64_t>(v)) fail();
      if (p.automatic && std::get<std::int64_t>(v) == kAutoRounds) break;
      if (std::get<std::int64_t>(v) < p.lo || std::get<std::int64_t>(v) > p.hi) fail();
      break;
    case ParamType::Count:
      if (!std::holds_alternative<std::uint64_t>(v)) fail();
      if (static_cast<double>(std::get<std::uint64_t>(v)) < p.lo || static_cast<double>(std::get<std::uint64_t>(v)) > p.hi) fail();
      break;
    case ParamType::Real: {
      if (!std::holds_alternative<double>(v)) fail();
      const double x = std::get<double>(v);
      if (!std::isfinite(x) || x < p.lo || x > p.hi) fail();
      break;
    }
    case ParamType::Choice: {
      if (!std::holds_alternative<std::string>(v)) fail();
      bool known = false;
      for (const auto& c : p.choices) known = known || c == std::get<std::string>(v);
      if (!known) fail();
      break;
    }
  }
  p.put(o, v);
}

ParamValue parse_parameter(const Parameter& p, const std::string& text) {
  const auto fail = [&]() -> ParamValue {
    throw std::invalid_argument("expects " + describe_range(p) + ", got '" + text + "'");
  };
  std::size_t used = 0;
  try {
    switch (p.type) {
      case ParamType::Flag:
        if (text == "true" || text == "1") return true;
        if (text == "false" || text == "0") return false;
        return fail();
      case ParamType::Integer: {
        if (p.automatic && text == "auto") return std::int64_t{kAutoRounds};
        const long long v = std::stoll(text, &used);
        if (used != text.size()) return fail();
        return static_cast<std::int64_t>(v);
      }
      case ParamType::Count: {
        if (!text.empty() && text[0] == '-') return fail();
        const unsigned long long v = std::stoull(text, &used);
        if (used != text.size()) return fail();
        return static_cast<std::uint64_t>(v);
      }
      case ParamType::Real: {
        const double v = std::stod(text, &used);
        if (used != text.size() || !std::isfinite(v)) return fail();
        return v;
      }
      case ParamType::Choice: return text;
    }
  } catch (const std::logic_error&) {  // stoll and friends: no number, or out of range
  }
  return fail();
}

std::string to_text(const ParamValue& v) {
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&v)) return std::to_string(*u);
  if (const double* d = std::get_if<double>(&v)) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", *d);
    return buf;
  }
  return std::get<std::string>(v);
}

std::string to_text(const Parameter& p, const ParamValue& v) {
  const auto* i = std::get_if<std::int64_t>(&v);
  return p.automatic && i && *i == kAutoRounds ? "auto" : to_text(v);
}

void apply_parameters(PlanOptions& o, Method method, const std::vector<NamedValue>& values, const std::string& source,
                      ParameterNaming naming, bool strict) {
  const bool flags = naming == ParameterNaming::Flags;
  for (const NamedValue& v : values) {
    const Parameter* p = find_parameter(v.name);
    if (!p) {
      std::string known;
      for (const Parameter& q : parameters())
        if (q.applies_to(method)) known += (known.empty() ? "" : ", ") + q.name;
      throw InputError(source, 0, "unknown parameter '" + v.name + "' (" + to_string(method) + " plans take: " + known + ")");
    }
    const std::string label = flags ? p->flag : p->name;
    if (!p->applies_to(method)) {
      if (!strict) continue;
      std::string scope;
      for (Method m : p->methods) scope += (scope.empty() ? "" : ", ") + std::string(to_string(m));
      throw InputError(source, 0, label + " shapes " + scope + " plans only, not " + (flags ? "--method " : "") +
                                      to_string(method) + "'s");
    }
    try {
      set_parameter(o, *p, parse_parameter(*p, v.text));
    } catch (const std::invalid_argument& e) {
      throw InputError(source, 0, label + " " + e.what());
    }
  }
}

PlanOptions default_options(Method method, const Scene& scene) {
  PlanOptions o = default_options(method);
  for (const Scene::PlanDefault& d : scene.plan_defaults) {
    if (d.method != method) continue;
    const Parameter& p = *find_parameter(d.name);  // checked when the scene was read
    set_parameter(o, p, parse_parameter(p, d.text));
  }
  return o;
}

std::string default_text(const Parameter& p, const std::vector<Method>& methods) {
  // Group the methods by their default value, in the order given.
  std::vector<std::pair<std::string, std::string>> groups;  // (value, methods)
  for (Method m : methods) {
    if (!p.applies_to(m)) continue;
    ParamValue v = p.get(default_options(m));
    std::string text = to_text(p, v);
    if (const double* d = std::get_if<double>(&v)) {  // help texts: short reals ("0.02", not 17 digits)
      char buf[40];
      std::snprintf(buf, sizeof buf, "%g", *d);
      text = buf;
    }
    bool found = false;
    for (auto& [value, names] : groups)
      if (value == text) {
        names += std::string(", ") + to_string(m);
        found = true;
      }
    if (!found) groups.emplace_back(text, to_string(m));
  }
  if (groups.size() == 1) return groups[0].first;
  std::string out;
  for (const auto& [value, names] : groups) out += (out.empty() ? "" : ", ") + value + " (" + names + ")";
  return out;
}

}  // namespace cmdp
