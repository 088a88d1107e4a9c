// The composite MDP: Alg. 1 sampling, Alg. 2 reachability, feedback options, end to end.
#include <gtest/gtest.h>

#include "cmdp/engines/engines.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "cmdp/baselines/waypoint.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/mdp/composite_transitions.hpp"
#include "cmdp/mdp/contact_sampler.hpp"
#include "cmdp/mdp/feedback_option.hpp"
#include "cmdp/mdp/reachable.hpp"
#include "cmdp/space/se3.hpp"
#include "cmdp/planner.hpp"
#include "test_support.hpp"

using namespace cmdp;

namespace {
const Se2Space kUnweighted(1.0);

std::vector<std::pair<std::uint32_t, double>> sorted_candidates(const std::vector<Pose>& states, const Pose& s0) {
  std::vector<std::pair<std::uint32_t, double>> c;
  for (std::uint32_t i = 0; i < states.size(); ++i) c.emplace_back(i, kUnweighted.distance(s0, states[i]));
  std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  return c;
}
}  // namespace

TEST(Reachable, OccludedPointsAreExcluded) {
  // From the origin along +x: a near point at 1 hides the points behind it at 2 and 3 and a point
  // slightly off the ray at 3; points in other directions stay visible (Fig. 3).
  const std::vector<Pose> states = {
      {1.0, 0.0, 0.0},   // 0: visible, hides the +x ray
      {2.0, 0.0, 0.0},   // 1: hidden by 0
      {3.0, 0.05, 0.0},  // 2: hidden by 0 (inside its cone)
      {0.0, 1.5, 0.0},   // 3: visible (+y)
      {0.0, -2.0, 0.0},  // 4: visible (-y)
      {0.0, 0.0, 2.0},   // 5: visible (+theta)
      {2.0, 2.0, 0.0},   // 6: visible (diagonal)
  };
  ReachableOptions opt;
  opt.occlusion_radius = 0.2;
  auto got = reachable_from(kUnweighted, states, Pose{}, sorted_candidates(states, Pose{}), opt);
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<std::uint32_t>{0, 3, 4, 5, 6}));

  // A nearer point on the same bearing hides the diagonal one.
  std::vector<Pose> more = states;
  more.push_back({0.5, 0.5, 0.0});  // 7: in front of 6
  got = reachable_from(kUnweighted, more, Pose{}, sorted_candidates(more, Pose{}), opt);
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<std::uint32_t>{0, 3, 4, 5, 7}));

  // min_distance: close points occlude but are not targets.
  opt.min_distance = 0.8;
  got = reachable_from(kUnweighted, more, Pose{}, sorted_candidates(more, Pose{}), opt);
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<std::uint32_t>{0, 3, 4, 5}));
}

TEST(Reachable, TreeVersionMatchesTheSortedList) {
  CounterRng rng(21, Stream::Validation);
  std::vector<Pose> states(800);
  for (auto& p : states) p = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
  const auto space = std::make_shared<Se2Space>(0.7);
  const KdTree tree(states, space);
  ReachableOptions opt;
  opt.occlusion_radius = 0.1;
  opt.max_distance = 0.8;
  const Pose s0{0.1, -0.2, 0.3};
  std::vector<std::pair<std::uint32_t, double>> c;
  for (std::uint32_t i = 0; i < states.size(); ++i) c.emplace_back(i, space->distance(s0, states[i]));
  std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  const auto a = reachable_from(*space, states, s0, c, opt);
  const auto b = reachable_states(states, tree, s0, opt);
  EXPECT_EQ(a, b);
  EXPECT_GT(a.size(), 10u);
  EXPECT_LT(a.size(), 400u) << "occlusion must hide many";
}

// Candidates in index order take the radix path, any other order the comparator sort; both visit
// by (distance, index), ties included (a grid of states gives many equal distances), and the
// cones' grids answer as testing every cone would (wide and narrow occluders, no distance limit).
TEST(Reachable, IndexOrderAndShuffledCandidatesGiveTheSameStates) {
  std::vector<Pose> states;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j)
      for (int k = -2; k <= 2; ++k) states.push_back({0.1 * i, 0.1 * j, 0.1 * k});
  CounterRng rng(5, Stream::Validation);
  for (int n = 0; n < 3000; ++n) states.push_back({rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-1, 1)});
  const auto space = std::make_shared<Se2Space>(1.0);
  for (const double r : {0.02, 0.05, 0.3}) {
    ReachableOptions opt;
    opt.occlusion_radius = r;
    const Pose s0{0.05, 0.02, 0.0};
    std::vector<std::pair<std::uint32_t, double>> in_order;
    for (std::uint32_t i = 0; i < states.size(); ++i) in_order.emplace_back(i, space->distance(s0, states[i]));
    std::vector<std::pair<std::uint32_t, double>> shuffled(in_order.rbegin(), in_order.rend());
    const auto a = reachable_from(*space, states, s0, in_order, opt);
    const auto b = reachable_from(*space, states, s0, shuffled, opt);
    EXPECT_EQ(a, b) << r;
    // Brute force: every candidate against every accepted cone, in (distance, index) order.
    std::sort(in_order.begin(), in_order.end(),
              [](const auto& x, const auto& y) { return x.second != y.second ? x.second < y.second : x.first < y.first; });
    std::vector<std::array<double, 4>> cones;  // unit direction, cosine
    std::vector<std::uint32_t> expected;
    for (const auto& [i, d] : in_order) {
      if (d <= 0.0) continue;
      double u[kMaxCoords];
      space->displacement(s0, states[i], u);
      for (int k = 0; k < 3; ++k) u[k] /= d;
      bool hidden = false;
      for (const auto& c : cones) hidden = hidden || u[0] * c[0] + u[1] * c[1] + u[2] * c[2] > c[3];
      if (hidden) continue;
      cones.push_back({u[0], u[1], u[2], d / std::sqrt(d * d + r * r)});
      expected.push_back(i);
    }
    EXPECT_EQ(a, expected) << r;
    EXPECT_GT(a.size(), r < 0.1 ? 20u : 3u) << r;  // wide cones (r = 0.3) hide nearly everything
  }
}

// SE3, as the executor's search asks it: the tree's own points stand in for the states' embeddings
// (Se3Space::metric_from_embedding) and give the space's path's states; both are the brute-force
// visit in 7-D. The states crowd as a plan's do: several orientations at each position, so that many
// cones share their axis's position part and only the rotation part tells them apart.
TEST(Reachable, Se3TreePathIsTheSpacesPathAndTheBruteForceVisit) {
  CounterRng rng(8, Stream::Validation);
  std::vector<Pose> states;
  for (int n = 0; n < 700; ++n) {
    Pose p;
    for (int k = 0; k < 3; ++k) p[k] = rng.uniform(-1.5, 1.5);
    for (int turn = 0; turn < 4; ++turn) {
      for (int k = 3; k < 6; ++k) p[k] = rng.uniform(-0.4, 0.4);
      states.push_back(p);
    }
  }
  const auto space = std::make_shared<Se3Space>(1.0);
  const KdTree tree(states, space);
  const Pose s0{0.1, -0.2, 2.0, 0.05, 0.0, -0.1};
  for (const double r : {0.01, 0.05, 0.3}) {
    ReachableOptions opt;
    opt.occlusion_radius = r;
    std::vector<std::pair<std::uint32_t, double>> in_order;
    for (std::uint32_t i = 0; i < states.size(); ++i) in_order.emplace_back(i, space->distance(s0, states[i]));
    const auto via_tree = reachable_states(states, tree, s0, opt);
    EXPECT_EQ(via_tree, reachable_from(*space, states, s0, in_order, opt)) << r;
    std::sort(in_order.begin(), in_order.end(),
              [](const auto& x, const auto& y) { return x.second != y.second ? x.second < y.second : x.first < y.first; });
    std::vector<std::pair<std::array<double, 7>, double>> cones;  // unit direction, cosine
    std::vector<std::uint32_t> expected;
    for (const auto& [i, d] : in_order) {
      std::array<double, 7> u;
      space->displacement(s0, states[i], u.data());
      for (double& x : u) x /= d;
      bool hidden = false;
      for (const auto& [axis, cosine] : cones) {
        double dot = 0.0;
        for (int k = 0; k < 7; ++k) dot += u[k] * axis[k];
        hidden = hidden || dot > cosine;
      }
      if (hidden) continue;
      cones.push_back({u, d / std::sqrt(d * d + r * r)});
      expected.push_back(i);
    }
    EXPECT_EQ(via_tree, expected) << r;
    EXPECT_GT(via_tree.size(), r < 0.1 ? 100u : 5u) << r;
  }
}

TEST(OutcomeAssignment, NearestStatesWithInverseDistanceMasses) {
  const std::vector<Pose> states = {{0, 0, 0}, {0.1, 0, 0}, {0.3, 0, 0}, {0, 0.5, 0}};
  const KdTree tree(states, std::make_shared<Se2Space>(1.0));
  std::vector<std::uint32_t> to;
  std::vector<float> mass;
  assign_outcome(tree, Pose{0.06, 0, 0}, 1, to, mass);  // k = 1: the paper's nearest state
  ASSERT_EQ(to, (std::vector<std::uint32_t>{1}));
  EXPECT_FLOAT_EQ(mass[0], 1.0f);
  to.clear();
  mass.clear();
  assign_outcome(tree, Pose{0.02, 0, 0}, 3, to, mass);
  ASSERT_EQ(to, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_NEAR(mass[0] + mass[1] + mass[2], 1.0, 1e-6);
  EXPECT_GT(mass[0], mass[1]);
  EXPECT_GT(mass[1], mass[2]);
  // 1 / (d + softening): distances 0.02, 0.08, 0.28.
  const double w0 = 1 / (0.02 + kAssignSoftening), w1 = 1 / (0.08 + kAssignSoftening), w2 = 1 / (0.28 + kAssignSoftening);
  EXPECT_NEAR(mass[0], w0 / (w0 + w1 + w2), 1e-6);
  to.clear();
  mass.clear();
  assign_outcome(tree, states[2], 3, to, mass);  // on a state: it takes nearly all
  EXPECT_EQ(to[0], 2u);
  EXPECT_GT(mass[0], 0.95f);
}

// SE3 embeds a pose in seven coordinates: k nearest states by the space's own distance, the
// orientation counted (a pose tilted 0.2 goes to the tilted states, not the upright ones beside it).
TEST(OutcomeAssignment, Se3UsesTheWholePose) {
  const auto space = std::make_shared<Se3Space>(1.0);
  std::vector<Pose> states;
  for (int i = 0; i < 40; ++i) {
    const double t = 0.01 * i;
    states.push_back(Pose{0.002 * (i % 7), 0.0, 1.0, (i % 2) ? 0.2 + t * 0.1 : t * 0.1, 0.0, 0.0});
  }
  const KdTree tree(states, space);
  const Pose tilted{0.005, 0.0, 1.0, 0.21, 0.0, 0.0};
  std::vector<std::uint32_t> to;
  std::vector<float> mass;
  assign_outcome(tree, tilted, 3, to, mass);
  std::vector<std::uint32_t> by_scan(states.size());
  for (std::uint32_t i = 0; i < by_scan.size(); ++i) by_scan[i] = i;
  std::sort(by_scan.begin(), by_scan.end(), [&](std::uint32_t a, std::uint32_t b) {
    return space->distance(states[a], tilted) < space->distance(states[b], tilted);
  });
  ASSERT_EQ(to.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(to[i], by_scan[i]) << i;
    EXPECT_GT(states[to[i]][3], 0.19) << i;
  }
}

TEST(ContactSampler, StatesAreNearContactAndDecimated) {
  const Scene scene = load_scene("peg_in_hole");
  SimPool sims(*make_engine(scene), 2);
  ContactSamplerOptions opt;
  opt.samples = 1500;
  opt.base.goal_samples = 10;
  opt.base.threads = 2;
  const ContactSamples cs = sample_contact_likely(scene, opt, sims, nullptr);
  ASSERT_EQ(cs.sampled.states.size(), 1510u);
  const double depth = (1 + opt.depth * scene.noise.sigma[0]) * scene.physics.dt;
  for (const Pose& p : cs.sampled.states) {
    EXPECT_TRUE(sims[0].is_valid(p));
    // Alg. 1 with one probe step: within one scaled step (translation plus rotation) of contact.
    EXPECT_LE(sims[0].clearance(p), depth * std::sqrt(1 + std::pow(scene.body_radius(), 2)) + 1e-9);
  }
  EXPECT_GT(cs.accepted_coerced, 0u);
  EXPECT_GT(cs.accepted_probe, 0u);
  EXPECT_GT(cs.decimated, 0u);
  // No state has more than k earlier kept states within r.
  const KdTree tree(cs.sampled.states, scene.space);
  for (std::uint32_t i = 0; i < 1500; ++i) {
    int earlier = 0;
    for (const auto& [j, d] : tree.within(cs.sampled.states[i], opt.decimate_radius)) earlier += j < i ? 1 : 0;
    EXPECT_LE(earlier, opt.decimate_neighbours);
  }
  // The fast clearance test accepts a comparable cloud.
  opt.test = ContactTest::Clearance;
  const ContactSamples fast = sample_contact_likely(scene, opt, sims, nullptr);
  for (const Pose& p : fast.sampled.states) EXPECT_LE(sims[0].clearance(p), depth + 1e-9);
}

TEST(FeedbackOption, ReachesItsTargetRegionInMostNoisyRuns) {
  // A surface point resting on the surface left of the hole, and a target across free space.
  const Scene scene = load_scene("peg_in_hole");
  const auto simulator = make_engine(scene)->make_simulator();
  Simulator& sim = *simulator;
  const auto noise = make_noise_model(scene);
  std::vector<Pose> states = {{-1.2, 1.02, 0.0}, {-0.2, 1.6, 0.0}, {0.6, 1.02, 0.0}};
  const KdTree tree(states, scene.space);
  FlightRule rule;
  rule.close_radius = 0.1;
  rule.contact_depth = 0.0;  // only states end flights here
  int reached = 0;
  for (int m = 0; m < 50; ++m) {
    CounterRng rng(4, Stream::Options, 0, 1, m);
    const Flight f = fly_feedback(scene, *noise, sim, tree, states, states[0], states[1], rule, rng);
    reached += f.state == 1 ? 1 : 0;
    EXPECT_LE(f.steps, 20);
  }
  EXPECT_GE(reached, 45);
}

TEST(CompositeMdp, IdenticalForOneAndTwoThreads) {
  const Scene scene = load_scene("peg_in_hole");
  PlanOptions po;
  po.samples = 600;
  po.goal_samples = 10;
  po.samples_per_action = 4;
  po.seed = 2;
  auto run = [&](int threads) {
    return plan_composite(scene, *cmdp::make_engine(scene), po, cmdp_test::threads(threads));
  };
  const auto a = run(1), b = run(2);
  auto same = [](const auto& x, const auto& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0;
  };
  EXPECT_EQ(a->mdp.check(), "");
  EXPECT_GT(a->mdp.option_target.size(), 0u);
  EXPECT_GT(a->composite.surface_points, 0u);
  EXPECT_TRUE(same(a->mdp.states, b->mdp.states));
  EXPECT_TRUE(same(a->mdp.row_action, b->mdp.row_action));
  EXPECT_TRUE(same(a->mdp.next, b->mdp.next));
  EXPECT_TRUE(same(a->mdp.prob, b->mdp.prob));
  EXPECT_TRUE(same(a->mdp.tau, b->mdp.tau));
  EXPECT_TRUE(same(a->mdp.option_target, b->mdp.option_target));
  EXPECT_TRUE(same(a->solution.value, b->solution.value));
  // Option rows are discounted by their duration.
  bool longer = false;
  for (std::size_t r = 0; r < a->mdp.num_rows(); ++r)
    if (a->mdp.row_action[r] < 0)
      for (auto k = a->mdp.row_outcomes[r]; k < a->mdp.row_outcomes[r + 1]; ++k) longer |= a->mdp.tau[k] > 1.0f;
  EXPECT_TRUE(longer);
}
