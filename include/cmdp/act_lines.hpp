#pragma once
// cmdp_act's protocol (examples/act_from_stdin.cpp, docs/runtime.md): its options, applied to a
// PlanRuntime, and one answer per line of measurements. Apart from the program so that a fuzz
// target (fuzz/fuzz_act.cpp) drives exactly what it runs.
#include <string>
#include <vector>

#include "cmdp/runtime.hpp"

namespace cmdp {

extern const char* const kActUsage;

// The options after the plan file (--budget N, --scene-in-base POSE, --pivot-in-tool POSE,
// --twist-in base|tool, --box LO,HI,..., --max-speed V, --max-angular-speed W, --watchdog S,
// --max-jump D, --max-jump-angle A) applied to `runtime`; InputError("cmdp_act", 0, ...) for a bad one.
void configure_act(PlanRuntime& runtime, const std::vector<std::string>& options);

// The answer to line `number` of stdin: "" for an empty line (a new execution: reset) and for
// "stop" (stop); else the decision for the pose ("x y theta", or with the time first), one line
// with its newline. InputError("stdin", number, ...) for a line that is not a pose's numbers.
std::string answer_act_line(PlanRuntime& runtime, const std::string& line, long number);

}  // namespace cmdp
