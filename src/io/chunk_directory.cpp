// The chunk journal of a resumable build: PLAN_PATH.parts/, one small HDF5 file per chunk of rows.
#include <filesystem>

#include "cmdp/artifact.hpp"
#include "io/plan_layout.hpp"

namespace cmdp {
using namespace plan_layout;

ChunkDirectory::ChunkDirectory(std::string plan_path, std::string tag) : dir_(plan_path + ".parts"), tag_(std::move(tag)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw InputError(dir_, 0, "cannot create the directory for saved chunks: " + ec.message());
}

// Stage 0 (the sampled states): chunk-NNNNNN.h5; refinement round k: refine-K-chunk-NNNNNN.h5.
std::string ChunkDirectory::chunk_path(std::size_t stage, std::size_t index) const {
  char name[64];
  if (stage == 0) std::snprintf(name, sizeof name, "/chunk-%06zu.h5", index);
  else std::snprintf(name, sizeof name, "/refine-%zu-chunk-%06zu.h5", stage, index);
  return dir_ + name;
}

std::size_t saved_chunks(const std::string& plan_path) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(plan_path + ".parts", ec))
    if (e.path().extension() == ".h5" && e.path().filename().string().rfind("chunk-", 0) == 0) ++n;  // chunk_path's stage 0
  return n;
}

bool ChunkDirectory::load(RowChunk& chunk) {
  const std::string path = chunk_path(chunk.stage, chunk.index);
  if (!std::filesystem::exists(path)) return false;
  const h5::File f = h5::File::open(path);
  if (!f.has("/", "format") || f.get_string("/", "format") != kChunkFormat) f.fail("not a cmdp chunk file");
  if (f.get_string("/", "build") != tag_)
    f.fail("this chunk belongs to another build (other states or parameters); remove " + dir_ + " to start over");
  if (f.get_uint("/", "begin") != chunk.begin || f.get_uint("/", "end") != chunk.end)
    f.fail("this chunk covers other states than expected");
  const std::size_t n = chunk.end - chunk.begin;
  std::vector<std::uint32_t> rows_per_state, options_per_state, dropped, count, next, targets, raw_per_state;
  std::vector<std::int32_t> action;
  std::vector<float> prob, tau, raw;
  if (f.read("/rows_per_state", rows_per_state) != n || f.read("/options_per_state", options_per_state) != n ||
      f.read("/dropped", dropped) != n || f.read("/raw_per_state", raw_per_state) != n)
    f.fail("per-state arrays do not have one entry per state");
  f.read("/raw", raw);
  const std::size_t R = f.read("/action", action);
  if (f.read("/count", count) != R) f.fail("/count and /action differ in length");
  const std::size_t K = f.read("/next", next);
  if (f.read("/prob", prob) != K || f.read("/tau", tau) != K) f.fail("outcome arrays differ in length");
  f.read("/option_targets", targets);
  chunk.rows.assign(n, StateRows{});
  std::size_t r = 0, k = 0, o = 0, w = 0;
  for (std::size_t i = 0; i < n; ++i) {
    StateRows& sr = chunk.rows[i];
    sr.dropped = dropped[i];
    if (w + raw_per_state[i] > raw.size()) f.fail("raw outcome counts exceed the stored outcomes");
    sr.raw.assign(raw.begin() + w, raw.begin() + w + raw_per_state[i]);
    w += raw_per_state[i];
    if (r + rows_per_state[i] > R || o + options_per_state[i] > targets.size()) f.fail("row counts exceed the stored rows");
    for (std::uint32_t j = 0; j < rows_per_state[i]; ++j, ++r) {
      if (k + count[r] > K) f.fail("outcome counts exceed the stored outcomes");
      sr.action.push_back(action[r]);
      sr.count.push_back(count[r]);
      sr.next.insert(sr.next.end(), next.begin() + k, next.begin() + k + count[r]);
      sr.prob.insert(sr.prob.end(), prob.begin() + k, prob.begin() + k + count[r]);
      sr.tau.insert(sr.tau.end(), tau.begin() + k, tau.begin() + k + count[r]);
      k += count[r];
    }
    sr.option_targets.assign(targets.begin() + o, targets.begin() + o + options_per_state[i]);
    o += options_per_state[i];
  }
  if (r != R || k != K || o != targets.size() || w != raw.size()) f.fail("stored rows left over after the last state");
  ++loaded_;
  chunk.stats = {f.get_uint("/", "sim_calls"), f.get_uint("/", "engine_calls")};
  chunk.compute_s = f.get_double("/", "compute_s");
  return true;
}

void ChunkDirectory::save(const RowChunk& chunk) {
  std::vector<std::uint32_t> rows_per_state, options_per_state, dropped, count, next, targets, raw_per_state;
  std::vector<std::int32_t> action;
  std::vector<float> prob, tau, raw;
  for (const StateRows& sr : chunk.rows) {
    raw_per_state.push_back(static_cast<std::uint32_t>(sr.raw.size()));
    raw.insert(raw.end(), sr.raw.begin(), sr.raw.end());
    rows_per_state.push_back(static_cast<std::uint32_t>(sr.action.size()));
    options_per_state.push_back(static_cast<std::uint32_t>(sr.option_targets.size()));
    dropped.push_back(sr.dropped);
    action.insert(action.end(), sr.action.begin(), sr.action.end());
    count.insert(count.end(), sr.count.begin(), sr.count.end());
    next.insert(next.end(), sr.next.begin(), sr.next.end());
    prob.insert(prob.end(), sr.prob.begin(), sr.prob.end());
    tau.insert(tau.end(), sr.tau.begin(), sr.tau.end());
    targets.insert(targets.end(), sr.option_targets.begin(), sr.option_targets.end());
  }
  write_to_then_rename(chunk_path(chunk.stage, chunk.index), [&](h5::File& f) {
    f.set_string("/", "format", kChunkFormat);
    f.set_string("/", "build", tag_);
    f.set_uint("/", "begin", chunk.begin);
    f.set_uint("/", "end", chunk.end);
    f.set_uint("/", "sim_calls", chunk.stats.calls);
    f.set_uint("/", "engine_calls", chunk.stats.engine_calls);
    f.set_double("/", "compute_s", chunk.compute_s);
    f.write("/rows_per_state", rows_per_state);
    f.write("/options_per_state", options_per_state);
    f.write("/dropped", dropped);
    f.write("/action", action);
    f.write("/count", count);
    f.write("/next", next);
    f.write("/prob", prob);
    f.write("/tau", tau);
    f.write("/option_targets", targets);
    f.write("/raw_per_state", raw_per_state);
    f.write("/raw", raw);
  });
}

void ChunkDirectory::remove_all() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

}  // namespace cmdp
