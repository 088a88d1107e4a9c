#pragma once
// What shapes a plan, with the one default of each value (Box2D's definition structs: one place for
// a default). The per-stage structs of mdp/ take theirs from here, and default_options(method)
// (planner.hpp) gives each method its own; the parameter registry (parameters.hpp) lists them all.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace cmdp {

// The methods' sizes (the paper's Table I): the full MDP and SARSA 25000 states with M = 24 Monte
// Carlo outcomes per (state, action); the composite MDP 5000 contact-likely states with M = 8, its
// states being denser where it matters.
inline constexpr std::size_t kFullSamples = 25000, kCompositeSamples = 5000;
inline constexpr int kFullOutcomes = 24, kCompositeOutcomes = 8;

// Decimation radius for a composite cloud of `samples` states when none is given: 0.04 at 5000,
// shrinking as 1/sqrt(samples) because the cloud is mostly the (2-D) resting manifold.
inline double default_decimation_radius(std::size_t samples) {
  return 0.04 * std::sqrt(5000.0 / static_cast<double>(samples > 0 ? samples : 1));
}

// refine_rounds "auto" (default_options' choice for the composite MDP; cmdp/mdp/sizing.hpp): rounds
// until the plan's own measured success reaches target_success, stops rising, or a budget is spent.
inline constexpr int kAutoRounds = -1;

enum class ContactTest {
  Probe,      // Alg. 1: random commands scaled by (1 + n sigma) simulated forward until contact
  Clearance,  // fast equivalent: clearance <= probe_steps (1 + n sigma) dt
};
ContactTest parse_contact_test(const std::string& name);  // "probe" | "clearance"
const char* to_string(ContactTest t);

enum class TauMode {
  Distance,  // the paper: tau = DIST(s, s') / dt (unit-speed commands)
  Measured,  // the mean number of steps the option actually took to reach s'
};
TauMode parse_tau_mode(const std::string& name);  // "distance" | "measured"
const char* to_string(TauMode mode);

// The composite MDP's own parameters (paper Section III); see docs/architecture.md for defaults.
struct CompositeParams {
  double depth = 2.0;                 // n: the contact cloud reaches (1 + n sigma) dt above contact
  ContactTest test = ContactTest::Probe;
  double decimate_radius = 0.0;       // r; 0: 0.04 sqrt(5000 / samples) (the cloud is mostly a surface)
  int decimate_neighbours = 4;        // k (0: no decimation)
  double far_radius = 0.06;           // NUMTOOFAR distance; also "free space" and "close" for flights
  double too_far_share = 0.5;         // mu
  double occlusion_radius = 0.05;     // Alg. 2 cone radius
  std::size_t max_targets = 16;       // options per surface point (nearest reachable first)
  double max_option_distance = 1.5;   // options reach at most this far (metric)
  int option_samples = 8;             // FBSIM runs per option
  TauMode tau = TauMode::Distance;
  int assign_k = 3;                   // primitive outcomes go to their k nearest states (1: the nearest, the paper)
  int refine_rounds = 2;              // policy-driven refinement rounds (mdp/refinement.hpp); 0: none; kAutoRounds: sized
  int refine_trials = 200;            // rollouts per round (auto: at least, and enough to show the target)
  double refine_radius = 0.02;        // visited poses farther than this from every state are added
  int entry_rounds = 2;               // rounds of states where the goal is entered, for a plan without a way in (mdp/entry_states.hpp)
  // Adaptive sizing's (refine_rounds auto):
  double target_success = 0.99;       // stop once the 95% lower bound of the plan's own success reaches this
  int max_refine_rounds = 12;         // rounds of rollouts at most
  std::uint64_t plan_budget = 0;      // no new round once the plan's engine calls reach this (0: none)
  double plan_seconds = 0.0;          // no new round once planning took this long (0: none; a clock, not deterministic)
};

// SARSA's own parameters; states come from PlanOptions::samples (uniform, as the full MDP's). The
// struct's defaults are the paper's plain SARSA; default_options(Method::Sarsa) turns on the
// learning aids that give it a fair chance on a sparse reward (docs/reproducing-the-paper.md
// measures each).
struct SarsaParams {
  std::uint64_t budget = 0;  // simulator calls; 0: what the full MDP's transitions use (samples x actions x 24)
  double alpha = 0.1;
  double epsilon = 0.1;
  double epsilon_end = 0.1;
  double initial_q = 0.0;
  double lambda = 0.0;
  double explore = 0.0;
  int episode_steps = 0;     // learning episodes' length; 0: the task's step budget
};

// The paper's plain SARSA from `p` (its budget, alpha and initial values kept): one-step, epsilon
// 0.1 throughout, every episode from the start region and as long as the task's step budget.
SarsaParams plain_sarsa(SarsaParams p);

// What shapes a plan: every field is in the parameter registry (cmdp/parameters.hpp), which writes
// them to plan files and reports and makes them command-line flags. The struct's defaults are the
// full MDP's; default_options() gives each method its own. How the work is done is RunSettings'.
struct PlanOptions {
  std::size_t samples = kFullSamples;  // sampled states (goal states come on top)
  std::size_t goal_samples = 50;     // explicit states per goal region
  int action_resolution = 1;         // the space's coarsest action set (26 for SE2)
  int samples_per_action = kFullOutcomes;  // M, Monte Carlo outcomes per (state, action)
  std::uint64_t seed = 0;
  bool goal_rows = false;            // also simulate goal states (see TransitionOptions::goal_rows)
  std::size_t chunk_states = 256;    // transition build unit: what is saved and resumed (see row_builder.hpp)
  double tolerance = 1e-7;           // value iteration stopping threshold
  int max_iterations = 20000;
  CompositeParams composite;
  SarsaParams sarsa;
};

}  // namespace cmdp
