// Plan files: round trip, digests across thread counts and interrupted builds, damaged files.
#include <gtest/gtest.h>

#include "cmdp/engines/engines.hpp"
#include "test_support.hpp"
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "cmdp/artifact.hpp"
#include "cmdp/error.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"

namespace fs = std::filesystem;

using namespace cmdp::se2;  // kX, kY, kTheta

namespace {

// The engine information every plan of these tests records: Box2D with its defaults.
const cmdp::EngineInfo kBox2D = cmdp::make_engine(cmdp::load_scene("peg_in_hole"))->info();

cmdp::PlanOptions small_options() {
  cmdp::PlanOptions po;
  po.samples = 600;
  po.goal_samples = 20;
  po.samples_per_action = 4;
  po.seed = 5;
  po.chunk_states = 64;
  return po;
}

fs::path scratch(const std::string& name) {
  // One directory per process: ctest runs each test in its own process, in parallel.
  static const fs::path dir = [] {
    const fs::path d = fs::path(::testing::TempDir()) / ("cmdp_artifact_" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(fs::path(::testing::TempDir()) / ("cmdp_artifact_" + std::to_string(::getpid())), ec);
    });
    return d;
  }();
  return dir / name;
}

cmdp::Provenance test_provenance() {
  cmdp::Provenance p;
  p.cmdp_version = "test";
  p.git_revision = "none";
  p.threads = 2;
  return p;
}

struct Built {
  cmdp::Scene scene = cmdp::load_scene("peg_in_hole");
  std::unique_ptr<cmdp::Plan> plan;
  std::string path;
};

// One small composite plan written once, shared by the tests below.
const Built& composite_plan() {
  static const Built b = [] {
    Built x;
    x.plan = cmdp::plan_composite(x.scene, *cmdp::make_engine(x.scene), small_options());
    x.path = scratch("composite.h5").string();
    cmdp::write_plan_file(x.path, x.scene, kBox2D, small_options(), *x.plan, test_provenance());
    return x;
  }();
  return b;
}

// Modifies a copy of the shared plan file with the HDF5 C API (independently of cmdp's reader).
std::string damaged_copy(const std::string& name, const std::function<void(hid_t)>& damage) {
  const std::string path = scratch(name).string();
  fs::copy_file(composite_plan().path, path, fs::copy_options::overwrite_existing);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  EXPECT_GE(f, 0);
  damage(f);
  H5Fclose(f);
  return path;
}

template <class T>
std::vector<T> read_all(hid_t f, const char* name, hid_t type) {
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  const hid_t s = H5Dget_space(d);
  std::vector<T> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  return v;
}

template <class T>
void replace(hid_t f, const char* name, hid_t type, const std::vector<T>& v, int rank = 1, hsize_t columns = 1) {
  H5Ldelete(f, name, H5P_DEFAULT);
  const hsize_t dims[2] = {v.size() / columns, columns};
  const hid_t s = H5Screate_simple(rank, dims, nullptr);
  const hid_t d = H5Dcreate2(f, name, type, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  H5Sclose(s);
}

void set_int_attribute(hid_t f, const char* object, const char* name, long long value) {
  H5Adelete_by_name(f, object, name, H5P_DEFAULT);
  const hid_t s = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate_by_name(f, object, name, H5T_STD_I64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_LLONG, &value);
  H5Aclose(a);
  H5Sclose(s);
}

void set_string_attribute(hid_t f, const char* object, const char* name, const std::string& value) {
  H5Adelete_by_name(f, object, name, H5P_DEFAULT);
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, value.size());
  const hid_t s = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate_by_name(f, object, name, t, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, t, value.c_str());
  H5Aclose(a);
  H5Sclose(s);
  H5Tclose(t);
}

// The error cmdp gives for `path`, or "" if it reads the file.
std::string read_error(const std::string& path) {
  try {
    cmdp::read_plan_file(path);
  } catch (const cmdp::InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e.what();
  }
  return "";
}

int cli_exit_code(const std::string& args) {
  const std::string cmd = std::string(CMDP_EXE) + " " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(Artifact, RoundTripKeepsEveryArray) {
  const Built& b = composite_plan();
  const cmdp::PlanArtifact a = cmdp::read_plan_file(b.path);
  ASSERT_TRUE(a.complete);
  const cmdp::Mdp& m = a.plan->mdp;
  const cmdp::Mdp& o = b.plan->mdp;
  EXPECT_EQ(a.plan->method, cmdp::Method::Composite);
  EXPECT_EQ(a.scene.text, b.scene.text);
  EXPECT_EQ(a.options.samples, 600u);
  EXPECT_EQ(a.options.seed, 5u);
  EXPECT_EQ(a.options.samples_per_action, 4);
  ASSERT_EQ(m.num_states(), o.num_states());
  for (std::size_t s = 0; s < m.num_states(); ++s) {
    EXPECT_EQ(m.states[s][kX], o.states[s][kX]);
    EXPECT_EQ(m.states[s][kTheta], o.states[s][kTheta]);
  }
  EXPECT_EQ(m.goal, o.goal);
  EXPECT_EQ(m.option_target, o.option_target);
  EXPECT_EQ(m.state_rows, o.state_rows);
  EXPECT_EQ(m.row_action, o.row_action);
  EXPECT_EQ(m.row_outcomes, o.row_outcomes);
  EXPECT_EQ(m.next, o.next);
  EXPECT_EQ(m.prob, o.prob);
  EXPECT_EQ(m.tau, o.tau);
  EXPECT_EQ(a.plan->solution.value, b.plan->solution.value);
  EXPECT_EQ(a.plan->solution.policy, b.plan->solution.policy);
  EXPECT_EQ(a.plan->stats.calls, b.plan->stats.calls);
  EXPECT_EQ(a.digest, cmdp::transitions_digest(o));
  EXPECT_EQ(a.digest.size(), 64u);
  EXPECT_EQ(a.plan->executor.flight.max_steps, b.plan->executor.flight.max_steps);
}

TEST(Artifact, DigestIsTheSameForOneAndTwoThreads) {
  const cmdp::Scene scene = cmdp::load_scene("peg_in_hole");
  const auto engine = cmdp::make_engine(scene);
  for (cmdp::Method method : {cmdp::Method::Full, cmdp::Method::Composite}) {
    cmdp::PlanOptions one = small_options(), two = small_options();
    two.chunk_states = 17;  // chunking must not matter either
    const auto plan = [&](const cmdp::PlanOptions& po, int threads) {
      return cmdp::make_plan(scene, *engine, po, method, cmdp_test::threads(threads));
    };
    const auto p1 = plan(one, 1), p2 = plan(two, 2);
    EXPECT_EQ(cmdp::transitions_digest(p1->mdp), cmdp::transitions_digest(p2->mdp)) << cmdp::to_string(method);
    EXPECT_EQ(p1->stats.calls, p2->stats.calls) << cmdp::to_string(method);
  }
}

// A journal that asks to stop once `after` chunks of stage `stage` are saved, as a SIGINT would.
class StoppingJournal : public cmdp::RowJournal {
 public:
  StoppingJournal(cmdp::ChunkDirectory& inner, std::atomic<bool>& stop, std::size_t after, std::size_t stage = 0)
      : inner_(inner), stop_(stop), after_(after), stage_(stage) {}
  bool load(cmdp::RowChunk& c) override { return inner_.load(c); }
  void save(const cmdp::RowChunk& c) override {
    inner_.save(c);
    if (c.stage == stage_ && ++saved_ >= after_) stop_.store(true);
  }

 private:
  cmdp::ChunkDirectory& inner_;
  std::atomic<bool>& stop_;
  std::size_t after_, stage_, saved_ = 0;
};

// Builds `plan` into `path`'s chunk directory until `after` chunks of `stage` are saved; returns the
// interruption (its saved count includes the chunks that were in flight when the stop came).
cmdp::BuildInterrupted build_until_stopped(const cmdp::Scene& scene, const cmdp::PlanOptions& opt, cmdp::Plan& plan,
                                           const std::string& path, std::size_t after, std::size_t stage) {
  cmdp::ChunkDirectory dir(path, cmdp::build_tag(plan, kBox2D, opt));
  std::atomic<bool> stop{false};
  StoppingJournal journal(dir, stop, after, stage);
  try {
    cmdp::finish_plan(scene, *cmdp::make_engine(scene), opt, plan, cmdp_test::journalled(&journal, &stop));
  } catch (const cmdp::BuildInterrupted& e) {
    return e;
  }
  ADD_FAILURE() << "the build was not interrupted";
  return cmdp::BuildInterrupted(0, 0, stage);
}

// The partial plan file at `path` read back and its build finished from its journal, on one thread
// (another thread count than the interrupted build's).
struct Resumed {
  cmdp::PlanArtifact art;
  std::size_t loaded = 0;  // chunks the journal gave
};
Resumed resume_on_one_thread(const std::string& path) {
  Resumed r{cmdp::read_plan_file(path)};
  EXPECT_FALSE(r.art.complete);
  cmdp::ChunkDirectory dir(path, cmdp::build_tag(*r.art.plan, kBox2D, r.art.options));
  cmdp::finish_plan(r.art.scene, *cmdp::make_engine(r.art.scene, r.art.engine, path), r.art.options, *r.art.plan,
                    cmdp_test::journalled(&dir, nullptr, 1));
  r.loaded = dir.loaded();
  return r;
}

TEST(Artifact, InterruptedAndResumedBuildHasTheSameDigest) {
  const cmdp::Scene scene = cmdp::load_scene("peg_in_hole");
  const std::string path = scratch("resumed.h5").string();
  fs::remove_all(path + ".parts");
  const cmdp::PlanOptions opt = small_options();
  auto plan = cmdp::sample_plan(scene, *cmdp::make_engine(scene), opt, cmdp::Method::Composite);
  cmdp::write_partial_plan_file(path, scene, kBox2D, opt, *plan);
  const cmdp::BuildInterrupted stopped = build_until_stopped(scene, opt, *plan, path, 3, 0);
  EXPECT_EQ(stopped.stage, 0u);
  EXPECT_GE(stopped.saved_chunks, 3u);
  EXPECT_LT(stopped.saved_chunks, stopped.total_chunks);
  const Resumed resumed = resume_on_one_thread(path);
  const cmdp::PlanArtifact& partial = resumed.art;
  EXPECT_EQ(resumed.loaded, stopped.saved_chunks);  // the saved chunks were loaded, not simulated again

  const auto whole = cmdp::plan_composite(scene, *cmdp::make_engine(scene), opt);
  EXPECT_EQ(cmdp::transitions_digest(partial.plan->mdp), cmdp::transitions_digest(whole->mdp));
  EXPECT_EQ(partial.plan->stats.calls, whole->stats.calls);
  EXPECT_EQ(partial.plan->solution.value, whole->solution.value);
}

// Stopped inside the first refinement round: the sampled states' chunks and the round's first
// chunk are kept, the rollouts are run again (they are deterministic) and the resumed plan equals
// the uninterrupted one.
TEST(Artifact, BuildInterruptedDuringRefinementResumes) {
  const cmdp::Scene scene = cmdp::load_scene("peg_in_hole");
  const std::string path = scratch("refining.h5").string();
  fs::remove_all(path + ".parts");
  cmdp::PlanOptions opt = small_options();
  opt.chunk_states = 16;
  auto plan = cmdp::sample_plan(scene, *cmdp::make_engine(scene), opt, cmdp::Method::Composite);
  const std::size_t sampled = plan->mdp.num_states();
  cmdp::write_partial_plan_file(path, scene, kBox2D, opt, *plan);
  const cmdp::BuildInterrupted stopped = build_until_stopped(scene, opt, *plan, path, 1, /*stage=*/1);
  EXPECT_EQ(stopped.stage, 1u);
  EXPECT_GE(stopped.saved_chunks, 1u);
  EXPECT_LT(stopped.saved_chunks, stopped.total_chunks);
  ASSERT_EQ(cmdp::read_plan_file(path).plan->mdp.num_states(), sampled);  // the partial file holds the sampled states
  const Resumed resumed = resume_on_one_thread(path);
  const cmdp::PlanArtifact& partial = resumed.art;
  EXPECT_EQ(resumed.loaded, (sampled + opt.chunk_states - 1) / opt.chunk_states + stopped.saved_chunks);

  const auto whole = cmdp::plan_composite(scene, *cmdp::make_engine(scene), opt);
  ASSERT_EQ(whole->refined.size(), 2u);
  EXPECT_GT(whole->refined[0], 0u);
  EXPECT_EQ(partial.plan->refined, whole->refined);
  EXPECT_EQ(cmdp::transitions_digest(partial.plan->mdp), cmdp::transitions_digest(whole->mdp));
  EXPECT_EQ(partial.plan->stats.calls, whole->stats.calls);
  EXPECT_EQ(partial.plan->solution.value, whole->solution.value);
}

// The deep hole with few contact samples grows where the goal is entered (tests/mdp/entry_states.cpp):
// most of its second (and last) refinement round's rollouts fail, so that round (stage 2 of the build)
// adds the entry states beside its own.
TEST(Artifact, BuildInterruptedDuringAnEntryRoundResumes) {
  const cmdp::Scene scene = cmdp::load_scene(std::string(CMDP_TEST_DATA_DIR) + "/deep_hole.yaml");
  const std::string path = scratch("entering.h5").string();
  fs::remove_all(path + ".parts");
  cmdp::PlanOptions opt = cmdp_test::plan_options(30, 0, 2);
  opt.chunk_states = 64;
  auto plan = cmdp::sample_plan(scene, *cmdp::make_engine(scene), opt, cmdp::Method::Composite);
  cmdp::write_partial_plan_file(path, scene, kBox2D, opt, *plan);
  const cmdp::BuildInterrupted stopped = build_until_stopped(scene, opt, *plan, path, 1, /*stage=*/2);
  EXPECT_EQ(stopped.stage, 2u);
  EXPECT_LT(stopped.saved_chunks, stopped.total_chunks);
  const Resumed resumed = resume_on_one_thread(path);
  const cmdp::PlanArtifact& partial = resumed.art;

  const auto whole = cmdp::plan_composite(scene, *cmdp::make_engine(scene), opt);
  ASSERT_EQ(whole->entry.size(), 1u);
  EXPECT_EQ(partial.plan->entry, whole->entry);
  EXPECT_EQ(partial.plan->refined, whole->refined);
  EXPECT_EQ(cmdp::transitions_digest(partial.plan->mdp), cmdp::transitions_digest(whole->mdp));
  EXPECT_EQ(partial.plan->stats.calls, whole->stats.calls);
  const std::string file = scratch("entered.h5").string();
  cmdp::write_plan_file(file, scene, kBox2D, opt, *whole, test_provenance());
  EXPECT_EQ(cmdp::read_plan_file(file).plan->entry, whole->entry);
}

// Plan files from before entry rounds (format 6 and older) were planned without them; a format 7
// file must say.
TEST(Artifact, AFileWithoutEntryRoundsReadsAsPlannedWithout) {
  const auto without_entry_rounds = [](hid_t f) { H5Adelete_by_name(f, "/parameters", "entry_rounds", H5P_DEFAULT); };
  const std::string older = damaged_copy("format6.h5", [&](hid_t f) {
    without_entry_rounds(f);
    set_int_attribute(f, "/", "format_version", 6);
  });
  EXPECT_EQ(cmdp::read_plan_file(older).options.composite.entry_rounds, 0);
  EXPECT_EQ(cmdp::read_plan_file(composite_plan().path).options.composite.entry_rounds, 2);
  EXPECT_THROW(cmdp::read_plan_file(damaged_copy("no_entry.h5", without_entry_rounds)), cmdp::InputError);
}

TEST(Artifact, ChunksOfAnotherBuildAreRefused) {
  const cmdp::Scene scene = cmdp::load_scene("peg_in_hole");
  const std::string path = scratch("foreign.h5").string();
  fs::remove_all(path + ".parts");
  cmdp::PlanOptions opt = small_options();
  auto plan = cmdp::sample_plan(scene, *cmdp::make_engine(scene), opt, cmdp::Method::Full);
  {
    cmdp::ChunkDirectory dir(path, cmdp::build_tag(*plan, kBox2D, opt));
    std::atomic<bool> stop{false};
    StoppingJournal journal(dir, stop, 1);
    EXPECT_THROW(cmdp::finish_plan(scene, *cmdp::make_engine(scene), opt, *plan, cmdp_test::journalled(&journal, &stop)),
                 cmdp::BuildInterrupted);
  }
  opt.samples_per_action = 5;  // another build: its chunks must not be mixed in
  cmdp::ChunkDirectory other(path, cmdp::build_tag(*plan, kBox2D, opt));
  try {
    cmdp::finish_plan(scene, *cmdp::make_engine(scene), opt, *plan, cmdp_test::journalled(&other, nullptr));
    FAIL() << "foreign chunk accepted";
  } catch (const cmdp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("belongs to another build"), std::string::npos) << e.what();
  }
}

struct Damage {
  const char* name;
  std::function<std::string()> make;  // returns the damaged file's path
  const char* expected;               // part of the message
};

TEST(Artifact, DamagedFilesGetClearErrors) {
  const std::string good = composite_plan().path;
  const std::vector<Damage> corpus = {
      {"inflated shape",
       [&] {
         // The shape field of /states (the state count as 8 little-endian bytes in the dataset's
         // header) raised to 2^40: read naively, a request for 26 TB. cmdp writes the 1.10 format,
         // whose header checksum catches it; in a 1.8-format file the size check against the
         // stored bytes does ("claims ... rows", fuzz/corpus/plan_file/regression_*).
         const std::string p = scratch("inflated.h5").string();
         std::ifstream in(good, std::ios::binary);
         std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
         const std::uint64_t states = composite_plan().plan->mdp.num_states(), huge = std::uint64_t{1} << 40;
         const std::size_t at = bytes.find(std::string(reinterpret_cast<const char*>(&states), 8));
         EXPECT_NE(at, std::string::npos);
         bytes.replace(at, 8, std::string(reinterpret_cast<const char*>(&huge), 8));
         std::ofstream(p, std::ios::binary) << bytes;
         return p;
       },
       "incorrect metadata checksum"},
      {"not HDF5",
       [] {
         const std::string p = scratch("text.h5").string();
         std::ofstream(p) << "states: [1, 2, 3]\n";
         return p;
       },
       "not an HDF5 file"},
      {"truncated",
       [&] {
         const std::string p = scratch("truncated.h5").string();
         std::ifstream in(good, std::ios::binary);
         std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
         std::ofstream(p, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
         return p;
       },
       "truncated"},
      {"empty", [] {
         const std::string p = scratch("empty.h5").string();
         std::ofstream{p};
         return p;
       },
       "not an HDF5 file"},
      {"HDF5 but not a plan",
       [] {
         const std::string p = scratch("other.h5").string();
         const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
         H5Pset_libver_bounds(fapl, H5F_LIBVER_V110, H5F_LIBVER_V110);
         const hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
         H5Fclose(f);
         H5Pclose(fapl);
         return p;
       },
       "not a cmdp plan"},
      {"1.8 file format",
       [] {
         const std::string p = scratch("old_format.h5").string();
         const hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);  // no checksums
         H5Fclose(f);
         return p;
       },
       "written in the HDF5 1.8 file format (superblock version 0)"},
      {"format version",
       [] { return damaged_copy("version.h5", [](hid_t f) { set_int_attribute(f, "/", "format_version", 99); }); },
       "format version 99 is not supported"},
      {"missing dataset",
       [] { return damaged_copy("missing.h5", [](hid_t f) { H5Ldelete(f, "/transitions/next", H5P_DEFAULT); }); },
       "missing dataset /transitions/next"},
      {"missing attribute",
       [] { return damaged_copy("noattr.h5", [](hid_t f) { H5Adelete_by_name(f, "/parameters", "seed", H5P_DEFAULT); }); },
       "missing attribute 'seed' of /parameters"},
      {"parameter out of range",
       [] { return damaged_copy("assignk.h5", [](hid_t f) { set_int_attribute(f, "/parameters", "assign_k", 99); }); },
       "parameter assign_k out of range: it must be a whole number from 1 to 32, got 99"},
      {"unknown choice",
       [] { return damaged_copy("tau.h5", [](hid_t f) { set_string_attribute(f, "/parameters", "tau", "quick"); }); },
       "parameter tau out of range: it must be one of distance, measured, got quick"},
      {"method without plan files",
       [] { return damaged_copy("sarsa.h5", [](hid_t f) { set_string_attribute(f, "/", "method", "sarsa"); }); },
       "method 'sarsa' is not one that writes plan files"},
      {"solve status",
       [] { return damaged_copy("status.h5", [](hid_t f) { set_string_attribute(f, "/solution", "status", "done"); }); },
       "/solution status 'done' is neither converged nor iteration_limit"},
      {"offsets out of range",
       [] {
         return damaged_copy("offsets.h5", [](hid_t f) {
           auto v = read_all<std::uint64_t>(f, "/transitions/row_outcomes", H5T_NATIVE_UINT64);
           v.back() += 7;
           replace(f, "/transitions/row_outcomes", H5T_NATIVE_UINT64, v);
         });
       },
       "inconsistent transitions"},
      {"next state out of range",
       [] {
         return damaged_copy("next.h5", [](hid_t f) {
           auto v = read_all<std::uint32_t>(f, "/transitions/next", H5T_NATIVE_UINT32);
           v[3] = 4000000000u;
           replace(f, "/transitions/next", H5T_NATIVE_UINT32, v);
         });
       },
       "leads to state"},
      {"probabilities",
       [] {
         return damaged_copy("prob.h5", [](hid_t f) {
           auto v = read_all<float>(f, "/transitions/prob", H5T_NATIVE_FLOAT);
           for (float& p : v) p *= 0.9f;
           replace(f, "/transitions/prob", H5T_NATIVE_FLOAT, v);
         });
       },
       "sum to"},
      {"shape",
       [] {
         return damaged_copy("shape.h5", [](hid_t f) {
           auto v = read_all<double>(f, "/states", H5T_NATIVE_DOUBLE);
           v.resize(v.size() / 3 * 2);
           replace(f, "/states", H5T_NATIVE_DOUBLE, v, 2, 2);
         });
       },
       "/states has shape"},
      {"element type",
       [] {
         return damaged_copy("type.h5", [](hid_t f) {
           auto v = read_all<float>(f, "/transitions/tau", H5T_NATIVE_FLOAT);
           std::vector<std::int32_t> ints(v.begin(), v.end());
           replace(f, "/transitions/tau", H5T_NATIVE_INT32, ints);
         });
       },
       "wrong element type"},
      {"policy row",
       [] {
         return damaged_copy("policy.h5", [](hid_t f) {
           auto v = read_all<std::int64_t>(f, "/solution/policy", H5T_NATIVE_INT64);
           for (auto& r : v)
             if (r >= 0) {
               r = 1000000000;
               break;
             }
           replace(f, "/solution/policy", H5T_NATIVE_INT64, v);
         });
       },
       "which is not one of its rows"},
      {"altered arrays",
       [] {
         return damaged_copy("altered.h5", [](hid_t f) {
           auto v = read_all<float>(f, "/transitions/tau", H5T_NATIVE_FLOAT);
           v[0] += 1.0f;  // still a valid MDP, but not the one the digest describes
           replace(f, "/transitions/tau", H5T_NATIVE_FLOAT, v);
         });
       },
       "transitions_digest does not match"},
  };
  for (const Damage& d : corpus) {
    const std::string path = d.make();
    const std::string msg = read_error(path);
    EXPECT_NE(msg.find(d.expected), std::string::npos) << d.name << ": got '" << msg << "'";
    EXPECT_NE(msg.find(path), std::string::npos) << d.name << ": the message must name the file";
    EXPECT_EQ(cli_exit_code("info " + path), 2) << d.name;
    EXPECT_EQ(cli_exit_code("evaluate --trials 1 " + path), 2) << d.name;
  }
  EXPECT_EQ(cli_exit_code("info " + scratch("does-not-exist.h5").string()), 2);
}

// Every plan-file input the fuzzer kept (fuzz/corpus/plan_file: seeds and regressions of fixed
// crashes) reads to a plan or to an InputError naming the file.
TEST(Artifact, FuzzCorpusReadsOrFailsCleanly) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(CMDP_SOURCE_DIR) / "fuzz/corpus/plan_file")) {
    ++files;
    try {
      cmdp::read_plan_file(entry.path().string());
    } catch (const cmdp::InputError& e) {
      EXPECT_EQ(e.file(), entry.path().string());
    }
  }
  EXPECT_GE(files, 3);
}
