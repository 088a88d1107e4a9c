#pragma once
// The commands on plan files: plan (resumable), evaluate, info, resolve.
#include <string>

#include "cmdp/api/evaluation.hpp"
#include "cmdp/artifact.hpp"

#include "run_method.hpp"

namespace cmdp_app {

struct PlanArgs {
  RunArgs run;          // scene, method and planning options; run.output is the file
  std::string resume;   // a partial plan file to continue
};
int cmd_plan(PlanArgs args);

struct EvaluateArgs {
  std::string file;
  int trials = 500;
  std::uint64_t seed = 0;
  bool has_seed = false;  // default: the plan's seed
  int threads = 0;
  bool json = false, quiet = false;
  std::string plot;
  std::vector<std::string> perturb;  // KEY=VALUE: evaluate in a changed world
  std::vector<std::string> localize;  // KEY=LO,HI, step=S or none: in place of the plan's localization
  std::string engine;  // the trials' engine by registry name; empty: the plan's

  cmdp::EvaluateRequest request() const;  // the library's verb's arguments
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

// The processes of this job when the CLI runs under an MPI launcher (set by main; none: one process).
// cmdp plan spreads its transition builds over them (RunSettings::cluster); only rank 0 prints.
void set_cluster(cmdp::Cluster* cluster, int local_ranks);
cmdp::Cluster* cluster();
bool is_root();

}  // namespace cmdp_app
