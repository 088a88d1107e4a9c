// The mixed engine ("bullet+mujoco", engines/mixed.hpp): every step is one of its engines' own,
// bit for bit, chosen by the step's arguments, about half from each; its geometry is the first
// engine's; the plan file's record makes the same engine again; bad names are refused.
#include <gtest/gtest.h>

#include <string>

#include "cmdp/engines/engines.hpp"
#include "cmdp/engines/mixed.hpp"
#include "cmdp/error.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/scene.hpp"

using namespace cmdp;

namespace {

std::unique_ptr<Engine> engine_named(const Scene& scene, const std::string& name) {
  EngineOptions o;
  o.name = name;
  return make_engine(scene, o);
}

}  // namespace

TEST(MixedEngine, EachStepIsOneEnginesOwnAboutHalfEach) {
  const Scene scene = load_scene("peg_in_hole_3d");
  const auto mixed = engine_named(scene, "bullet+mujoco");
  EXPECT_EQ(mixed->info().name, "bullet+mujoco");
  const auto sim = mixed->make_simulator(), again = mixed->make_simulator();
  const auto bullet = engine_named(scene, "bullet")->make_simulator();
  const auto mujoco = engine_named(scene, "mujoco")->make_simulator();
  // Pressed into the plate and pushed sideways: the engines' contacts give different poses.
  const Pose p{0.9, 0.9, 1.002, 0.02, -0.01, 0.0};
  const Twist u{0.6, 0.0, -0.8, 0.0, 0.0, 0.0};
  CounterRng rng(7, Stream::Simulate);
  int from_mujoco = 0, differ = 0;
  const int n = 200;
  for (int k = 0; k < n; ++k) {
    Twist noise;
    for (int i = 0; i < 6; ++i) noise[i] = 0.1 * rng.normal();
    const Pose a = sim->propagate(p, u, noise, 0.1);
    const Pose b = bullet->propagate(p, u, noise, 0.1), m = mujoco->propagate(p, u, noise, 0.1);
    const int choice = mixed_engine_choice(p, u, noise, 0.1, 2);
    const Pose& chosen = choice == 0 ? b : m;
    for (int i = 0; i < 6; ++i) ASSERT_EQ(a[i], chosen[i]) << k << " " << i;
    const Pose c = again->propagate(p, u, noise, 0.1);
    for (int i = 0; i < 6; ++i) ASSERT_EQ(a[i], c[i]);  // the arguments decide, not the simulator
    from_mujoco += choice;
    bool d = false;
    for (int i = 0; i < 6; ++i) d = d || b[i] != m[i];
    differ += d;
  }
  EXPECT_GT(differ, n / 2);  // the test is in contact, where the engines part
  // A fair coin over 200 draws is within 65..135 with probability above 0.9999.
  EXPECT_GT(from_mujoco, 65);
  EXPECT_LT(from_mujoco, 135);
  EXPECT_EQ(sim->stats().calls, std::uint64_t(n));
}

TEST(MixedEngine, GeometryIsTheFirstEngines) {
  const Scene scene = load_scene("peg_in_hole_3d");
  const auto sim = engine_named(scene, "mujoco+bullet")->make_simulator();
  const auto mujoco = engine_named(scene, "mujoco")->make_simulator();
  const auto bullet = engine_named(scene, "bullet")->make_simulator();
  const Pose touching{0.0, 0.0, 1.0005, 0, 0, 0}, inside{0.9, 0.9, 0.98, 0, 0, 0};
  // The engines answer differently here (Bullet's clearance counts its skins), so this tells them apart.
  ASSERT_NE(bullet->clearance(touching), mujoco->clearance(touching));
  EXPECT_EQ(sim->clearance(touching), mujoco->clearance(touching));
  EXPECT_EQ(sim->is_valid(inside), mujoco->is_valid(inside));
  const CoerceResult a = sim->coerce(inside, 50), b = mujoco->coerce(inside, 50);
  EXPECT_EQ(a.ok, b.ok);
  EXPECT_EQ(a.iterations, b.iterations);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(a.pose[i], b.pose[i]);
}

TEST(MixedEngine, ThePlanFilesRecordMakesItAgain) {
  const Scene scene = load_scene("peg_in_hole_3d");
  const auto mixed = engine_named(scene, "bullet+dart");
  const EngineInfo info = mixed->info();
  bool prefixed = false;
  for (const auto& [key, value] : info.parameters) prefixed = prefixed || key == "dart.max_substep_motion";
  EXPECT_TRUE(prefixed);
  const auto again = make_engine(scene, info, "plan.h5");
  EXPECT_EQ(again->info().name, info.name);
  EXPECT_EQ(again->info().parameters, info.parameters);
  const auto a = mixed->make_simulator(), b = again->make_simulator();
  const Pose p{0.9, 0.9, 1.002, 0, 0, 0};
  for (double dz : {0.0, 0.1, -0.2, 0.3}) {
    const Twist noise{0.05, -0.02, dz, 0, 0.01, 0};
    const Pose x = a->propagate(p, Twist{0.6, 0, -0.8, 0, 0, 0}, noise, 0.1);
    const Pose y = b->propagate(p, Twist{0.6, 0, -0.8, 0, 0, 0}, noise, 0.1);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(x[i], y[i]);
  }
  EngineInfo stray = info;
  stray.parameters.emplace_back("mujoco.impedance", 0.9);
  try {
    make_engine(scene, stray, "plan.h5");
    FAIL() << "a parameter of no engine of the mix was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'mujoco.impedance' belongs to none of bullet+dart's engines"),
              std::string::npos)
        << e.what();
  }
}

TEST(MixedEngine, BadNamesAreRefused) {
  const Scene scene = load_scene("peg_in_hole_3d");
  const auto refused = [&](const std::string& name, const std::string& why) {
    try {
      engine_named(scene, name);
      ADD_FAILURE() << name << " was taken";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  refused("bullet+bullet", "engine 'bullet+bullet' names bullet twice");
  refused("bullet+box2d", "engine 'box2d' simulates se2 scenes");
  refused("bullet+", "engine '' is no engine of cmdp's");
  refused("bullet+ode", "engine 'ode' is no engine of cmdp's (for this scene: bullet, mujoco, dart)");
}
