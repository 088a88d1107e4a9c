#include "scene/plan_block.hpp"

#include "cmdp/method.hpp"
#include "cmdp/parameters.hpp"

namespace cmdp {

void read_plan_defaults(const Reader& rd, const YAML::Node& plan, Scene& s) {
  std::vector<std::string> methods;
  for (Method m : {Method::Full, Method::Composite, Method::Sarsa, Method::Waypoint}) methods.push_back(to_string(m));
  rd.check_keys(plan, "plan", methods);
  for (auto it = plan.begin(); it != plan.end(); ++it) {
    const Method method = *parse_method(it->first.Scalar());
    const std::string at = "plan." + it->first.Scalar();
    std::vector<std::string> names;
    for (const Parameter& p : parameters())
      if (p.applies_to(method)) names.push_back(p.name);
    rd.check_keys(it->second, at, names);
    PlanOptions check = default_options(method);
    for (auto kv = it->second.begin(); kv != it->second.end(); ++kv) {
      const std::string name = kv->first.Scalar(), path = at + "." + name;
      if (!kv->second.IsScalar()) rd.fail(kv->second, "'" + path + "' must be a single value");
      const Parameter& p = *find_parameter(name);
      try {
        set_parameter(check, p, parse_parameter(p, kv->second.Scalar()));
      } catch (const std::invalid_argument& e) {
        rd.fail(kv->second, "'" + path + "' " + e.what());
      }
      s.plan_defaults.push_back({method, name, kv->second.Scalar()});
    }
  }
}

}  // namespace cmdp
