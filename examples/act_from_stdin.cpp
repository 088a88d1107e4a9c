// A robot's control loop, reduced to its interface with a plan: `cmdp_act PLAN` reads one measured
// pose per line from stdin ("x y theta" for SE2) and answers each with the command to execute
// ("vx vy omega"), flushed at once; an empty line starts a new execution (PlanRuntime::reset).
// Links cmdp::cmdp_runtime only: the plan-file reader, the executor and Box2D's geometry.
//   printf '0 2.3 0\n0 2.2 0\n' | build/cmdp_act plan.h5
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "cmdp/error.hpp"
#include "cmdp/runtime.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s PLAN.h5  (poses on stdin, one per line; commands on stdout)\n", argv[0]);
    return 2;
  }
  try {
    cmdp::PlanRuntime runtime(argv[1]);
    const int dim = runtime.scene().space->dim(), twist_dim = runtime.scene().space->twist_dim();
    std::string line;
    for (long n = 1; std::getline(std::cin, line); ++n) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) {
        runtime.reset();
        continue;
      }
      std::istringstream in(line);
      cmdp::Pose pose;
      for (int i = 0; i < dim; ++i) in >> pose[i];
      std::string rest;
      bool finite = true;
      for (int i = 0; i < dim; ++i) finite = finite && std::isfinite(pose[i]);
      if (in.fail() || (in >> rest) || !finite)
        throw cmdp::InputError("stdin", static_cast<int>(n),
                               "expected " + std::to_string(dim) + " finite numbers (a pose), got '" + line + "'");
      cmdp::check_pose(runtime.scene(), pose, "stdin", static_cast<int>(n), "the pose");
      const cmdp::Twist u = runtime.act(pose);
      for (int i = 0; i < twist_dim; ++i) std::printf(i ? " %.17g" : "%.17g", u[i]);
      std::printf("\n");
      std::fflush(stdout);
    }
  } catch (const cmdp::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
