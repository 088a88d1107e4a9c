#include "cmdp/space/state_space.hpp"

namespace cmdp {

Twist random_direction(const StateSpace& space, CounterRng& rng, double length) {
  Twist a;
  for (int i = 0; i < space.twist_dim(); ++i) a[i] = rng.normal();
  const double n = a.norm();
  for (int i = 0; i < space.twist_dim(); ++i) a[i] = length * a[i] / n;
  return a;
}

}  // namespace cmdp
