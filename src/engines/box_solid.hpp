#pragma once
// Whether an SE3 solid is an axis-aligned box (its 8 points its bounds' corners): the engines with
// a box collider of their own (MuJoCo, DART) give such solids to it.
#include <algorithm>

#include "cmdp/geometry.hpp"

namespace cmdp {

// The box's centre and half sizes, or false.
inline bool as_box(const Solid& s, Vec3* centre, Vec3* half) {
  if (s.size() != 8) return false;
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3& v : s) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  int seen = 0;
  for (const Vec3& v : s) {
    const bool x = v.x == hi.x, y = v.y == hi.y, z = v.z == hi.z;
    if ((v.x != lo.x && !x) || (v.y != lo.y && !y) || (v.z != lo.z && !z)) return false;
    seen |= 1 << (x + 2 * y + 4 * z);
  }
  if (seen != 255) return false;
  *centre = {(lo.x + hi.x) / 2, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2};
  *half = {(hi.x - lo.x) / 2, (hi.y - lo.y) / 2, (hi.z - lo.z) / 2};
  return true;
}

}  // namespace cmdp
