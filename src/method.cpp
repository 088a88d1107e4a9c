#include "cmdp/method.hpp"

namespace cmdp {
namespace {
constexpr Method kAll[] = {Method::Full, Method::Composite, Method::Sarsa, Method::Waypoint};
}

const char* to_string(Method m) {
  switch (m) {
    case Method::Full: return "full";
    case Method::Composite: return "composite";
    case Method::Sarsa: return "sarsa";
    case Method::Waypoint: return "waypoint";
  }
  return "?";
}

std::optional<Method> parse_method(const std::string& name) {
  for (Method m : kAll)
    if (name == to_string(m)) return m;
  return std::nullopt;
}

std::string method_names() {
  std::string out;
  for (Method m : kAll) out += (out.empty() ? "" : " | ") + std::string(to_string(m));
  return out;
}

}  // namespace cmdp
