#include "cmdp/mdp/sizing.hpp"

#include "cmdp/eval/evaluate.hpp"

namespace cmdp {

const char* to_string(SizingStop stop) {
  switch (stop) {
    case SizingStop::None: return "not stopped";
    case SizingStop::Target: return "reached the target";
    case SizingStop::Plateau: return "success stopped rising";
    case SizingStop::RoundLimit: return "round limit";
    case SizingStop::Budget: return "engine-call budget spent";
    case SizingStop::Time: return "time budget spent (not deterministic)";
    case SizingStop::NothingToAdd: return "nothing left to add";
  }
  return "?";
}

int sizing_trials(double target, int at_least) {
  int n = at_least > 1 ? at_least : 1;
  for (;; ++n) {  // the lower bound of n in n rises with n; targets are capped below 1 (the registry)
    double lo = 0.0, hi = 0.0;
    wilson95(n, n, lo, hi);
    if (lo >= target || n >= 1000000) return n;
  }
}

bool worth_confirming(std::uint64_t successes, std::uint64_t trials, std::uint64_t full, double target) {
  if (full <= trials) return false;
  double lo = 0.0, hi = 0.0;
  wilson95(static_cast<int>(successes + (full - trials)), static_cast<int>(full), lo, hi);
  return lo >= target;
}

SizingStop Sizing::after_round(std::uint64_t successes, std::uint64_t trials, std::uint64_t engine_calls, bool late) {
  ++rounds_;
  double lo = 0.0, hi = 0.0;
  wilson95(static_cast<int>(successes), static_cast<int>(trials), lo, hi);
  if (trials > 0 && lo >= rule_.target) return SizingStop::Target;
  if (rule_.budget > 0 && engine_calls >= rule_.budget) return SizingStop::Budget;
  if (late) return SizingStop::Time;
  const double share = trials > 0 ? static_cast<double>(successes) / static_cast<double>(trials) : 0.0;
  // A round far below the best (its 95% interval wholly under the best round's) says the last
  // additions unsettled the plan, not that it stopped improving: it neither counts towards a
  // plateau nor resets it (se3_hole_beside_start's rounds 148, 179, 120, 173 of 200 stopped at
  // 86.5%; the rounds after them reach 190-197).
  if (rounds_ == 1 || share > best_) {
    best_ = share;
    best_lo_ = lo;
    since_best_ = 0;
  } else if (hi >= best_lo_) {
    ++since_best_;
  }
  if (rounds_ >= rule_.max_rounds) return SizingStop::RoundLimit;
  if (since_best_ >= rule_.patience) return SizingStop::Plateau;
  return SizingStop::None;
}

}  // namespace cmdp
