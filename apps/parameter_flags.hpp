#pragma once
// The parameter registry (cmdp/parameters.hpp) on the command line: one flag per parameter, its
// help and defaults from the registry, its value checked by it.
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "cmdp/method.hpp"
#include "cmdp/planner.hpp"

// CLI11 is parsed only where flags are declared (its header costs seconds per file).
namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace cmdp_app {

using json = nlohmann::ordered_json;

// The flags a command offers and, after parsing, the ones given.
class ParameterFlags {
 public:
  // Flags for the registry's parameters of `methods` (only those named in `only`, if not empty).
  void add(CLI::App* cmd, const std::vector<cmdp::Method>& methods, const std::vector<std::string>& only = {});
  // After parsing: remember the flags given (then the CLI objects may go).
  void collect();
  // Sets a value as if its flag had been given (experiments fix some parameters per run).
  void set(const std::string& name, const std::string& text) { given_[name] = text; }
  // The method's defaults with the given values applied, each checked; an InputError naming the
  // flag when a value is refused, or (strict) when the flag does not shape this method's plans.
  // The scene's plan block (if given) comes between the defaults and the flags.
  cmdp::PlanOptions resolve(cmdp::Method method, bool strict = true, const cmdp::Scene* scene = nullptr) const;

 private:
  std::map<std::string, std::string> text_;   // bound to the CLI options (stable addresses)
  std::map<std::string, bool> switch_;        // flag-type parameters
  std::map<std::string, CLI::Option*> options_;
  std::map<std::string, std::string> given_;  // name -> text
};

}  // namespace cmdp_app
