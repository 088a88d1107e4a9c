#pragma once
// The planning pipelines end to end: sample states, index them, build transitions, solve.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cmdp/baselines/sarsa.hpp"
#include "cmdp/mdp/composite_transitions.hpp"
#include "cmdp/mdp/contact_sampler.hpp"
#include "cmdp/mdp/mdp.hpp"
#include "cmdp/mdp/row_builder.hpp"
#include "cmdp/mdp/value_iteration.hpp"
#include "cmdp/nn/kdtree.hpp"
#include "cmdp/policy/composite_executor.hpp"
#include "cmdp/policy/controller.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/engine/simulator.hpp"
#include "cmdp/method.hpp"
#include "cmdp/plan_options.hpp"

namespace cmdp {


// How the work is done, not what it computes: a plan is bit-identical for any of these.
struct RunSettings {
  int threads = 0;                          // worker threads; 0: all cores
  bool progress = false;                    // progress bars on stderr
  RowJournal* journal = nullptr;            // finish_plan: completed chunks are saved to and loaded from it
  const std::atomic<bool>* stop = nullptr;  // finish_plan: throws BuildInterrupted once *stop turns true
  Cluster* cluster = nullptr;               // finish_plan: the processes sharing its transition builds
};

// Each method's defaults: the paper's Table I sizes (full and SARSA 25000 states, composite 5000)
// and Monte Carlo outcomes (full M = 24; composite M = 8, its states being denser where it matters).
PlanOptions default_options(Method method);

struct PlanTiming {
  double sampling_s = 0.0;
  double transitions_s = 0.0;  // includes building the KD-tree
  double transitions_compute_s = 0.0;  // thread-seconds of the rows, over every session of a resumed build
  double refine_s = 0.0;       // of transitions_s, the refinement rounds (rollouts, new rows, reassignment, solves)
  double rows_s = 0.0;         // of transitions_s, building rows and reassigning them after refinement (shared by a cluster's ranks)
  double rollouts_s = 0.0;     // of transitions_s, the policy rollouts of refinement and persistence rounds
  double solve_s = 0.0;
  double plan_s = 0.0;
};

// Not movable: the tree indexes mdp.states in place.
struct Plan {
  Mdp mdp;
  std::unique_ptr<KdTree> tree;
  Solution solution;
  PlanTiming timing;
  SimStats stats;                   // simulator calls made while planning
  SimStats sampling_stats;          // of those, the calls made while sampling
  std::uint64_t candidates = 0;     // random poses drawn while sampling
  Method method = Method::Full;
  // Composite only:
  CompositeStats composite;
  std::uint64_t accepted_coerced = 0, accepted_probe = 0, decimated = 0;
  std::vector<std::uint64_t> refined;  // states added by each refinement round (they follow the sampled ones)
  std::vector<std::uint64_t> entry;    // states added by each entry round (mdp/entry_states.hpp), among them
  // Of each refinement round's refine_trials rollouts (planning's own seeds), those that reached
  // the goal: the plan's own estimate of its success, a round behind its last states.
  std::vector<std::uint64_t> refine_successes;
  std::uint64_t refine_trials = 0;
  // Adaptive sizing (refine_rounds auto, mdp/sizing.hpp): why its rounds ended ("" for fixed rounds).
  // Its last round's rollouts are of the final plan (that round adds nothing).
  std::string sizing_stopped;
  // Each round's rollouts: refine_trials, or, sized, as many as the target needs in a round that
  // could clear it (refine_trials above is then the last round's).
  std::vector<std::uint64_t> round_trials;
  // A robust composite plan's persistence rounds (mdp/persistence.hpp): per round, the rollouts
  // that failed and the rows scaled.
  std::vector<std::uint64_t> persistence_failures, persistence_trapped;
  ExecutorOptions executor;
  // SARSA only (its states and actions are in mdp, without transitions; solution stays empty):
  SarsaResult sarsa;
  Plan() = default;
  Plan(const Plan&) = delete;
  Plan& operator=(const Plan&) = delete;
};

// A plan in phases, so that the transition build can be saved and resumed (cmdp plan --resume):
// sample_plan draws the states (full: uniform, composite: contact-likely) and sets the actions;
// finish_plan builds the transitions (completed chunks to run.journal, loaded from it where saved;
// throws BuildInterrupted when *run.stop turns true) and solves, and for the composite MDP refines
// the cloud (CompositeParams::refine_rounds; each round's new states are journalled as a stage of
// their own); solve_plan runs value iteration only.
// Every simulation runs in simulators made from `engine` (one per worker thread).
std::unique_ptr<Plan> sample_plan(const Scene& scene, const Engine& engine, const PlanOptions& opt, Method method,
                                  const RunSettings& run = {});
void finish_plan(const Scene& scene, const Engine& engine, const PlanOptions& opt, Plan& plan,
                 const RunSettings& run = {});
// warm: start value iteration from plan.solution's values (SolveOptions::initial).
void solve_plan(const Scene& scene, const PlanOptions& opt, Plan& plan, const RunSettings& run = {}, bool warm = false);
// What the user must be told about a plan, each a sentence (empty when nothing): no way into the
// goal (mdp/goal_reach.hpp), or a last refinement round whose rollouts mostly failed.
std::vector<std::string> plan_warnings(const Scene& scene, const Plan& plan);
// The composite executor's settings follow from the scene and the options (done by solve_plan).
void set_executor_options(const Scene& scene, const PlanOptions& opt, Plan& plan);

// The full MDP (paper Section II).
std::unique_ptr<Plan> plan_full(const Scene& scene, const Engine& engine, const PlanOptions& opt,
                                const RunSettings& run = {});
// The composite MDP (paper Section III).
std::unique_ptr<Plan> plan_composite(const Scene& scene, const Engine& engine, const PlanOptions& opt,
                                     const RunSettings& run = {});

// SARSA (the paper's baseline [9]) over uniformly sampled states.
std::unique_ptr<Plan> plan_sarsa(const Scene& scene, const Engine& engine, const PlanOptions& opt,
                                 const RunSettings& run = {});

// An InputError when a plan of these options could not fit this machine's memory (before any work).
void check_memory(const Scene& scene, const PlanOptions& opt, Method method);

// Any planning method (full, composite, SARSA); std::invalid_argument for the waypoint controller.
std::unique_ptr<Plan> make_plan(const Scene& scene, const Engine& engine, const PlanOptions& opt, Method method,
                                const RunSettings& run = {});

// Per state, the value a picture shows: V from value iteration, or SARSA's greedy max_a Q(s, a).
std::vector<double> state_values(const Plan& plan);

// The controller that executes a plan: the nearest-state policy (full), the composite executor,
// or SARSA's greedy policy; inside the localizing executor if the scene has a localize block.
// `engine` gives the composite executor its geometry checker and the localizing one its simulator.
// Planning's own rollouts (refinement) pass localize = false: in them the fixture is where the scene says.
std::unique_ptr<Controller> make_executor(const Scene& scene, const Engine& engine, const Plan& plan,
                                          bool localize = true);

}  // namespace cmdp
