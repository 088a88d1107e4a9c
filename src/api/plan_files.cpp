#include "cmdp/api/plan_files.hpp"

#include <filesystem>

#include "cmdp/cluster.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"

namespace cmdp {
namespace {
bool is_root(const RunSettings& run) { return !run.cluster || run.cluster->rank() == 0; }
}  // namespace

void check_output_directory(const std::string& path) {
  const std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
  if (!std::filesystem::is_directory(dir))
    throw InputError(path, 0, "cannot write here: directory " + dir.string() + " does not exist");
}

void check_plan_target(const std::string& path) {
  check_output_directory(path);
  check_plan_output(path);
  if (!std::filesystem::exists(path)) return;
  bool partial = false;
  try {
    partial = !read_plan_file(path).complete;
  } catch (const InputError&) {
    // not a plan (or damaged): overwritten like any output file
  }
  if (partial)
    throw InputError(path, 0,
                     "holds an unfinished build: resume it with 'cmdp plan --resume " + path + "', or delete it and " +
                         path + ".parts to start over");
}

Provenance provenance(int threads) {
  Provenance p;
  p.cmdp_version = CMDP_VERSION;
  p.git_revision = CMDP_GIT_REVISION;
  p.threads = threads;
  return p;
}

std::unique_ptr<Plan> plan_to_file(const std::string& path, const Scene& scene, const Engine& engine,
                                   const PlanOptions& options, Method method, RunSettings run) {
  std::error_code ec;
  if (is_root(run)) std::filesystem::remove_all(path + ".parts", ec);  // chunks of an older, overwritten plan
  auto plan = sample_plan(scene, engine, options, method, run);
  if (is_root(run)) write_partial_plan_file(path, scene, engine.info(), options, *plan);
  build_plan_file(path, scene, engine, options, run, *plan);
  return plan;
}

std::size_t build_plan_file(const std::string& path, const Scene& scene, const Engine& engine,
                            const PlanOptions& options, RunSettings run, Plan& plan) {
  if (!is_root(run)) {  // simulates its share; rank 0 keeps the journal and writes the file
    run.journal = nullptr;
    finish_plan(scene, engine, options, plan, run);
    return 0;
  }
  ChunkDirectory journal(path, build_tag(plan, engine.info(), options));
  run.journal = &journal;
  finish_plan(scene, engine, options, plan, run);
  Provenance prov = provenance(run.threads);
  prov.ranks = run.cluster ? run.cluster->size() : 1;
  prov.resumed_chunks = journal.loaded();
  write_plan_file(path, scene, engine.info(), options, plan, prov);
  journal.remove_all();
  return prov.resumed_chunks;
}

std::size_t resume_plan_file(const std::string& path, PlanArtifact& partial, RunSettings run) {
  if (partial.complete) return 0;
  const auto engine = make_engine(partial.scene, partial.engine, path);
  return build_plan_file(path, partial.scene, *engine, partial.options, run, *partial.plan);
}

BuildProgress build_progress(const std::string& path, const PlanArtifact& partial) {
  const std::size_t states = partial.plan->mdp.num_states(), chunk = partial.options.chunk_states;
  return {saved_chunks(path), (states + chunk - 1) / chunk};  // as build_rows splits the states
}

std::string interrupted_message(const std::string& path, const BuildInterrupted& e) {
  const std::string stage = e.stage ? " (refinement round " + std::to_string(e.stage) + ")" : "";
  return "interrupted: " + std::to_string(e.saved_chunks) + " of " + std::to_string(e.total_chunks) +
         " chunks of transitions" + stage + " are saved in " + path + ".parts\nresume with: cmdp plan --resume " + path;
}

}  // namespace cmdp
