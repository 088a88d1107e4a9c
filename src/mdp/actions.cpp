#include "cmdp/mdp/actions.hpp"

#include <cstdlib>
#include <algorithm>
#include <stdexcept>

namespace cmdp {

std::vector<Twist> make_action_set(int k) {
  if (k < 1 || k > 8) throw std::invalid_argument("action resolution must be between 1 and 8");
  std::vector<Twist> out;
  for (int i = -k; i <= k; ++i)
    for (int j = -k; j <= k; ++j)
      for (int l = -k; l <= k; ++l) {
        // Each ray from the origin meets the cube's surface once: no direction repeats.
        if (std::max({std::abs(i), std::abs(j), std::abs(l)}) != k) continue;
        const Twist t{double(i), double(j), double(l)};
        const double n = t.norm();
        out.push_back({t.vx / n, t.vy / n, t.omega / n});
      }
  return out;
}

}  // namespace cmdp
