#pragma once
// Plans as HDF5 files (docs/artifact-format.md): the scene text, every parameter, the states,
// actions, options, CSR transitions, values, policy, solver status and provenance. A file is
// "partial" while its transitions are being built: completed chunks then live beside it in
// PATH.parts/, one small HDF5 file each, written atomically (temporary name, then rename), so a
// kill -9 loses only the chunks in flight and `cmdp plan --resume PATH` continues the build.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cmdp/mdp/row_builder.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

// 2: refinement (parameters, /refined, refine_s); 3: assign_k; 4: the engine in /engine (name and its
// definition's parameters; before, Box2D's options were among /parameters); 5: robust plans (the
// world spread as /scene's "robust" attribute, /persistence; rows may sum below 1). Version 4 files
// are read too (they hold no robust plan). 6: scenes with units and a scale (cmdp/scene.hpp
// SceneUnits; files 4 and 5 are read with scale 1, what their scenes were planned at). 7: entry
// rounds (the entry_rounds parameter, /entry, /refine_successes; older files were planned without:
// entry_rounds 0) and Box2D's length_factor in /engine (older files: 1). 8: adaptive sizing
// (refine_rounds "auto" as -1; target_success, max_refine_rounds, plan_budget, plan_seconds; /sizing's
// attributes: why the rounds ended and the rollouts per round).
constexpr int kArtifactFormatVersion = 8;

struct Provenance {
  std::string cmdp_version;
  std::string git_revision;   // at configure time; "unknown" outside a git checkout
  int threads = 0;            // of the run that finished the plan (per rank)
  int ranks = 1;              // its MPI ranks (files from before ranks were recorded: 1)
  std::size_t resumed_chunks = 0;  // chunks loaded from an interrupted build
};

// What a plan file holds. The scene is parsed from its stored text; its goal regions are those
// the plan was solved for (cmdp resolve replaces them).
struct PlanArtifact {
  Scene scene;
  PlanOptions options;
  EngineInfo engine;           // the engine that built it: make the same one to evaluate or resume
  std::unique_ptr<Plan> plan;  // a partial file has states and actions but no rows or solution
  bool complete = false;
  Provenance provenance;
  std::string digest;          // transitions_digest of the stored MDP (complete files)
  int format_version = kArtifactFormatVersion;  // the file's (4 to 8)
};

// SHA-256 (hex) of the states, actions, option targets and CSR arrays: equal for equal transition
// functions, whatever thread count or interruptions produced them, and whatever goal they were
// solved for (goal flags and values are not part of it).
std::string transitions_digest(const Mdp& mdp);

// Writes a complete plan atomically (PATH.tmp, then rename). Throws InputError(path, ...).
// An InputError if `path` exists and is not a regular file (plan files are renamed into place).
void check_plan_output(const std::string& path);

void write_plan_file(const std::string& path, const Scene& scene, const EngineInfo& engine, const PlanOptions& options,
                     const Plan& plan, const Provenance& provenance);
// Writes a partial plan (sampled states, no transitions) to start a resumable build.
void write_partial_plan_file(const std::string& path, const Scene& scene, const EngineInfo& engine,
                             const PlanOptions& options, const Plan& plan);
// Reads and validates a plan file; any problem is an InputError naming the file and what is wrong.
PlanArtifact read_plan_file(const std::string& path);
// The same for a plan file whose build is complete, or an InputError saying how to finish it.
PlanArtifact read_complete_plan(const std::string& path);

// The chunk journal of a partial plan at `plan_path`: PLAN_PATH.parts/chunk-NNNNNN.h5.
class ChunkDirectory : public RowJournal {
 public:
  // `tag` identifies the build (e.g. a digest of the partial file's states and parameters);
  // chunks with another tag are refused.
  ChunkDirectory(std::string plan_path, std::string tag);
  bool load(RowChunk& chunk) override;
  void save(const RowChunk& chunk) override;
  std::size_t loaded() const { return loaded_; }  // chunks found and loaded so far
  const std::string& directory() const { return dir_; }
  void remove_all();  // after the complete plan was written

 private:
  std::string chunk_path(std::size_t stage, std::size_t index) const;
  std::string dir_, tag_;
  std::size_t loaded_ = 0;
};

// How many chunks of the sampled states (stage 0) are saved beside the plan at `plan_path`.
std::size_t saved_chunks(const std::string& plan_path);

// The tag a partial plan's chunks carry: a digest of its method, engine, parameters and states.
std::string build_tag(const Plan& plan, const EngineInfo& engine, const PlanOptions& options);

}  // namespace cmdp
