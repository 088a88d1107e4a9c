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

// An InputError (before any work) if a new plan cannot be written to `path`: no such directory,
// not a regular file, or an unfinished build there (resume it or delete it).
void check_plan_target(const std::string& path);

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
  std::vector<std::string> localize;  // KEY=LO,HI, step=S or none: in place of the plan's localization
  std::string engine;  // the trials' engine by registry name; empty: the plan's
};
int cmd_evaluate(const EvaluateArgs& args);
// What `cmdp evaluate --json` reports on a complete plan (args.file names it in messages and the
// report; it is not read).
RunReport evaluate_plan(const cmdp::PlanArtifact& plan, const EvaluateArgs& args);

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
// Solves the plan's stored transitions for another goal (a goal region of its scene by name, or
// x0,x1,y0,y1,theta0,theta1), in place; what `cmdp resolve --json` reports but the files.
json resolve_plan(cmdp::PlanArtifact& plan, const std::string& goal, int threads);

// Builds the transitions of `plan` (sampled) with a chunk journal in PATH.parts, then writes the
// complete plan file at `path` and removes the journal; the chunks that came from an interrupted
// build. cmdp::BuildInterrupted when *run.stop turns true (the completed chunks are saved).
std::size_t build_plan_file(const std::string& path, const cmdp::Scene& scene, const cmdp::Engine& engine,
                            const cmdp::PlanOptions& options, cmdp::RunSettings run, cmdp::Plan& plan);
// The processes of this job when the CLI runs under an MPI launcher (set by main; none: one process).
// cmdp plan spreads its transition builds over them; only rank 0 writes files and prints.
void set_cluster(cmdp::Cluster* cluster, int local_ranks);
cmdp::Cluster* cluster();
bool is_root();

// "interrupted: K of N chunks ... resume with: cmdp plan --resume PATH"
std::string interrupted_message(const std::string& path, const cmdp::BuildInterrupted& e);

}  // namespace cmdp_app
