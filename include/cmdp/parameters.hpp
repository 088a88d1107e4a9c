#pragma once
// The parameter registry: every PlanOptions field that shapes a plan, listed once with its name
// (plan-file attribute, JSON key, `cmdp info` line), its command-line flag, what it means, the
// methods it shapes, its type and valid range. Plan files, the command line, `cmdp info` and the
// JSON reports all walk this list, so they cannot disagree; a value is checked against it wherever
// it enters (a flag, a plan file).
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "cmdp/method.hpp"
#include "cmdp/planner.hpp"

namespace cmdp {

enum class ParamType { Flag, Integer, Count, Real, Choice };  // Count: unsigned
using ParamValue = std::variant<bool, std::int64_t, std::uint64_t, double, std::string>;

struct Parameter {
  std::string name;              // "samples_per_action"
  std::string flag;              // "--sims"
  std::string help;
  std::vector<Method> methods;   // the methods whose plans it shapes
  ParamType type = ParamType::Real;
  double lo = 0.0, hi = 0.0;     // inclusive bounds (numbers)
  std::vector<std::string> choices;  // ParamType::Choice
  bool automatic = false;  // an Integer that also takes "auto" (kAutoRounds)
  bool length = false;  // a planning length: in planner units, a multiple of the scene's scale
  // The plan-file format that first records it, and what files of earlier formats were planned at.
  int since_format = 0;
  ParamValue before{};
  // Raw access to the field (set_parameter checks first).
  ParamValue (*get)(const PlanOptions&) = nullptr;
  void (*put)(PlanOptions&, const ParamValue&) = nullptr;

  bool applies_to(Method m) const;
  // Recorded in plan files: it shapes the full or the composite MDP.
  bool in_plan_file() const { return applies_to(Method::Full) || applies_to(Method::Composite); }
};

const std::vector<Parameter>& parameters();
const Parameter* find_parameter(const std::string& name);

// The value, checked: of the parameter's type, within its range or among its choices. Else
// std::invalid_argument saying what is allowed ("must be ..., got ..."; the caller names the parameter).
void set_parameter(PlanOptions& options, const Parameter& p, const ParamValue& value);
// Text (a flag's argument) as a value of p's type; std::invalid_argument saying what was expected
// ("expects ..., got '...'").
ParamValue parse_parameter(const Parameter& p, const std::string& text);
// Canonical text: integers as such, reals with 17 significant digits, flags true/false.
std::string to_text(const ParamValue& value);
// The same as the user writes it: "auto" for an automatic parameter's kAutoRounds.
std::string to_text(const Parameter& p, const ParamValue& value);
// Named values as text ("5000", "true", "probe") applied to `options` for `method`, in order, each
// checked as above: what the command line's flags, Python's keyword arguments and a scene's plan
// block give. InputError(source, 0, ...) names a value by its flag ("--samples", as the command
// line says it) or by its name ("samples"): an unknown name, one that does not shape `method`'s
// plans (refused, or passed over when !strict), or a refused value.
enum class ParameterNaming { Flags, Names };
struct NamedValue {
  std::string name, text;
};
void apply_parameters(PlanOptions& options, Method method, const std::vector<NamedValue>& values,
                      const std::string& source, ParameterNaming naming, bool strict = true);
// default_options(method) with the scene's plan block applied (Scene::plan_defaults).
PlanOptions default_options(Method method, const Scene& scene);
// "25000 (full, sarsa), 5000 (composite)" or "0.5": the defaults of default_options() among `methods`.
std::string default_text(const Parameter& p, const std::vector<Method>& methods);

}  // namespace cmdp
