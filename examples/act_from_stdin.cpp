// A robot's control loop, reduced to its interface with a plan: `cmdp_act PLAN [--budget N]` reads
// one measured pose per line from stdin ("x y theta" for SE2, "x y z rx ry rz" for SE3, in the scene's
// units; a line "t x y theta" leads with the measurement's time in seconds, for a loop at any rate:
// a new plan step once dt has passed, the step's command held until then) and answers
// each with the decision (PlanRuntime::decide), flushed at once: the command in the scene's units per
// second ("vx vy omega", SE3
// "vx vy vz wx wy wz"), then the status -- acting, reached, outside, stuck, budget_spent or stopped --
// and for every status but acting its reason. An empty line starts a new execution
// (PlanRuntime::reset), a line "stop" stops it (zero commands until the next empty line).
// --budget N: decisions that act per execution (default: the scene's task.step_budget; 0: none).
// Links cmdp::cmdp_runtime only: the plan-file reader, the executor and Box2D's geometry.
//   printf '0 2.3 0\n0 2.2 0\n' | build/cmdp_act plan.h5
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cmdp/error.hpp"
#include "cmdp/runtime.hpp"

int main(int argc, char** argv) {
  const bool budget_given = argc == 4 && std::string(argv[2]) == "--budget";
  if (argc != 2 && !budget_given) {
    std::fprintf(stderr, "usage: %s PLAN.h5 [--budget N]  (poses on stdin, one per line; decisions on stdout)\n",
                 argv[0]);
    return 2;
  }
  try {
    cmdp::PlanRuntime runtime(argv[1]);
    if (budget_given) {
      char* end = nullptr;
      const long budget = std::strtol(argv[3], &end, 10);
      if (*argv[3] == '\0' || *end != '\0' || budget < 0 || budget > 1000000000)
        throw cmdp::InputError("cmdp_act", 0, std::string("--budget takes a number of steps (0: none), got '") + argv[3] + "'");
      runtime.set_step_budget(static_cast<int>(budget));
    }
    const int dim = runtime.scene().space->dim(), twist_dim = runtime.scene().space->twist_dim();
    std::string line;
    for (long n = 1; std::getline(std::cin, line); ++n) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) {
        runtime.reset();
        continue;
      }
      if (line.find("stop") != std::string::npos && line.find_first_not_of(" \t\rstop") == std::string::npos) {
        runtime.stop();
        continue;
      }
      std::istringstream in(line);
      std::vector<double> numbers;
      for (std::string word; in >> word;) {
        char* end = nullptr;
        const double v = std::strtod(word.c_str(), &end);
        if (*end != '\0' || !std::isfinite(v) || numbers.size() > static_cast<std::size_t>(dim)) {
          numbers.clear();
          break;
        }
        numbers.push_back(v);
      }
      const bool timed = numbers.size() == static_cast<std::size_t>(dim) + 1;
      if (numbers.size() != static_cast<std::size_t>(dim) && !timed)
        throw cmdp::InputError("stdin", static_cast<int>(n),
                               "expected " + std::to_string(dim) + " finite numbers (a pose), or " + std::to_string(dim + 1) +
                                   " (the time in seconds, then the pose), got '" + line + "'");
      cmdp::Pose pose;
      for (int i = 0; i < dim; ++i) pose[i] = numbers[static_cast<std::size_t>(i + (timed ? 1 : 0))];
      cmdp::Decision d;
      try {
        d = timed ? runtime.decide(pose, numbers[0]) : runtime.decide(pose);
      } catch (const cmdp::InputError& e) {  // said at the line (a pose beyond the limits, a time going back)
        throw cmdp::InputError("stdin", static_cast<int>(n), e.reason());
      }
      for (int i = 0; i < twist_dim; ++i) std::printf(i ? " %.17g" : "%.17g", d.command[i]);
      std::printf(" %s%s%s\n", cmdp::to_string(d.status), d.reason.empty() ? "" : " ", d.reason.c_str());
      std::fflush(stdout);
    }
  } catch (const cmdp::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
