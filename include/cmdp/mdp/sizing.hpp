#pragma once
// Adaptive sizing of a composite plan (refine_rounds "auto", the default): refinement goes on round
// after round, each round's rollouts of the solved policy (planning's own seeds, never the
// evaluation's) measuring it and the poses they visit growing the cloud where it fails, until the
// 95% lower bound of that measured success reaches a target, the success stops rising, a round cap,
// or a budget of engine calls (deterministic) or seconds (not: say so) is spent. The last round's
// rollouts are of the final plan (nothing is added after them), so its estimate is the plan's own.
#include <cstdint>
#include <string>

namespace cmdp {

enum class SizingStop {
  None,         // go on: add the round's poses and roll out again
  Target,       // the lower bound reached the target
  Plateau,      // `patience` rounds within chance of the best before them (their 95% intervals
                // overlap), none above it; a round far below (no overlap) counts for nothing
  RoundLimit,   // max_rounds rounds of rollouts
  Budget,       // the plan's engine calls reached the budget
  Time,         // the plan's seconds reached the limit (a clock: not deterministic)
  NothingToAdd, // the rollouts visited no pose that no state stands for, and no entry state was found
};
const char* to_string(SizingStop stop);  // "reached the target", ...

struct SizingRule {
  double target = 0.99;         // of the Wilson 95% lower bound of a round's success
  int patience = 2;             // rounds without improvement that end it
  int max_rounds = 12;          // rounds of rollouts at most
  std::uint64_t budget = 0;     // engine calls (0: none); a time limit is the caller's (after_round's `late`)
};

// The rollouts a round needs for a perfect score to clear the target: at least `at_least`, and
// 381 for 0.99 (200 successes in 200 have a lower bound of 0.981 only).
int sizing_trials(double target, int at_least);
// Whether a round of `successes` in `trials` rollouts, extended to `full` with every one of the rest
// succeeding, would clear the target: then its rollouts go on to `full` (a round far from the
// target needs no more to say where it fails, and adds fewer states).
bool worth_confirming(std::uint64_t successes, std::uint64_t trials, std::uint64_t full, double target);

// The decision after each round's rollouts.
class Sizing {
 public:
  explicit Sizing(const SizingRule& rule) : rule_(rule) {}
  // successes of trials; the plan's engine calls and seconds so far (`late`: the seconds are over,
  // as agreed by every process of a cluster). Target before the budgets, the budgets before the rest.
  SizingStop after_round(std::uint64_t successes, std::uint64_t trials, std::uint64_t engine_calls, bool late);
  // The plan grew where the goal is entered instead of stopping: count patience afresh.
  void restart_patience() { since_best_ = 0; }

 private:
  SizingRule rule_;
  int rounds_ = 0, since_best_ = 0;
  double best_ = 0.0;     // the best share of successes (rounds may differ in rollouts)
  double best_lo_ = 0.0;  // its round's 95% lower bound
};

}  // namespace cmdp
