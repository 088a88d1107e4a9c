#include "cmdp/planner.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <iterator>

#include "cmdp/baselines/sarsa.hpp"
#include "cmdp/cluster.hpp"
#include "cmdp/error.hpp"
#include "cmdp/mdp/actions.hpp"
#include "cmdp/mdp/entry_states.hpp"
#include "cmdp/mdp/goal_reach.hpp"
#include "cmdp/mdp/persistence.hpp"
#include "cmdp/mdp/refinement.hpp"
#include "cmdp/mdp/sizing.hpp"
#include "cmdp/mdp/sampler.hpp"
#include "cmdp/mdp/transitions.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/policy/localizing_executor.hpp"
#include "cmdp/policy/mdp_policy.hpp"
#include "cmdp/progress.hpp"
#include "cmdp/engine/sim_pool.hpp"

namespace cmdp {
namespace {
// Fewer than half of a round's rollouts reached the goal: the plan grows (build_composite) and warns
// (plan_warnings) on it.
bool mostly_failed(std::uint64_t successes, std::uint64_t trials) { return 2 * successes < trials; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

SamplerOptions sampler_options(const PlanOptions& opt, int threads, Cluster* cluster) {
  SamplerOptions so;
  so.cluster = cluster;
  so.samples = opt.samples;
  so.goal_samples = opt.goal_samples;
  so.seed = opt.seed;
  so.threads = threads;
  return so;
}

TransitionOptions transition_options(const PlanOptions& opt) {
  TransitionOptions to;
  to.samples_per_action = opt.samples_per_action;
  to.seed = opt.seed;
  to.goal_rows = opt.goal_rows;
  return to;
}

// The space's primitive actions, and the dimensions of states and actions.
void set_actions(const Scene& scene, const PlanOptions& opt, Mdp& mdp) {
  mdp.actions = scene.space->actions(opt.action_resolution);
  mdp.state_dim = scene.space->dim();
  mdp.action_dim = scene.space->twist_dim();
}

// The full MDP's (and SARSA's) states: uniform with coercion, plus goal states; and the actions.
void sample_uniform_states(const Scene& scene, const PlanOptions& opt, const RunSettings& run, int threads, SimPool& sims,
                           Plan& plan) {
  Progress bar("sampling", opt.samples + opt.goal_samples * scene.goals.size(), run.progress);
  SampledStates sampled = sample_uniform(scene, sampler_options(opt, threads, run.cluster), sims, &bar);
  bar.finish();
  plan.mdp.states = std::move(sampled.states);
  plan.mdp.goal = std::move(sampled.goal);
  plan.candidates = sampled.candidates;
  set_actions(scene, opt, plan.mdp);
}

}  // namespace


static CompositeTransitionOptions composite_transition_options(const Scene& scene, const PlanOptions& opt) {
  const CompositeParams& cp = opt.composite;
  const double sigma = make_noise_model(scene)->scale();
  CompositeTransitionOptions to;
  to.primitive = transition_options(opt);
  to.far_radius = cp.far_radius;
  to.too_far_share = cp.too_far_share;
  to.reach.occlusion_radius = cp.occlusion_radius;
  to.reach.min_distance = sigma * scene.physics.dt;
  to.reach.max_distance = cp.max_option_distance;
  to.reach.max_targets = cp.max_targets;
  to.flight.close_radius = cp.far_radius;
  to.flight.contact_depth = (1.0 + cp.depth * sigma) * scene.physics.dt;
  to.flight.max_steps = scene.step_budget;
  to.option_samples = cp.option_samples;
  to.tau = cp.tau;
  to.assign_k = cp.assign_k;
  return to;
}

PlanOptions default_options(Method method) {
  PlanOptions o;
  if (method == Method::Composite) {
    o.samples = kCompositeSamples;
    o.samples_per_action = kCompositeOutcomes;
    o.composite.refine_rounds = kAutoRounds;  // sized by the plan's own rollouts (mdp/sizing.hpp)
  }
  if (method == Method::Sarsa) {
    // The learning aids at the best of a grid on peg_in_hole, seed 1 (docs/reproducing-the-paper.md):
    // half the episodes from exploring starts, epsilon 0.3 decaying to 0.01, SARSA(0.5).
    o.sarsa.explore = 0.5;
    o.sarsa.epsilon = 0.3;
    o.sarsa.epsilon_end = 0.01;
    o.sarsa.lambda = 0.5;
  }
  return o;
}

SarsaParams plain_sarsa(SarsaParams p) {
  p.epsilon = p.epsilon_end = 0.1;
  p.lambda = 0.0;
  p.explore = 0.0;
  p.episode_steps = 0;
  return p;
}

void check_memory(const Scene& scene, const PlanOptions& opt, Method method) {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return;
  const double memory = static_cast<double>(pages) * static_cast<double>(page);
  const double states = static_cast<double>(opt.samples) + static_cast<double>(opt.goal_samples * scene.goals.size());
  const double actions = static_cast<double>(scene.space->actions(opt.action_resolution).size());
  // At most M distinct outcomes per row (next, prob, tau: 12 bytes) plus the row itself; SARSA
  // keeps a Q value per state and action.
  const double bytes = method == Method::Sarsa
                           ? states * actions * 8.0
                           : states * actions * (12.0 * opt.samples_per_action + 16.0) * (method == Method::Composite ? 2.0 : 1.0);
  if (bytes > 0.8 * memory) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "%s plan of %.0f states needs up to %.1f GB for its %s, and this machine has %.1f GB: ask "
                  "for fewer --samples or --sims",
                  to_string(method), states, bytes / 1e9, method == Method::Sarsa ? "Q table" : "transitions",
                  memory / 1e9);
    throw InputError("cmdp", 0, text);
  }
}

std::unique_ptr<Plan> sample_plan(const Scene& scene, const Engine& engine, const PlanOptions& opt, Method method,
                                  const RunSettings& run) {
  if (!builds_transitions(method))
    throw std::invalid_argument(std::string("sample_plan: method must be full or composite, got ") + to_string(method));
  check_memory(scene, opt, method);
  auto plan = std::make_unique<Plan>();
  plan->method = method;
  const int threads = resolve_threads(run.threads);
  SimPool sims(engine, threads);
  const auto t0 = std::chrono::steady_clock::now();
  if (method == Method::Full) {
    sample_uniform_states(scene, opt, run, threads, sims, *plan);
  } else {
    const CompositeParams& cp = opt.composite;
    ContactSamplerOptions co;
    co.samples = opt.samples;
    co.depth = cp.depth;
    co.test = cp.test;
    co.decimate_radius = cp.decimate_radius > 0 ? cp.decimate_radius : default_decimation_radius(opt.samples);
    co.decimate_neighbours = cp.decimate_neighbours;
    co.base = sampler_options(opt, threads, run.cluster);
    Progress bar("sampling", opt.samples + opt.goal_samples * scene.goals.size(), run.progress);
    ContactSamples cs = sample_contact_likely(scene, co, sims, &bar);
    bar.finish();
    plan->mdp.states = std::move(cs.sampled.states);
    plan->mdp.goal = std::move(cs.sampled.goal);
    plan->candidates = cs.sampled.candidates;
    plan->accepted_coerced = cs.accepted_coerced;
    plan->accepted_probe = cs.accepted_probe;
    plan->decimated = cs.decimated;
    set_actions(scene, opt, plan->mdp);
  }
  plan->timing.sampling_s = seconds_since(t0);
  // Each process simulated its share of the candidates.
  plan->sampling_stats = run.cluster && run.cluster->size() > 1 ? run.cluster->sum(sims.total()) : sims.total();
  plan->stats = plan->sampling_stats;
  return plan;
}

namespace {
constexpr int kPersistenceRounds = 8;  // a robust plan's (mdp/persistence.hpp)

template <class Built>  // RowBuildResult or BuildCost
void sum_cost(Plan& plan, const Built& built) {
  plan.stats.calls += built.stats.calls;
  plan.stats.engine_calls += built.stats.engine_calls;
  plan.timing.transitions_compute_s += built.compute_s;
}

// The composite MDP's rows, then refinement rounds: roll the solved policy out, add the visited
// poses no state stands for, simulate their rows, assign every stored outcome again, solve again.
void build_composite(const Scene& scene, const Engine& engine, const PlanOptions& opt, const RunSettings& run, Plan& plan,
                     RowBuildOptions& build, SimPool& sims, const NoiseModel& noise) {
  const CompositeTransitionOptions to = composite_transition_options(scene, opt);
  const CompositeParams& cp = opt.composite;
  const auto t_build = std::chrono::steady_clock::now();  // plan_seconds: sampling, then this session's build
  auto t_rows = t_build;
  RowBuildResult built = build_composite_rows(scene, noise, plan.mdp, *plan.tree, to, sims, build);
  plan.timing.rows_s += seconds_since(t_rows);
  if (build.progress) build.progress->finish();
  sum_cost(plan, built);
  std::vector<StateRows> rows = std::move(built.rows);
  plan.refined.clear();
  plan.entry.clear();
  plan.refine_successes.clear();
  const bool sized = cp.refine_rounds == kAutoRounds;
  plan.refine_trials = static_cast<std::uint64_t>(cp.refine_trials);
  plan.sizing_stopped.clear();
  plan.round_trials.clear();
  plan.persistence_failures.clear();
  plan.persistence_trapped.clear();
  const auto t0 = std::chrono::steady_clock::now();
  // `added` joins the cloud as stage `stage` of the build: its rows simulated, every stored
  // outcome assigned again.
  std::size_t stage = 0;
  const auto add_states = [&](const std::vector<Pose>& added, const std::string& label) {
    const std::size_t old_states = plan.mdp.num_states();
    plan.tree.reset();
    plan.mdp.states.insert(plan.mdp.states.end(), added.begin(), added.end());
    plan.mdp.goal.resize(plan.mdp.num_states(), -1);
    plan.tree = std::make_unique<KdTree>(plan.mdp.states, scene.space);
    build.first_state = old_states;
    build.stage = ++stage;
    Progress bar(label, added.size(), run.progress);
    build.progress = &bar;
    t_rows = std::chrono::steady_clock::now();
    built = build_composite_rows(scene, noise, plan.mdp, *plan.tree, to, sims, build);
    plan.timing.rows_s += seconds_since(t_rows);
    bar.finish();
    sum_cost(plan, built);
    t_rows = std::chrono::steady_clock::now();
    share_rows(run.cluster, rows, old_states, build.threads, [&](std::size_t s, int, StateRows& r) {
      reassign_outcomes(plan.mdp, *plan.tree, to, scene.physics.dt, s, r);
    });
    plan.timing.rows_s += seconds_since(t_rows);
    std::move(built.rows.begin(), built.rows.end(), std::back_inserter(rows));
  };
  // Refinement: `rounds` rounds of rollouts of the solved policy, each adding what they visit.
  std::size_t refinement_round = 0;
  RefinementRound last;  // the latest rollouts of the policy
  bool stale = false;    // states were added since
  // Rollouts of the solved policy (on planning's own seeds), with the poses they visit that no
  // state stands for.
  // The current round's trials [first, first + n).
  const auto rollouts = [&](std::size_t first, int n) {
    RefinementOptions ro;
    ro.trials = n;
    ro.radius = cp.refine_radius;
    ro.contact_depth = to.flight.contact_depth;
    ro.seed = opt.seed;
    ro.round = refinement_round;
    ro.first_trial = first;
    ro.cluster = run.cluster;
    const auto t_rollouts = std::chrono::steady_clock::now();
    RefinementRound found = refinement_poses(
        scene, noise, [&] { return make_executor(scene, engine, plan, /*localize=*/false); }, *plan.tree, sims, ro);
    plan.timing.rollouts_s += seconds_since(t_rollouts);
    plan.stats.calls += found.stats.calls;  // deterministic, so a resume counts them alike
    plan.stats.engine_calls += found.stats.engine_calls;
    return found;
  };
  const auto roll_out = [&] {
    assemble(plan.mdp, rows, /*keep=*/true);
    solve_plan(scene, opt, plan, run);
    ++refinement_round;
    last = rollouts(0, cp.refine_trials);
    stale = false;
  };
  // Where refinement is not working, the plan grows where the goal is entered: the entry states join
  // a round's additions (cp.entry_rounds times at most) when none of its rollouts reach the goal, or,
  // in the last round, when most fail or the plan has no way in. Not in the first round (the
  // unrefined cloud's policy fails all 200 rollouts in SE3 even where refinement alone reaches 100%:
  // peg_in_hole_3d), nor earlier at a few successes or a cloud without a way in yet (the square peg
  // with 5% of play: 2 of 200 and no way in in the second round, 200 of 200 in the fourth).
  int entries = 0;
  const auto mostly_failing = [&] { return last.trials > 0 && mostly_failed(last.successes, last.trials); };
  const auto grow_if_failing = [&](std::vector<Pose>& added, bool last_round) {
    if (entries >= cp.entry_rounds) return false;
    const bool failing =
        last_round ? mostly_failing() || !reach_warnings(goal_reach(plan.mdp, plan.solution, scene.start)).empty()
                   : last.trials > 0 && last.successes == 0;
    if (!failing) return false;
    EntryOptions eo;
    eo.max_steps = scene.step_budget;
    eo.radius = cp.refine_radius;
    eo.contact_depth = to.flight.contact_depth;
    eo.seed = opt.seed;
    eo.round = static_cast<std::size_t>(++entries);
    eo.cluster = run.cluster;
    const auto t_flights = std::chrono::steady_clock::now();
    const EntryRound found = entry_poses(scene, noise, plan.mdp, *plan.tree, sims, eo);
    plan.timing.rollouts_s += seconds_since(t_flights);
    plan.stats.calls += found.stats.calls;
    plan.stats.engine_calls += found.stats.engine_calls;
    const std::size_t before = added.size();
    added.insert(added.end(), found.added.begin(), found.added.end());
    added = kept_apart(*scene.space, added, cp.refine_radius);  // the round's own poses come first and stay
    plan.entry.push_back(added.size() - before);
    return added.size() > before;
  };
  const auto refine = [&](int rounds) {
    for (int round = 1; round <= rounds; ++round) {
      roll_out();
      plan.refined.push_back(last.added.size());
      plan.refine_successes.push_back(last.successes);
      plan.round_trials.push_back(last.trials);
      std::vector<Pose> added = last.added;
      if (refinement_round > 1 || rounds == 1) grow_if_failing(added, round == rounds);
      if (added.empty()) break;
      add_states(added, "refinement " + std::to_string(refinement_round));
      stale = true;
    }
  };
  // Adaptive sizing: rounds until the sizing stops them; the last one's rollouts measure the final
  // plan. Where it would stop on a plateau, or with nothing to add, while most rollouts fail or no
  // start state has a way in, the plan grows where the goal is entered instead (entry_rounds times).
  const auto sized_rounds = [&] {
    SizingRule rule;
    rule.target = cp.target_success;
    rule.max_rounds = cp.max_refine_rounds;
    rule.budget = cp.plan_budget;
    Sizing sizing(rule);
    const int full = sizing_trials(cp.target_success, cp.refine_trials);
    for (;;) {
      roll_out();
      if (worth_confirming(last.successes, last.trials, static_cast<std::uint64_t>(full), cp.target_success))
        extend_round(last, rollouts(last.trials, full - static_cast<int>(last.trials)), *scene.space, cp.refine_radius);
      plan.round_trials.push_back(last.trials);
      plan.refine_trials = last.trials;
      // Every process of a cluster takes rank 0's clock, so that all stop at the same round.
      const bool late =
          cp.plan_seconds > 0 &&
          share_items(run.cluster, 1, 1, [&](std::size_t, int, std::vector<double>& out) {
            out.push_back(plan.timing.sampling_s + seconds_since(t_build) >= cp.plan_seconds ? 1.0 : 0.0);
          })[0][0] > 0.5;
      SizingStop stop = sizing.after_round(last.successes, last.trials, plan.stats.engine_calls, late);
      std::vector<Pose> added;
      if (stop == SizingStop::None || stop == SizingStop::Plateau) {
        added = last.added;
        const bool ending = stop == SizingStop::Plateau || added.empty();
        if ((refinement_round > 1 || added.empty()) && grow_if_failing(added, ending)) {
          stop = SizingStop::None;
          sizing.restart_patience();
        } else if (stop == SizingStop::None && added.empty()) {
          stop = SizingStop::NothingToAdd;
        }
      }
      plan.refined.push_back(stop == SizingStop::None ? last.added.size() : 0);
      plan.refine_successes.push_back(last.successes);
      if (stop != SizingStop::None) {
        plan.sizing_stopped = to_string(stop);
        return;
      }
      add_states(added, "refinement " + std::to_string(refinement_round));
    }
  };
  if (sized) sized_rounds();
  else refine(cp.refine_rounds);
  if (cp.refine_rounds == 0 && cp.entry_rounds > 0) {  // no rollouts: a plan without a way in grows
    assemble(plan.mdp, rows, /*keep=*/true);
    solve_plan(scene, opt, plan, run);
    std::vector<Pose> added;
    grow_if_failing(added, true);
    if (!added.empty()) add_states(added, "entry");
  }
  // Rollouts that mostly failed before the last states were added: refined again, growing where
  // they still fail.
  while (entries < cp.entry_rounds && stale && mostly_failing()) {
    const int before = entries;
    refine(cp.refine_rounds);
    if (entries == before) break;
  }
  if (!scene.robust.empty()) {
    assemble(plan.mdp, rows, /*keep=*/true);
    for (int round = 1; round <= kPersistenceRounds; ++round) {
      solve_plan(scene, opt, plan, run, /*warm=*/round > 1);
      PersistenceOptions po;
      po.seed = opt.seed;
      po.round = static_cast<std::size_t>(round);
      po.cluster = run.cluster;
      const auto t_rollouts = std::chrono::steady_clock::now();
      const PersistenceRound found = find_traps(
          scene, noise,
          [&] {
            return std::make_unique<CompositeExecutor>(scene, engine.make_checker(), plan.mdp, plan.solution,
                                                       *plan.tree, plan.executor);
          },
          sims, po);
      plan.timing.rollouts_s += seconds_since(t_rollouts);
      plan.stats.calls += found.stats.calls;
      plan.stats.engine_calls += found.stats.engine_calls;
      plan.persistence_failures.push_back(static_cast<std::uint64_t>(found.failures));
      plan.persistence_trapped.push_back(found.trapped.size());
      if (found.trapped.empty()) break;
      scale_trapped_rows(found.trapped, plan.mdp, rows);
    }
  }
  plan.composite = composite_stats(rows);
  plan.timing.refine_s = seconds_since(t0);
  assemble(plan.mdp, rows);
}
}  // namespace

void finish_plan(const Scene& scene, const Engine& engine, const PlanOptions& opt, Plan& plan, const RunSettings& run) {
  const int threads = resolve_threads(run.threads);
  SimPool sims(engine, threads);
  const auto noise = make_noise_model(scene);
  const auto t0 = std::chrono::steady_clock::now();
  if (!plan.tree) plan.tree = std::make_unique<KdTree>(plan.mdp.states, scene.space);
  Progress bar("transitions", plan.mdp.num_states(), run.progress);
  plan.timing.refine_s = 0.0;
  plan.timing.rows_s = 0.0;
  plan.timing.rollouts_s = 0.0;
  RowBuildOptions build;
  build.chunk_states = opt.chunk_states;
  build.threads = threads;
  build.journal = run.journal;
  build.stop = run.stop;
  build.progress = &bar;
  build.cluster = run.cluster;
  plan.stats = plan.sampling_stats;
  plan.timing.transitions_compute_s = 0.0;
  if (plan.method == Method::Full) {
    const auto t_rows = std::chrono::steady_clock::now();
    sum_cost(plan, build_full_transitions(scene, *noise, plan.mdp, *plan.tree, transition_options(opt), sims, build));
    plan.timing.rows_s = seconds_since(t_rows);
  } else {
    build_composite(scene, engine, opt, run, plan, build, sims, *noise);
  }
  bar.finish();
  plan.timing.transitions_s = seconds_since(t0);
  solve_plan(scene, opt, plan, run);
}

void solve_plan(const Scene& scene, const PlanOptions& opt, Plan& plan, const RunSettings& run, bool warm) {
  const auto t0 = std::chrono::steady_clock::now();
  SolveOptions so;
  so.gamma = scene.gamma;
  so.tolerance = opt.tolerance;
  so.max_iterations = opt.max_iterations;
  so.threads = resolve_threads(run.threads);
  const std::vector<double> start = warm ? plan.solution.value : std::vector<double>{};
  if (warm) so.initial = &start;
  plan.solution = value_iteration(plan.mdp, so);
  plan.timing.solve_s = seconds_since(t0);
  plan.timing.plan_s = plan.timing.sampling_s + plan.timing.transitions_s + plan.timing.solve_s;
  set_executor_options(scene, opt, plan);
}

std::vector<std::string> plan_warnings(const Scene& scene, const Plan& plan) {
  if (!builds_transitions(plan.method)) return {};
  std::vector<std::string> out = reach_warnings(goal_reach(plan.mdp, plan.solution, scene.start));
  if (!out.empty() || plan.refine_successes.empty() || plan.refine_trials == 0) return out;
  const std::uint64_t reached = plan.refine_successes.back(), trials = plan.refine_trials;
  if (mostly_failed(reached, trials))
    out.push_back("the plan's own rollouts in its last refinement round (planning's seeds) reached the goal in only " +
                  std::to_string(reached) + " of " + std::to_string(trials) +
                  ": expect most trials to fail. More contact samples (--samples), refinement rounds (--refine) or "
                  "entry rounds (--entry-rounds) may help; where the task's play is finer than the gap at the goal "
                  "region's centre, say it in the scene (clearance:, docs/scene-format.md) so that the engine's skins "
                  "are sized to it");
  return out;
}

void set_executor_options(const Scene& scene, const PlanOptions& opt, Plan& plan) {
  if (plan.method != Method::Composite) return;
  plan.executor.flight = composite_transition_options(scene, opt).flight;
  plan.executor.search.occlusion_radius = opt.composite.occlusion_radius;
}

std::unique_ptr<Plan> plan_full(const Scene& scene, const Engine& engine, const PlanOptions& opt,
                                const RunSettings& run) {
  auto plan = sample_plan(scene, engine, opt, Method::Full, run);
  finish_plan(scene, engine, opt, *plan, run);
  return plan;
}

std::unique_ptr<Plan> plan_composite(const Scene& scene, const Engine& engine, const PlanOptions& opt,
                                     const RunSettings& run) {
  auto plan = sample_plan(scene, engine, opt, Method::Composite, run);
  finish_plan(scene, engine, opt, *plan, run);
  return plan;
}

std::unique_ptr<Plan> plan_sarsa(const Scene& scene, const Engine& engine, const PlanOptions& opt,
                                 const RunSettings& run) {
  check_memory(scene, opt, Method::Sarsa);
  auto plan = std::make_unique<Plan>();
  plan->method = Method::Sarsa;
  const int threads = resolve_threads(run.threads);
  SimPool sims(engine, threads);
  const auto start = std::chrono::steady_clock::now();
  sample_uniform_states(scene, opt, run, threads, sims, *plan);
  plan->mdp.state_rows.assign(plan->mdp.num_states() + 1, 0);
  plan->mdp.row_outcomes.assign(1, 0);
  plan->timing.sampling_s = seconds_since(start);

  const auto t0 = std::chrono::steady_clock::now();
  plan->tree = std::make_unique<KdTree>(plan->mdp.states, scene.space);
  SarsaOptions so;
  so.alpha = opt.sarsa.alpha;
  so.epsilon = opt.sarsa.epsilon;
  so.initial_q = opt.sarsa.initial_q;
  so.epsilon_end = opt.sarsa.epsilon_end;
  so.lambda = opt.sarsa.lambda;
  so.explore = opt.sarsa.explore;
  so.gamma = scene.gamma;
  so.max_episode_steps = opt.sarsa.episode_steps > 0 ? opt.sarsa.episode_steps : scene.step_budget;
  so.seed = opt.seed;
  so.budget = opt.sarsa.budget ? opt.sarsa.budget : opt.samples * plan->mdp.actions.size() * kFullOutcomes;
  SceneEnvironment env(scene, engine, plan->mdp.states, *plan->tree, plan->mdp.actions, opt.seed);
  plan->sarsa = learn_sarsa(env, so);
  plan->timing.transitions_s = seconds_since(t0);  // the learning phase
  plan->timing.plan_s = seconds_since(start);
  plan->stats = sims.total();
  plan->stats.calls += env.stats().calls;
  plan->stats.engine_calls += env.stats().engine_calls;
  return plan;
}

std::unique_ptr<Plan> make_plan(const Scene& scene, const Engine& engine, const PlanOptions& opt, Method method,
                                const RunSettings& run) {
  switch (method) {
    case Method::Full: return plan_full(scene, engine, opt, run);
    case Method::Composite: return plan_composite(scene, engine, opt, run);
    case Method::Sarsa: return plan_sarsa(scene, engine, opt, run);
    case Method::Waypoint: break;
  }
  throw std::invalid_argument(std::string("make_plan: ") + to_string(method) + " does not plan");
}

std::vector<double> state_values(const Plan& plan) {
  if (plan.method != Method::Sarsa) return plan.solution.value;
  const std::size_t A = plan.mdp.actions.size(), S = plan.mdp.num_states();
  std::vector<double> v(S, 0.0);
  if (A == 0 || plan.sarsa.q.size() != S * A) return v;
  for (std::size_t s = 0; s < S; ++s) v[s] = *std::max_element(plan.sarsa.q.begin() + s * A, plan.sarsa.q.begin() + (s + 1) * A);
  return v;
}

std::unique_ptr<Controller> make_executor(const Scene& scene, const Engine& engine, const Plan& plan, bool localize) {
  std::unique_ptr<Controller> c;
  if (plan.method == Method::Sarsa)
    c = std::make_unique<SarsaPolicy>(plan.sarsa.q, *plan.tree, plan.mdp.actions);
  else if (plan.method == Method::Composite)
    c = std::make_unique<CompositeExecutor>(scene, engine.make_checker(), plan.mdp, plan.solution, *plan.tree,
                                            plan.executor);
  else
    c = std::make_unique<MdpPolicy>(plan.mdp, plan.solution, *plan.tree);
  if (!localize || scene.localize.empty()) return c;
  return std::make_unique<LocalizingExecutor>(scene, engine, std::move(c));
}

}  // namespace cmdp
