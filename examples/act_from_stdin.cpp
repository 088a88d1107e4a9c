// A robot's control loop, reduced to its interface with a plan: `cmdp_act PLAN [OPTIONS]` reads one
// measured pose per line from stdin ("x y theta" for SE2, "x y z rx ry rz" for SE3, the tool in the
// robot's base frame and the scene's units; a line "t x y theta" leads with the measurement's time in
// seconds, for a loop at any rate: a new plan step once dt has passed, the step's command held until
// then) and answers each with the decision (PlanRuntime::decide), flushed at once: the tool's twist in
// the scene's units per second ("vx vy omega", SE3 "vx vy vz wx wy wz"), then the status -- acting,
// reached, outside, stuck, budget_spent, stopped or fault -- and for every status but acting its
// reason. An empty line starts a new execution (PlanRuntime::reset), a line "stop" stops it (zero
// commands until the next empty line). A pose that is not finite ("nan") is a fault, not an error.
// Options (docs/runtime.md): --budget N (decisions that act per execution; default the scene's
// task.step_budget, 0 none); --scene-in-base X,Y,.. and --pivot-in-tool X,Y,.. (poses: the frames);
// --twist-in base|tool; limits --box LO,HI,LO,HI[,LO,HI], --max-speed V, --max-angular-speed W,
// --watchdog S, --max-jump D, --max-jump-angle A.
// Links cmdp::cmdp_runtime only: the plan-file reader, the executor and Box2D's geometry.
//   printf '0 2.3 0\n0 2.2 0\n' | build/cmdp_act plan.h5
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cmdp/act_lines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/runtime.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]).rfind("--", 0) == 0) {
    std::fputs(cmdp::kActUsage, stderr);
    return 2;
  }
  try {
    cmdp::PlanRuntime runtime(argv[1]);
    cmdp::configure_act(runtime, std::vector<std::string>(argv + 2, argv + argc));
    std::string line;
    for (long n = 1; std::getline(std::cin, line); ++n) {
      const std::string answer = cmdp::answer_act_line(runtime, line, n);
      if (answer.empty()) continue;
      std::fputs(answer.c_str(), stdout);
      std::fflush(stdout);
    }
  } catch (const cmdp::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
