#pragma once
// Contact-likely states for the composite MDP (paper III-A, Alg. 1, eq. 5), and spatial decimation.
#include <cstdint>
#include <string>
#include <vector>

#include "cmdp/mdp/sampler.hpp"

namespace cmdp {

enum class ContactTest {
  Probe,      // Alg. 1: random commands scaled by (1 + n sigma) simulated forward until contact
  Clearance,  // fast equivalent: clearance <= probe_steps (1 + n sigma) dt
};
ContactTest parse_contact_test(const std::string& name);  // "probe" | "clearance"
const char* to_string(ContactTest t);

struct ContactSamplerOptions {
  std::size_t samples = 5000;      // contact-likely states before decimation (goal states on top)
  double depth = 2.0;              // n: how many sigma the cloud extends above the contact manifold
  ContactTest test = ContactTest::Probe;
  int probe_actions = 16;          // random commands tried per valid candidate
  int probe_steps = 1;             // forward steps per command (the iteration limit of Alg. 1)
  double decimate_radius = 0.02;   // r: drop a state with more than k kept neighbours within r
  int decimate_neighbours = 3;     // k; 0 turns decimation off
  SamplerOptions base;             // seed, threads, goal states, coercion limit
};

struct ContactSamples {
  SampledStates sampled;
  std::uint64_t accepted_coerced = 0;  // invalid candidates coerced into contact
  std::uint64_t accepted_probe = 0;    // valid candidates that a command brought into contact
  std::uint64_t decimated = 0;         // removed by decimation
};

ContactSamples sample_contact_likely(const Scene& scene, const ContactSamplerOptions& opt, SimPool& sims,
                                     Progress* progress);

// Indices of the states kept by one pass in order: a state is dropped when more than
// `max_neighbours` already-kept states lie within `radius` (metric distance).
std::vector<std::uint32_t> decimate(const std::vector<Pose>& states, double angular_weight, double radius,
                                    int max_neighbours);

}  // namespace cmdp
