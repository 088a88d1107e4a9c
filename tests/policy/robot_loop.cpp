// The robot's side of a decision (cmdp/policy/robot_frames.hpp, robot_loop.hpp): the tool's twist
// moves the pivot as the plan's twist does, whatever the frames; every safety limit stops with a
// fault, latched until reset; and over a million adversarial decisions no command leaves the limits.
#include "cmdp/policy/robot_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "cmdp/error.hpp"
#include "cmdp/space/se2.hpp"
#include "cmdp/space/se3.hpp"

using namespace cmdp;

namespace {

// The tool moved for h by `twist` in `axes` (first order in h, exact for h -> 0).
Pose moved_tool(const StateSpace& space, const Pose& tool, const Twist& twist, TwistAxes axes, double h) {
  Pose out = tool;
  if (space.dim() == 3) {
    const double c = std::cos(tool[2]), s = std::sin(tool[2]);
    const double vx = axes == TwistAxes::Tool ? c * twist[0] - s * twist[1] : twist[0];
    const double vy = axes == TwistAxes::Tool ? s * twist[0] + c * twist[1] : twist[1];
    return {tool[0] + h * vx, tool[1] + h * vy, tool[2] + h * twist[2]};
  }
  const se3::Quat q = se3::quat_from_rotvec(&tool.q[3]);
  const double turn[3] = {h * twist[3], h * twist[4], h * twist[5]};
  const se3::Quat dq = se3::quat_from_rotvec(turn);
  Vec3 v{twist[0], twist[1], twist[2]};
  if (axes == TwistAxes::Tool) {  // the tool's axes: rotate v into the base frame, turn on the right
    const se3::Quat r = se3::quat_multiply(se3::quat_multiply(q, {0.0, v.x, v.y, v.z}), se3::quat_conjugate(q));
    v = {r[1], r[2], r[3]};
  }
  for (int i = 0; i < 3; ++i) out[i] = tool[i] + h * (i == 0 ? v.x : i == 1 ? v.y : v.z);
  se3::rotvec_from_quat(axes == TwistAxes::Tool ? se3::quat_multiply(q, dq) : se3::quat_multiply(dq, q), &out.q[3]);
  return out;
}

Pose random_pose(std::mt19937_64& rng, int dim, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread), a(-0.8, 0.8);
  Pose p;
  for (int i = 0; i < dim; ++i) p[i] = (dim == 3 ? i < 2 : i < 3) ? u(rng) : a(rng);
  return p;
}

// A controller that answers whatever it is told to.
struct Scripted final : Controller {
  Twist next;
  Twist act(const Pose&) override { return next; }
};

Scene peg_scene() { return load_scene("peg_in_hole"); }

}  // namespace

// Moving the tool by its twist for a short time moves the pivot (through the frames) as the plan's
// twist moves it in the scene: SE2 and SE3, base and tool axes, 200 random frames each.
TEST(RobotFrames, TheToolsTwistMovesThePivotAsThePlansTwist) {
  const Se2Space se2(0.5);
  const Se3Space se3(1.0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const StateSpace* space : {static_cast<const StateSpace*>(&se2), static_cast<const StateSpace*>(&se3)}) {
    for (TwistAxes axes : {TwistAxes::Base, TwistAxes::Tool}) {
      for (int k = 0; k < 200; ++k) {
        RobotFrames f;
        f.scene_in_base = random_pose(rng, space->dim(), 2.0);
        f.pivot_in_tool = random_pose(rng, space->dim(), 0.5);
        f.twist_in = axes;
        const Pose tool = random_pose(rng, space->dim(), 2.0);
        Twist pivot_twist;
        for (int i = 0; i < space->twist_dim(); ++i) pivot_twist[i] = u(rng);
        const Twist t = tool_twist(*space, f, tool, pivot_twist);
        constexpr double h = 1e-6;
        const Pose expected = space->integrate(pivot_in_scene(*space, f, tool), pivot_twist, h);
        const Pose got = pivot_in_scene(*space, f, moved_tool(*space, tool, t, axes, h));
        for (int i = 0; i < space->dim(); ++i)
          ASSERT_NEAR(got[i], expected[i], 1e-9) << space->name() << " " << to_string(axes) << " case " << k << " axis " << i;
      }
    }
  }
}

// Worked by hand (docs/runtime.md's example): the scene's frame at (1, 0) in the base, turned a
// quarter; the pivot 0.5 ahead of the tool along its x.
TEST(RobotFrames, AWorkedPlanarExample) {
  const Se2Space space(0.5);
  RobotFrames f;
  f.scene_in_base = {1.0, 0.0, M_PI / 2};
  f.pivot_in_tool = {0.5, 0.0, 0.0};
  const Pose tool{1.0, 2.0, M_PI / 2};  // in the scene: (2, 0), facing the scene's x
  const Pose pivot = pivot_in_scene(space, f, tool);
  EXPECT_NEAR(pivot[0], 2.5, 1e-12);
  EXPECT_NEAR(pivot[1], 0.0, 1e-12);
  EXPECT_NEAR(pivot[2], 0.0, 1e-12);
  // The pivot at (1, 0) per second and turning at 1 rad/s: the tool, 0.5 behind it, moves at
  // (1, -0.5) in the scene's axes, (0.5, 1) in the base's, (1, -0.5) in its own.
  const Twist base = tool_twist(space, f, tool, {1.0, 0.0, 1.0});
  EXPECT_NEAR(base[0], 0.5, 1e-12);
  EXPECT_NEAR(base[1], 1.0, 1e-12);
  EXPECT_NEAR(base[2], 1.0, 1e-12);
  f.twist_in = TwistAxes::Tool;
  const Twist own = tool_twist(space, f, tool, {1.0, 0.0, 1.0});
  EXPECT_NEAR(own[0], 1.0, 1e-12);
  EXPECT_NEAR(own[1], -0.5, 1e-12);
  // No frames: the plan's numbers themselves.
  const RobotFrames none;
  const Pose p{0.1, 0.2, 0.3};
  EXPECT_EQ(pivot_in_scene(space, none, p)[2], 0.3);
  EXPECT_EQ(tool_twist(space, none, p, {0.25, 0.5, 0.75})[1], 0.5);
}

// Every limit, and every bad measurement, is a fault with a zero command and its reason, and stays
// one until reset().
TEST(RobotLoop, EveryLimitStopsWithAFaultUntilReset) {
  const Scene scene = peg_scene();
  Scripted controller;
  controller.next = {0.6, 0.0, 0.0};
  RobotLoop loop(scene, controller, 0);
  // box, max_speed, max_angular_speed, watchdog, max_jump, max_jump_angle
  loop.set_limits({{{-1.0, 1.0}, {0.0, 2.5}}, 1.0, 0.5, 0.3, 0.2, 0.1});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* what;
    std::vector<std::pair<Pose, double>> measurements;  // the last one faults
    Twist command;
    std::string reason;
  };
  const Pose ok{0.3, 2.0, 0.0};
  const std::vector<Case> cases = {
      {"nan pose", {{Pose{0.3, nan, 0.0}, 0.0}}, {0.6, 0, 0}, "the measured pose is not finite: y = nan"},
      {"nan time", {{ok, nan}}, {0.6, 0, 0}, "the measurement time is not finite: nan"},
      {"time back", {{ok, 1.0}, {ok, 0.5}}, {0.6, 0, 0}, "measurement times must not decrease: 0.5 s after 1 s"},
      {"watchdog", {{ok, 1.0}, {ok, 1.5}}, {0.6, 0, 0}, "no measurement for 0.5 s (the watchdog allows 0.3 s)"},
      {"box", {{Pose{1.5, 2.0, 0.0}, 0.0}}, {0.6, 0, 0}, "the tool's x = 1.5 is outside the safety box [-1, 1]"},
      {"jump", {{ok, 0.0}, {Pose{0.3, 1.7, 0.0}, 0.1}}, {0.6, 0, 0},
       "the tool's position jumped 0.3 since the last measurement (at most 0.2)"},
      {"turn", {{ok, 0.0}, {Pose{0.3, 2.0, 0.15}, 0.1}}, {0.6, 0, 0},
       "the tool's orientation jumped 0.15 rad since the last measurement (at most 0.1 rad)"},
      {"speed", {{ok, 0.0}}, {0.8, 0.8, 0.0}, "the command's speed 1.13137 is over the limit of 1"},
      {"angular speed", {{ok, 0.0}}, {0.0, 0.0, -0.7}, "the command's angular speed 0.7 rad/s is over the limit of 0.5 rad/s"},
      {"nan command", {{ok, 0.0}}, {nan, 0.0, 0.0}, "the executor's command is not finite"},
      {"beyond the scene", {{Pose{0.3, 2.0, 1e200}, 0.0}}, {0.6, 0, 0},
       "the measured pose: theta must be a finite number within +-100"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    if (std::string(c.what) == "beyond the scene") loop.set_limits({});  // the scene's own limit, no others
    loop.reset();
    controller.next = c.command;
    Decision d;
    for (const auto& [pose, t] : c.measurements) d = loop.decide(pose, t);
    EXPECT_EQ(d.status, DecisionStatus::Fault);
    EXPECT_EQ(d.reason, c.reason);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(d.command[i], 0.0);
    controller.next = {0.6, 0.0, 0.0};
    const Decision after = loop.decide(ok, 10.0);  // a good measurement: still the fault
    EXPECT_EQ(after.status, DecisionStatus::Fault);
    EXPECT_EQ(after.reason, c.reason);
    loop.reset();
    EXPECT_EQ(loop.decide(ok, 10.0).status, DecisionStatus::Acting);
  }
  // Limits that cannot be: said at once.
  for (SafetyLimits bad : {SafetyLimits{{}, -1.0}, SafetyLimits{{{0.0, 1.0}}}, SafetyLimits{{{1.0, 0.0}, {0.0, 1.0}}},
                           SafetyLimits{{}, 0.0, 0.0, nan}}) {
    EXPECT_THROW(loop.set_limits(bad), InputError);
  }
  RobotFrames far;
  far.scene_in_base = {1e9, 0.0, 0.0};
  EXPECT_THROW(loop.set_frames(far), InputError);
}

// Adversarial measurement streams -- random walks with jumps, NaN, huge and out-of-box poses, times
// that stall or go back -- against an executor that answers random, huge and NaN twists: a million
// decisions, none acting with a command outside the limits, every other one with a zero command,
// and every status seen. CMDP_SAFETY_DECISIONS=N runs N instead.
TEST(RobotLoop, NoCommandOutsideTheLimitsInAMillionAdversarialDecisions) {
  const Scene scene = peg_scene();
  Scripted controller;
  RobotLoop loop(scene, controller, 40);
  const SafetyLimits limits{{{-1.5, 1.5}, {-0.2, 2.8}}, 0.8, 0.6, 0.25, 0.3, 0.3};  // as above
  loop.set_limits(limits);
  RobotFrames frames;
  frames.scene_in_base = {0.1, -0.2, 0.05};
  frames.pivot_in_tool = {0.0, 0.05, 0.0};
  loop.set_frames(frames);
  const char* env = std::getenv("CMDP_SAFETY_DECISIONS");
  const long decisions = env ? std::atol(env) : 1000000;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0), n(-1.0, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Pose pose{0.0, 1.5, 0.0};
  double t = 0.0;
  bool stalled = false;  // this execution's body does not move (stuck)
  long acting = 0, seen[7] = {};
  for (long k = 0; k < decisions; ++k) {
    const double r = u(rng);
    if (r < 0.03) {
      loop.reset();
      pose = {n(rng), 1.5 + n(rng), 0.3 * n(rng)};
      stalled = u(rng) < 0.2;
      if (u(rng) < 0.05) loop.stop();
    }
    // The measurement: mostly a small step, sometimes anything.
    const double m = u(rng);
    Pose measured = pose;
    if (m < 0.97) {
      for (int i = 0; i < 3 && !stalled; ++i) pose[i] += 0.03 * n(rng);
      measured = pose;
    } else if (m < 0.98) {
      measured[static_cast<int>(u(rng) * 3)] = nan;
    } else if (m < 0.99) {
      measured[static_cast<int>(u(rng) * 3)] = std::pow(10.0, 6 * u(rng)) * n(rng);
    } else {
      for (int i = 0; i < 3; ++i) measured[i] += n(rng);
    }
    const double dt = u(rng) < 0.99 ? 0.02 : (u(rng) < 0.5 ? -0.1 : 0.5);
    t += dt;
    // The executor's answer: mostly within a unit, sometimes far over it, sometimes NaN.
    const double c = u(rng);
    for (int i = 0; i < 3; ++i) controller.next[i] = (c < 0.97 ? 0.5 : c < 0.995 ? 50.0 : nan) * n(rng);
    const Decision d = u(rng) < 0.5 ? loop.decide(measured, t) : loop.decide(measured);
    ++seen[static_cast<int>(d.status)];
    if (d.status == DecisionStatus::Acting) {
      ++acting;
      const double speed = std::hypot(d.command[0], d.command[1]);
      ASSERT_TRUE(std::isfinite(speed) && speed <= limits.max_speed) << k;
      ASSERT_LE(std::abs(d.command[2]), limits.max_angular_speed) << k;
    } else {
      for (int i = 0; i < 3; ++i) ASSERT_EQ(d.command[i], 0.0) << k << " " << to_string(d.status);
    }
  }
  std::printf("%ld decisions: %ld acting, %ld reached, %ld outside, %ld stuck, %ld budget, %ld stopped, %ld faults\n",
              decisions, seen[0], seen[1], seen[2], seen[3], seen[4], seen[5], seen[6]);
  EXPECT_GT(acting, decisions / 5);
  for (int s = 0; s < 7; ++s) EXPECT_GT(seen[s], 0) << to_string(static_cast<DecisionStatus>(s));
}
