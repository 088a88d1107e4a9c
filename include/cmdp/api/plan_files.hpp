#pragma once
// Plans to a file, journalled and resumable: the verbs `cmdp plan` and Python's cmdp.plan(output=)
// and cmdp.resume() call. A build interrupted (run.stop, SIGINT, a killed process) keeps its
// completed chunks beside the file (PATH.parts, artifact.hpp's ChunkDirectory); resuming finishes
// it with the same plan as an uninterrupted build. Under a cluster (run.cluster), every rank calls
// the same verb: each simulates its share, rank 0 alone keeps the journal and writes the file.
#include <cstddef>
#include <memory>
#include <string>

#include "cmdp/artifact.hpp"
#include "cmdp/engine/simulator.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

// An InputError (before any work) if the directory `path` would be written to does not exist.
void check_output_directory(const std::string& path);
// The same, and an InputError if a new plan cannot be written to `path`: not a regular file, or an
// unfinished build there (resume it or delete it).
void check_plan_target(const std::string& path);
// This build's version and revision, for plan files.
Provenance provenance(int threads);

// Plans `scene` into `path`: any older build's chunks removed, the states sampled, the partial file
// written, the transitions built with a chunk journal, the complete file written and the journal
// removed. BuildInterrupted when *run.stop turns true (the completed chunks are saved).
std::unique_ptr<Plan> plan_to_file(const std::string& path, const Scene& scene, const Engine& engine,
                                   const PlanOptions& options, Method method, RunSettings run);
// Builds the transitions of `plan` (sampled) with the chunk journal, then writes the complete file;
// returns how many chunks came from an interrupted build.
std::size_t build_plan_file(const std::string& path, const Scene& scene, const Engine& engine,
                            const PlanOptions& options, RunSettings run, Plan& plan);
// Finishes the interrupted build in `path` (read as `partial`) with the engine it records; returns
// the chunks that came from before. Nothing to do for a complete file.
std::size_t resume_plan_file(const std::string& path, PlanArtifact& partial, RunSettings run);

// How far an unfinished build got: chunks of its sampled states saved, of how many.
struct BuildProgress {
  std::size_t saved = 0, total = 0;
};
BuildProgress build_progress(const std::string& path, const PlanArtifact& partial);
// "interrupted: K of N chunks ... resume with: cmdp plan --resume PATH"
std::string interrupted_message(const std::string& path, const BuildInterrupted& e);

}  // namespace cmdp
