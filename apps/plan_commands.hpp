#pragma once
// The commands on plan files: plan (resumable), evaluate, info, resolve.
#include <string>

#include "cmdp/artifact.hpp"

#include "run_method.hpp"

namespace cmdp_app {

struct PlanArgs {
  RunArgs run;          // scene, method and planning options; run.output is the file
  std::string resume;   // a partial plan file to continue
};
int cmd_plan(PlanArgs args);

// A plan file whose build is complete, or an InputError saying how to finish it.
cmdp::PlanArtifact read_complete(const std::string& path);

struct EvaluateArgs {
  std::string file;
  int trials = 500;
  std::uint64_t seed = 0;
  bool has_seed = false;  // default: the plan's seed
  int threads = 0;
  bool json = false, quiet = false;
  std::string plot;
  std::vector<std::string> perturb;  // KEY=VALUE: evaluate in a changed world
};
int cmd_evaluate(const EvaluateArgs& args);

struct InfoArgs {
  std::string file;
  bool json = false;
};
int cmd_info(const InfoArgs& args);

struct ResolveArgs {
  std::string file, goal, output;
  int threads = 0;
  bool json = false;
};
int cmd_resolve(const ResolveArgs& args);

}  // namespace cmdp_app
