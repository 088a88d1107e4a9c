#include "parameter_flags.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <stdexcept>

#include "cmdp/error.hpp"
#include "cmdp/parameters.hpp"

namespace cmdp_app {

void ParameterFlags::add(CLI::App* cmd, const std::vector<cmdp::Method>& methods, const std::vector<std::string>& only) {
  for (const cmdp::Parameter& p : cmdp::parameters()) {
    bool wanted = false;
    for (cmdp::Method m : methods) wanted = wanted || p.applies_to(m);
    if (!only.empty()) wanted = wanted && std::find(only.begin(), only.end(), p.name) != only.end();
    if (!wanted) continue;
    std::string scope;
    for (cmdp::Method m : p.methods)
      if (std::find(methods.begin(), methods.end(), m) != methods.end())
        scope += (scope.empty() ? "" : ", ") + std::string(cmdp::to_string(m));
    const std::string help = (methods.size() > 1 && p.methods.size() < methods.size() ? scope + ": " : "") + p.help +
                             (p.type == cmdp::ParamType::Flag ? "" : " [default: " + cmdp::default_text(p, methods) + "]");
    if (p.type == cmdp::ParamType::Flag) options_[p.name] = cmd->add_flag(p.flag, switch_[p.name], help);
    else
      options_[p.name] = cmd->add_option(p.flag, text_[p.name], help)
                             ->type_name(p.type == cmdp::ParamType::Real     ? "FLOAT"
                                         : p.type == cmdp::ParamType::Choice ? "NAME"
                                                                             : "INT");
  }
}

void ParameterFlags::collect() {
  for (const auto& [name, option] : options_) {
    if (option->count() == 0 || given_.count(name)) continue;
    const auto sw = switch_.find(name);
    given_[name] = sw != switch_.end() ? (sw->second ? "true" : "false") : text_.at(name);
  }
}

cmdp::PlanOptions ParameterFlags::resolve(cmdp::Method method, bool strict, const cmdp::Scene* scene) const {
  cmdp::PlanOptions o = scene ? cmdp::default_options(method, *scene) : cmdp::default_options(method);
  std::vector<cmdp::NamedValue> values;
  for (const auto& [name, text] : given_) values.push_back({name, text});
  cmdp::apply_parameters(o, method, values, "cmdp", cmdp::ParameterNaming::Flags, strict);
  return o;
}

}  // namespace cmdp_app
