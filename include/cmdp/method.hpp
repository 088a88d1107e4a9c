#pragma once
// The methods cmdp runs: the two sampled MDPs of the paper and its two baselines.
#include <optional>
#include <string>

namespace cmdp {

enum class Method {
  Full,       // the full MDP (paper Section II): uniform states, primitive actions
  Composite,  // the composite MDP (Section III): contact-likely states, feedback options
  Sarsa,      // SARSA over uniformly sampled states (the paper's learning baseline)
  Waypoint,   // the feedback-guided waypoint controller (the paper's default controller)
};

const char* to_string(Method m);
std::optional<Method> parse_method(const std::string& name);
// "full | composite | sarsa | waypoint", for usage texts.
std::string method_names();
// Full and composite build transitions and write plan files; SARSA learns; the waypoint
// controller does not plan.
inline bool builds_transitions(Method m) { return m == Method::Full || m == Method::Composite; }
inline bool plans(Method m) { return m != Method::Waypoint; }

}  // namespace cmdp
