// Nearest-neighbour costs of the composite build: outcome assignment (k = 1 and k = 3) and
// GETREACHABLE over a real 5000-state contact cloud of peg_in_hole; refinement's spacing of new
// poses. Run: build/bench/cmdp_bench
#include <benchmark/benchmark.h>

#include "cmdp/mdp/actions.hpp"
#include "cmdp/mdp/contact_sampler.hpp"
#include "cmdp/mdp/reachable.hpp"
#include "cmdp/mdp/refinement.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/space/se3.hpp"
#include "cmdp/mdp/transitions.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/nn/kdtree.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/engine/sim_pool.hpp"

namespace {

using namespace cmdp;

// The cloud, its tree, and 8 noisy outcomes of every action from the first 200 states.
struct Cloud {
  Scene scene = load_scene("peg_in_hole");
  std::vector<Pose> states;
  std::unique_ptr<KdTree> tree;
  std::vector<Pose> outcomes;
  Cloud() {
    const auto engine = make_engine(scene);
    SimPool sims(*engine, 2);
    ContactSamplerOptions co;
    co.samples = 5000;
    co.base.threads = 2;
    states = sample_contact_likely(scene, co, sims, nullptr).sampled.states;
    tree = std::make_unique<KdTree>(states, scene.space);
    Mdp mdp;
    mdp.states = states;
    mdp.actions = scene.space->actions(1);
    const auto noise = make_noise_model(scene);
    TransitionOptions to;
    to.samples_per_action = 8;
    std::vector<Pose> poses;
    for (std::uint32_t s = 0; s < 200; ++s)
      for (std::uint32_t a = 0; a < mdp.actions.size(); ++a) {
        simulate_action(scene, *noise, sims[0], mdp, s, a, to, poses);
        outcomes.insert(outcomes.end(), poses.begin(), poses.end());
      }
  }
};

const Cloud& cloud() {
  static const Cloud c;
  return c;
}

void assign(benchmark::State& state, int k) {
  const Cloud& c = cloud();
  std::vector<std::uint32_t> next;
  std::vector<float> mass;
  std::size_t i = 0;
  for (auto _ : state) {
    next.clear();
    mass.clear();
    benchmark::DoNotOptimize(assign_outcome(*c.tree, c.outcomes[i++ % c.outcomes.size()], k, next, mass));
  }
}
void BM_AssignOutcomeNearest(benchmark::State& s) { assign(s, 1); }
void BM_AssignOutcomeK3(benchmark::State& s) { assign(s, 3); }

// The option targets of a surface point: 16 at most, within 1.5.
void BM_ReachableStates(benchmark::State& state) {
  const Cloud& c = cloud();
  ReachableOptions opt;
  opt.occlusion_radius = 0.05;
  opt.min_distance = 0.0167;
  opt.max_distance = 1.5;
  opt.max_targets = 16;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(reachable_states(c.states, *c.tree, c.states[i++ % 500], opt));
}

}  // namespace

BENCHMARK(BM_AssignOutcomeNearest);
BENCHMARK(BM_AssignOutcomeK3);
BENCHMARK(BM_ReachableStates);

// Refinement's last step (mdp/refinement.hpp kept_apart): of about 4700 poses a round's rollouts
// found near peg_in_hole_3d's hole, those 0.02 apart, as the grid finds them and as the scan of
// every kept pose that it replaced did (the same answer; the plan's refinement rounds saw 4631
// and 4737 poses, 4515 and 3470 kept).
std::vector<Pose> poses_near_the_hole() {
  CounterRng rng(11, Stream::Validation);
  std::vector<Pose> poses;
  for (int i = 0; i < 4700; ++i) {
    Pose p;
    p[0] = rng.uniform(-0.3, 0.3);
    p[1] = rng.uniform(-0.3, 0.3);
    p[2] = rng.uniform(0.0, 1.2);
    for (int k = 3; k < 6; ++k) p[k] = rng.uniform(-0.1, 0.1);
    poses.push_back(p);
  }
  return poses;
}

void BM_KeptApartGrid(benchmark::State& state) {
  const Se3Space space(1.0);
  const std::vector<Pose> poses = poses_near_the_hole();
  for (auto _ : state) benchmark::DoNotOptimize(kept_apart(space, poses, 0.02));
}
BENCHMARK(BM_KeptApartGrid)->Unit(benchmark::kMillisecond);

void BM_KeptApartScan(benchmark::State& state) {
  const Se3Space space(1.0);
  const std::vector<Pose> poses = poses_near_the_hole();
  for (auto _ : state) {
    std::vector<Pose> kept;
    for (const Pose& p : poses) {
      bool covered = false;
      for (const Pose& q : kept)
        if (space.distance(p, q) <= 0.02) {
          covered = true;
          break;
        }
      if (!covered) kept.push_back(p);
    }
    benchmark::DoNotOptimize(kept);
  }
}
BENCHMARK(BM_KeptApartScan)->Unit(benchmark::kMillisecond);
