// One default per option: the per-stage structs of mdp/ that the planner fills from PlanOptions
// start from the registry's defaults (default_options), so that a stage used on its own (in a test,
// a benchmark, a program of a user's) computes what a default plan computes.
#include <gtest/gtest.h>

#include "cmdp/mdp/composite_transitions.hpp"
#include "cmdp/mdp/contact_sampler.hpp"
#include "cmdp/mdp/reachable.hpp"
#include "cmdp/mdp/refinement.hpp"
#include "cmdp/mdp/sampler.hpp"
#include "cmdp/mdp/transitions.hpp"
#include "cmdp/parameters.hpp"
#include "cmdp/planner.hpp"

using namespace cmdp;

TEST(Defaults, EveryStageStartsFromTheRegistrysDefaults) {
  const PlanOptions full = default_options(Method::Full), composite = default_options(Method::Composite);
  const CompositeParams& cp = composite.composite;

  const SamplerOptions sampler;
  EXPECT_EQ(sampler.samples, full.samples);
  EXPECT_EQ(sampler.goal_samples, full.goal_samples);
  EXPECT_EQ(TransitionOptions{}.samples_per_action, full.samples_per_action);

  const ContactSamplerOptions contact;
  EXPECT_EQ(contact.samples, composite.samples);
  EXPECT_EQ(contact.depth, cp.depth);
  EXPECT_EQ(contact.test, cp.test);
  EXPECT_EQ(contact.decimate_radius, default_decimation_radius(composite.samples));
  EXPECT_EQ(contact.decimate_neighbours, cp.decimate_neighbours);

  const CompositeTransitionOptions transitions;
  EXPECT_EQ(transitions.far_radius, cp.far_radius);
  EXPECT_EQ(transitions.too_far_share, cp.too_far_share);
  EXPECT_EQ(transitions.option_samples, cp.option_samples);
  EXPECT_EQ(transitions.tau, cp.tau);
  EXPECT_EQ(transitions.assign_k, cp.assign_k);
  EXPECT_EQ(ReachableOptions{}.occlusion_radius, cp.occlusion_radius);

  const RefinementOptions refine;
  EXPECT_EQ(refine.trials, cp.refine_trials);
  EXPECT_EQ(refine.radius, cp.refine_radius);
}

TEST(Defaults, EveryDefaultIsWithinItsRegistryRange) {
  // Each method's default of each of its parameters passes the check a flag's value would.
  for (Method m : {Method::Full, Method::Composite, Method::Sarsa}) {
    const PlanOptions o = default_options(m);
    for (const Parameter& p : parameters()) {
      if (!p.applies_to(m)) continue;
      PlanOptions again = default_options(m);
      EXPECT_NO_THROW(set_parameter(again, p, p.get(o))) << p.name;
    }
  }
  EXPECT_EQ(default_options(Method::Composite).samples, kCompositeSamples);
  EXPECT_EQ(default_options(Method::Composite).samples_per_action, kCompositeOutcomes);
  EXPECT_EQ(default_options(Method::Sarsa).samples, kFullSamples);
}
