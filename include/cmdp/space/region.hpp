#pragma once
// A box in a state space's coordinates: the workspace, goal and start regions.
#include <array>
#include <string>

#include "cmdp/pose.hpp"

namespace cmdp {

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  bool contains(double v) const { return lo <= v && v <= hi; }
  double width() const { return hi - lo; }
  double mid() const { return 0.5 * (lo + hi); }
};

struct Region {
  std::string name;
  int dim = 0;                                // coordinates bounded (the space's dimension)
  std::array<Interval, kMaxCoords> axis{};    // axis[i] bounds coordinate i

  bool contains(const Pose& p) const {
    for (int i = 0; i < dim; ++i)
      if (!axis[i].contains(p[i])) return false;
    return true;
  }
  Pose center() const {
    Pose c;
    for (int i = 0; i < dim; ++i) c[i] = axis[i].mid();
    return c;
  }
};

}  // namespace cmdp
