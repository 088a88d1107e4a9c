// The parameter registry: one list drives plan files, flags, cmdp info and the reports.
#include <gtest/gtest.h>

#include <set>

#include <filesystem>

#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/parameters.hpp"
#include "cmdp/scene.hpp"

using namespace cmdp;

TEST(Method, NamesRoundTrip) {
  for (Method m : {Method::Full, Method::Composite, Method::Sarsa, Method::Waypoint})
    EXPECT_EQ(parse_method(to_string(m)), m);
  EXPECT_FALSE(parse_method("Full").has_value());
  EXPECT_FALSE(parse_method("").has_value());
  EXPECT_EQ(method_names(), "full | composite | sarsa | waypoint");
}

TEST(Parameters, NamesAndFlagsAreUniqueAndEveryDefaultIsValid) {
  std::set<std::string> names, flags;
  for (const Parameter& p : parameters()) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_TRUE(flags.insert(p.flag).second) << p.flag;
    EXPECT_EQ(p.flag.rfind("--", 0), 0u) << p.flag;
    EXPECT_FALSE(p.methods.empty()) << p.name;
    EXPECT_EQ(find_parameter(p.name), &p);
    for (Method m : p.methods) {
      PlanOptions o = default_options(m);
      EXPECT_NO_THROW(set_parameter(o, p, p.get(default_options(m)))) << p.name << " default of " << to_string(m);
    }
  }
  EXPECT_EQ(find_parameter("no_such"), nullptr);
}

TEST(Parameters, MethodDefaultsLiveInTheLibrary) {
  EXPECT_EQ(default_options(Method::Full).samples, 25000u);
  EXPECT_EQ(default_options(Method::Full).samples_per_action, 24);
  EXPECT_EQ(default_options(Method::Composite).samples, 5000u);
  EXPECT_EQ(default_options(Method::Composite).samples_per_action, 8);
  const Parameter& samples = *find_parameter("samples");
  EXPECT_EQ(default_text(samples, {Method::Full, Method::Composite, Method::Sarsa}), "25000 (full, sarsa), 5000 (composite)");
  EXPECT_EQ(default_text(*find_parameter("depth"), {Method::Composite}), "2");
}

// A scene's plan block sits between the method's defaults and what the caller gives: only its own
// method's entries apply, and the command line overrides them.
TEST(Parameters, ASceneCarriesItsOwnPlanDefaults) {
  const Scene scene = parse_scene(
      "name: p\nbody: [[[-0.25, -1.0], [0.25, -1.0], [0.25, 0.0], [-0.25, 0.0]]]\n"
      "obstacles: [[[-2.6, -1.2], [-0.28, -1.2], [-0.28, 0.0], [-2.6, 0.0]]]\n"
      "workspace: {x: [-2, 2], y: [-0.1, 3], theta: [-0.8, 0.8]}\n"
      "goals: {up: {x: [-0.1, 0.1], y: [1.5, 2.0], theta: [-0.2, 0.2]}}\n"
      "start: {x: [-0.5, 0.5], y: [2.2, 2.6], theta: [-0.1, 0.1]}\n"
      "physics: {friction: 0.5, dt: 0.1, substeps: 10}\n"
      "plan: {composite: {samples: 700, refine_rounds: 4, tau: measured}, full: {samples: 9000}}\n",
      "p.yaml");
  const PlanOptions c = default_options(Method::Composite, scene);
  EXPECT_EQ(c.samples, 700u);
  EXPECT_EQ(c.composite.refine_rounds, 4);
  EXPECT_EQ(c.composite.tau, TauMode::Measured);
  EXPECT_EQ(c.samples_per_action, default_options(Method::Composite).samples_per_action);  // not in the block
  EXPECT_EQ(default_options(Method::Full, scene).samples, 9000u);
  EXPECT_EQ(default_options(Method::Sarsa, scene).samples, default_options(Method::Sarsa).samples);
  const Scene built_in = load_scene("peg_in_hole");  // SE2 scenes keep the library's defaults (golden digests)
  EXPECT_TRUE(built_in.plan_defaults.empty());
}

// SE3 scenes plan at their space's sizes (space/se3.hpp) unless their block says otherwise:
// peg_in_hole_3d and round_peg_3d (no blocks) plan at 500 samples, M = 4, 4 flights per option and sized
// rounds, and a user's SE3 scene without a block gets the same sizes, not SE2's 5000.
TEST(Parameters, Se3ScenesPlanAtTheSpacesSizes) {
  const Scene square = load_scene("peg_in_hole_3d");
  std::string text = square.text;
  text += "\nplan: {composite: {samples: 500, samples_per_action: 4, option_samples: 4, refine_rounds: auto}}\n";
  const Scene with_block = parse_scene(text, "with_block.yaml");
  const PlanOptions a = default_options(Method::Composite, square), b = default_options(Method::Composite, with_block);
  for (const Parameter& p : parameters())
    if (p.applies_to(Method::Composite)) EXPECT_EQ(to_text(p.get(a)), to_text(p.get(b))) << p.name;
  EXPECT_EQ(a.samples, 500u);
  EXPECT_EQ(a.samples_per_action, 4);
  EXPECT_EQ(a.composite.option_samples, 4);
  EXPECT_EQ(a.composite.refine_rounds, kAutoRounds);
  const PlanOptions round = default_options(Method::Composite, load_scene("round_peg_3d"));  // no block either
  for (const Parameter& p : parameters())
    if (p.applies_to(Method::Composite)) EXPECT_EQ(to_text(p.get(a)), to_text(p.get(round))) << p.name;
  EXPECT_EQ(default_options(Method::Full, square).samples, default_options(Method::Full).samples);  // composite only
}

TEST(Parameters, ValuesAreCheckedWhereTheyEnter) {
  PlanOptions o;
  const Parameter& k = *find_parameter("assign_k");
  EXPECT_THROW(set_parameter(o, k, std::int64_t{0}), std::invalid_argument);
  EXPECT_THROW(set_parameter(o, k, std::int64_t{kMaxAssignK + 1}), std::invalid_argument);
  EXPECT_THROW(set_parameter(o, k, 3.0), std::invalid_argument) << "a real where a whole number belongs";
  set_parameter(o, k, parse_parameter(k, "5"));
  EXPECT_EQ(o.composite.assign_k, 5);
  EXPECT_THROW(parse_parameter(k, "5x"), std::invalid_argument);
  EXPECT_THROW(parse_parameter(k, ""), std::invalid_argument);
  const Parameter& depth = *find_parameter("depth");
  EXPECT_THROW(parse_parameter(depth, "nan"), std::invalid_argument);
  EXPECT_THROW(parse_parameter(depth, "1e999"), std::invalid_argument);
  EXPECT_THROW(set_parameter(o, depth, 25.0), std::invalid_argument);
  const Parameter& samples = *find_parameter("samples");
  EXPECT_THROW(parse_parameter(samples, "-3"), std::invalid_argument);
  EXPECT_THROW(parse_parameter(samples, "99999999999999999999999"), std::invalid_argument);
  const Parameter& tau = *find_parameter("tau");
  EXPECT_THROW(set_parameter(o, tau, std::string("quick")), std::invalid_argument);
  set_parameter(o, tau, parse_parameter(tau, "measured"));
  EXPECT_EQ(o.composite.tau, TauMode::Measured);
  try {
    set_parameter(o, k, std::int64_t{99});
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "must be a whole number from 1 to 32, got 99");
  }
}

// Every plan-file parameter, set away from its default, comes back from the file: the registry is
// what the file holds, nothing kept beside it.
TEST(Parameters, EveryPlanFileParameterRoundTripsThroughThePlanFile) {
  PlanOptions o = default_options(Method::Full);
  o.samples = 40;
  o.goal_samples = 3;
  o.samples_per_action = 2;
  o.action_resolution = 2;
  o.seed = 12345678901234ull;
  o.goal_rows = true;
  o.chunk_states = 17;
  o.tolerance = 3e-6;
  o.max_iterations = 777;
  o.composite.depth = 1.25;
  o.composite.test = ContactTest::Clearance;
  o.composite.decimate_radius = 0.031;
  o.composite.decimate_neighbours = 6;
  o.composite.far_radius = 0.07;
  o.composite.too_far_share = 0.4;
  o.composite.occlusion_radius = 0.06;
  o.composite.max_targets = 9;
  o.composite.max_option_distance = 1.1;
  o.composite.option_samples = 5;
  o.composite.tau = TauMode::Measured;
  o.composite.assign_k = 2;
  o.composite.refine_rounds = 1;
  o.composite.refine_trials = 33;
  o.composite.refine_radius = 0.03;
  o.composite.entry_rounds = 3;
  o.composite.target_success = 0.95;
  o.composite.max_refine_rounds = 5;
  o.composite.plan_budget = 123456;
  o.composite.plan_seconds = 600;
  const PlanOptions defaults;
  std::size_t changed = 0;
  for (const Parameter& p : parameters())
    if (p.in_plan_file()) changed += p.get(o) != p.get(defaults);
  std::size_t in_file = 0;
  for (const Parameter& p : parameters()) in_file += p.in_plan_file();
  ASSERT_EQ(changed, in_file) << "a registry parameter this test does not set away from its default";

  const Scene scene = load_scene("peg_in_hole");
  const auto engine = make_engine(scene);
  const auto plan = plan_full(scene, *engine, o);
  const std::string path = (std::filesystem::temp_directory_path() / "cmdp_registry_roundtrip.h5").string();
  write_plan_file(path, scene, engine->info(), o, *plan, Provenance{});
  const PlanArtifact back = read_plan_file(path);
  for (const Parameter& p : parameters()) {
    if (!p.in_plan_file()) continue;
    EXPECT_EQ(p.get(back.options), p.get(o)) << p.name;
  }
  std::filesystem::remove(path);
}
