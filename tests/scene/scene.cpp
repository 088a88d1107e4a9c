#include "cmdp/scene.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "cmdp/error.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/engines/box2d.hpp"
#include "cmdp/engines/engines.hpp"

using namespace cmdp;
using namespace cmdp::se2;  // kX, kY, kTheta: these tests are about SE2 scenes
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Expectation {
  int line;
  std::string text;
};

// First line of every corpus file: "# expect: LINE MESSAGE-PART".
Expectation expectation(const fs::path& p) {
  std::ifstream in(p);
  std::string header;
  std::getline(in, header);
  const std::string tag = "# expect: ";
  EXPECT_EQ(header.rfind(tag, 0), 0u) << p;
  std::istringstream rest(header.substr(tag.size()));
  Expectation e{};
  rest >> e.line;
  std::getline(rest, e.text);
  e.text.erase(0, e.text.find_first_not_of(' '));
  return e;
}

std::vector<fs::path> bad_scenes() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(CMDP_TEST_DATA_DIR) / "bad_scenes"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST(Scene, BuiltinScenesLoadWithValidStartRegions) {
  ASSERT_EQ(builtin_scenes().size(), 5u);
  for (const auto& b : builtin_scenes()) {
    SCOPED_TRACE(b.name);
    const Scene s = load_scene(b.name);
    EXPECT_EQ(s.name, b.name);
    EXPECT_FALSE(s.goals.empty());
    const auto engine = make_engine(s);
    const auto checker = engine->make_checker();
    const GeometryChecker& sim = *checker;
    CounterRng rng(5, Stream::Validation);
    int valid = 0;
    for (int i = 0; i < 400; ++i) {
      const Pose p = s.space->sample(s.start, rng);
      valid += sim.is_valid(p) ? 1 : 0;
      EXPECT_LT(s.goal_index(p), 0) << "start poses must not already be in a goal";
    }
    EXPECT_EQ(valid, 400) << "start regions of built-in scenes are entirely in free space";
    for (const auto& g : s.goals) EXPECT_TRUE(sim.is_valid(g.center())) << g.name;
  }
  const Scene corridor = load_scene("narrow_corridor");
  ASSERT_EQ(corridor.goals.size(), 2u);
  EXPECT_EQ(corridor.goals[0].name, "angled_first");
  EXPECT_EQ(corridor.goals[1].name, "blunt_first");
}

TEST(Scene, EveryShippedSceneIsABuiltinThatLoadsAsItsFile) {
  // Every scenes/*.yaml is compiled in (a file left out of CMDP_SCENES is not), and the compiled
  // text reads as the same scene as the file does (the text survives CMake's embedding).
  std::set<std::string> shipped, builtin;
  for (const auto& e : fs::directory_iterator(fs::path(CMDP_SOURCE_DIR) / "scenes"))
    if (e.path().extension() == ".yaml") shipped.insert(e.path().stem().string());
  for (const auto& b : builtin_scenes()) {
    builtin.insert(b.name);
    EXPECT_EQ(std::string(b.file), "scenes/" + std::string(b.name) + ".yaml");
    const Scene compiled = load_scene(b.name);
    const Scene from_file = load_scene((fs::path(CMDP_SOURCE_DIR) / b.file).string());
    EXPECT_EQ(compiled.name, b.name);
    EXPECT_EQ(compiled.text, from_file.text) << b.name;
    EXPECT_EQ(compiled.space->name(), from_file.space->name()) << b.name;
    EXPECT_EQ(compiled.goals.size(), from_file.goals.size()) << b.name;
    EXPECT_EQ(compiled.body_radius(), from_file.body_radius()) << b.name;
    EXPECT_EQ(compiled.plan_defaults.size(), from_file.plan_defaults.size()) << b.name;
  }
  EXPECT_EQ(shipped, builtin);
}

TEST(Scene, DocumentedExampleParses) {
  const Scene s = load_scene(std::string(CMDP_TEST_DATA_DIR) + "/example_scene.yaml");
  EXPECT_EQ(s.polygons().body.size(), 2u);
  EXPECT_EQ(s.goals.size(), 2u);
  EXPECT_DOUBLE_EQ(s.noise.sigma[2], 0.1);
  EXPECT_EQ(s.physics.substeps, 12);
  // The doc embeds the same file.
  EXPECT_NE(read(fs::path(CMDP_SOURCE_DIR) / "docs/scene-format.md").find(read(std::string(CMDP_TEST_DATA_DIR) + "/example_scene.yaml")),
            std::string::npos);
}

TEST(Scene, ClockwisePolygonsAreAcceptedAndNormalised) {
  std::string text = read(fs::path(CMDP_SOURCE_DIR) / "scenes/peg_in_hole.yaml");
  const std::string ccw = "[[-0.25, -1.0], [0.25, -1.0], [0.25, 0.0], [-0.25, 0.0]]";
  const std::string cw = "[[-0.25, 0.0], [0.25, 0.0], [0.25, -1.0], [-0.25, -1.0]]";
  text.replace(text.find(ccw), ccw.size(), cw);
  const Scene s = parse_scene(text, "cw.yaml");
  EXPECT_GT(signed_area(s.polygons().body[0]), 0.0);
  EXPECT_NEAR(signed_area(s.polygons().body[0]), 0.5, 1e-12);
}

TEST(Scene, EveryBadSceneGetsItsMessageAndLine) {
  const auto files = bad_scenes();
  ASSERT_GE(files.size(), 30u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.filename().string());
    const Expectation e = expectation(f);
    try {
      load_scene(f.string());
      ADD_FAILURE() << "accepted a bad scene";
    } catch (const InputError& err) {
      EXPECT_EQ(err.line(), e.line) << err.what();
      EXPECT_NE(std::string(err.what()).find(e.text), std::string::npos) << err.what();
      EXPECT_EQ(std::string(err.what()).rfind(f.string() + ":" + std::to_string(e.line) + ": error: ", 0), 0u)
          << err.what();
    }
  }
}

TEST(Scene, CliExitsWithCode2OnEveryBadScene) {
  for (const auto& f : bad_scenes()) {
    const std::string cmd = std::string(CMDP_EXE) + " simulate --scene '" + f.string() +
                            "' --pose 0,2,0 --command 0,0,0 >/dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << f;
    EXPECT_EQ(WEXITSTATUS(status), 2) << f;
  }
}

TEST(Scene, UnknownSceneNameListsTheBuiltins) {
  try {
    load_scene("no_such_scene");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("peg_in_hole"), std::string::npos);
  }
}
