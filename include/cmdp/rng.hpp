#pragma once
// Counter-based randomness (Random123 Philox4x64): a draw depends only on (seed, stream, ids, index),
// never on thread count, call order or the clock.
#include <Random123/philox.h>

#include <cmath>
#include <cstdint>

namespace cmdp {

// Disjoint purposes, so that e.g. evaluation never reuses the noise the planner saw.
enum class Stream : std::uint64_t {
  Simulate = 1,
  Sampling = 2,
  Transitions = 3,
  Evaluation = 4,
  Options = 5,
  Learning = 6,
  Validation = 7,
  Refinement = 8,
  Worlds = 9,        // robust planning: the world of a primitive action's outcome
  OptionWorlds = 10,  // ... and of an option's flight
  Persistence = 11,   // ... and the rollouts that look for its traps (mdp/persistence.hpp)
  Localization = 12,  // the localizing executor's simulated outcomes (policy/localizing_executor.hpp)
  Entry = 13,         // the flights out of the goal that find where it is entered (mdp/entry_states.hpp)
};

class CounterRng {
 public:
  CounterRng(std::uint64_t seed, Stream stream, std::uint64_t a = 0, std::uint64_t b = 0, std::uint64_t c = 0) {
    key_ = {{seed, static_cast<std::uint64_t>(stream)}};
    ctr_ = {{a, b, c, 0}};
  }

  std::uint64_t next_u64() {
    if (used_ == 4) {
      block_ = gen_(ctr_, key_);
      ctr_.v[3]++;
      used_ = 0;
    }
    return block_.v[used_++];
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Standard normal (Box-Muller; the second value is kept for the next call).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * M_PI * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

 private:
  r123::Philox4x64 gen_;
  r123::Philox4x64::key_type key_;
  r123::Philox4x64::ctr_type ctr_;
  r123::Philox4x64::ctr_type block_{};
  int used_ = 4;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace cmdp
