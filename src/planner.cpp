#include "cmdp/planner.hpp"

#include <chrono>

#include "cmdp/mdp/actions.hpp"
#include "cmdp/mdp/sampler.hpp"
#include "cmdp/mdp/transitions.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/progress.hpp"
#include "cmdp/sim/sim_pool.hpp"

namespace cmdp {
namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

std::unique_ptr<Plan> plan_full(const Scene& scene, const PlanOptions& opt) {
  auto plan = std::make_unique<Plan>();
  const int threads = resolve_threads(opt.threads);
  SimPool sims(scene, opt.sim, threads);
  const auto noise = make_noise_model(scene);
  const auto start = std::chrono::steady_clock::now();

  auto t0 = std::chrono::steady_clock::now();
  {
    SamplerOptions so;
    so.samples = opt.samples;
    so.goal_samples = opt.goal_samples;
    so.seed = opt.seed;
    so.threads = threads;
    Progress bar("sampling", opt.samples, opt.progress);
    SampledStates sampled = sample_uniform(scene, so, sims, &bar);
    bar.finish();
    plan->mdp.states = std::move(sampled.states);
    plan->mdp.goal = std::move(sampled.goal);
    plan->candidates = sampled.candidates;
  }
  plan->mdp.actions = make_action_set(opt.action_resolution);
  plan->timing.sampling_s = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  plan->tree = std::make_unique<KdTree>(plan->mdp.states, scene.angular_weight);
  {
    TransitionOptions to;
    to.samples_per_action = opt.samples_per_action;
    to.seed = opt.seed;
    to.threads = threads;
    Progress bar("transitions", plan->mdp.num_states(), opt.progress);
    build_full_transitions(scene, *noise, plan->mdp, *plan->tree, to, sims, &bar);
    bar.finish();
  }
  plan->timing.transitions_s = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  SolveOptions so;
  so.gamma = scene.gamma;
  so.tolerance = opt.tolerance;
  so.max_iterations = opt.max_iterations;
  so.threads = threads;
  plan->solution = value_iteration(plan->mdp, so);
  plan->timing.solve_s = seconds_since(t0);

  plan->timing.plan_s = seconds_since(start);
  plan->stats = sims.total();
  return plan;
}

}  // namespace cmdp
