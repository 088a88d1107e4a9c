#include "cmdp/mdp/actions.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace cmdp {

std::vector<Twist> lattice_directions(int dim, int k) {
  if (k < 1 || k > 8) throw std::invalid_argument("action resolution must be between 1 and 8");
  if (dim < 1 || dim > kMaxCoords) throw std::invalid_argument("lattice dimension out of range");
  std::vector<Twist> out;
  int c[kMaxCoords];
  std::fill(c, c + dim, -k);
  for (;;) {
    // Each ray from the origin meets the cube's surface once: no direction repeats.
    int reach = 0;
    for (int i = 0; i < dim; ++i) reach = std::max(reach, std::abs(c[i]));
    if (reach == k) {
      Twist t;
      for (int i = 0; i < dim; ++i) t[i] = double(c[i]);
      const double n = t.norm();
      for (int i = 0; i < dim; ++i) t[i] = t[i] / n;
      out.push_back(t);
    }
    int i = dim - 1;  // odometer, last component fastest
    while (i >= 0 && c[i] == k) c[i--] = -k;
    if (i < 0) break;
    ++c[i];
  }
  return out;
}

}  // namespace cmdp
