#pragma once
// Contact-likely states for the composite MDP (paper III-A, Alg. 1, eq. 5), and spatial decimation.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "cmdp/mdp/sampler.hpp"
#include "cmdp/plan_options.hpp"

namespace cmdp {

struct ContactSamplerOptions {
  std::size_t samples = kCompositeSamples;  // contact-likely states kept (goal states on top)
  double depth = CompositeParams{}.depth;  // n: how many sigma the cloud extends above the contact manifold
  ContactTest test = CompositeParams{}.test;
  int probe_actions = 16;          // random commands tried per valid candidate
  int probe_steps = 1;             // forward steps per command (the iteration limit of Alg. 1)
  double decimate_radius = default_decimation_radius(kCompositeSamples);  // r: drop a candidate with more than k kept states within r
  int decimate_neighbours = CompositeParams{}.decimate_neighbours;  // k; 0 turns decimation off
  SamplerOptions base;             // seed, threads, goal states, coercion limit
};

struct ContactSamples {
  SampledStates sampled;
  std::uint64_t accepted_coerced = 0;  // invalid candidates coerced into contact
  std::uint64_t accepted_probe = 0;    // valid candidates that a command brought into contact
  std::uint64_t decimated = 0;         // accepted candidates dropped by decimation
};

// Candidates are decimated as they are accepted, in candidate order, so sampling goes on until
// `samples` states are kept: dense places (the flat resting manifold, where coercion piles states
// up) stop growing and the rest of the contact region fills in.
ContactSamples sample_contact_likely(const Scene& scene, const ContactSamplerOptions& opt, SimPool& sims,
                                     Progress* progress);

// Spatial decimation: counts already-kept states within a fixed radius (the space's planning
// metric) with a uniform grid of cells of that size over the space's embedding; insert() keeps a state.
class DecimationGrid {
 public:
  DecimationGrid(double radius, const StateSpace& space);
  int count_within(const Pose& p) const;
  void insert(const Pose& p);

 private:
  // Cell coordinates packed into one key, bits_ per axis (wrapping far apart, never between
  // neighbours: each neighbourhood's keys are distinct, so nothing is counted twice).
  std::int64_t key(const std::int64_t* cell) const;
  void cell_of(const Pose& p, std::int64_t* cell) const;
  double r_;
  const StateSpace* space_;
  int n_, bits_;
  std::unordered_map<std::int64_t, std::vector<Pose>> cells_;
};

}  // namespace cmdp
