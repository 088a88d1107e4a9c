#pragma once
// Reading a scene file (docs/scene-format.md): typed values from YAML nodes, every failure naming
// the file, the line and the key path (InputError). Shared by the scene's parts (scene/parts_*.cpp),
// its plan block and the scene itself.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cmdp/error.hpp"
#include "cmdp/geometry.hpp"
#include "cmdp/space/region.hpp"
#include "cmdp/space/state_space.hpp"

namespace cmdp {

// What a scene may hold. Box2D computes in single precision: beyond these magnitudes its contact
// tolerances (0.005) and skins (0.01) are lost to rounding, and a value that a float cannot hold
// aborts inside the engine. A scene is refused at its line instead.
constexpr double kMaxLength = 1000.0;  // |x|, |y| of every vertex and region bound; the angular weight
constexpr double kMaxFriction = 100.0;
constexpr double kMaxDt = 10.0;
constexpr double kMaxSigma = 100.0;  // noise per unit command
constexpr int kMaxStepBudget = 1000000;
constexpr std::size_t kMaxPolygons = 10000;  // shapes in the body's or the obstacles' list
constexpr std::size_t kMaxSolidPoints = 1000;
constexpr std::size_t kMaxSceneBytes = 16u << 20;

// Reads YAML nodes into typed values; every failure names the file, the line and the key path.
// Lengths (length(), length_interval(), point(), a region's length axes) are read in the file's
// units and returned in planner units (the file's lengths over its scale, cmdp/scene.hpp
// SceneUnits); their limits (kMaxLength, a solid's thinnest) hold in planner units and are said
// in the file's.
class Reader {
 public:
  explicit Reader(std::string source, double scale = 1.0) : source_(std::move(source)), scale_(scale) {}
  // A reader of lengths as they are, without their limits or a solid's thinnest: what measures the
  // body before its scale is known (parse_scene reads the scene again with the scale).
  static Reader survey(std::string source) {
    Reader r(std::move(source));
    r.surveying_ = true;
    r.max_length_ = 1e300;
    r.min_size_ = 0.0;
    return r;
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const YAML::Mark m = at.Mark();
    throw InputError(source_, m.line >= 0 ? m.line + 1 : 0, what);
  }

  void require_map(const YAML::Node& n, const std::string& path) const {
    if (!n.IsMap()) fail(n, "'" + path + "' must be a mapping of keys to values");
  }

  // Unknown and duplicate keys are errors: a typo must not silently fall back to a default.
  void check_keys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed) const {
    require_map(map, path);
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (!it->first.IsScalar()) fail(it->first, "keys of '" + path + "' must be plain names");
      const std::string key = it->first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(it->first, "unknown key '" + key + "' in '" + path + "' (allowed: " + list + ")");
      }
      if (!seen.insert(key).second) fail(it->first, "duplicate key '" + key + "' in '" + path + "'");
    }
  }

  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& path) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) fail(map, "missing key '" + key + "' in '" + path + "'");
    return n;
  }

  // A finite number within [lo, hi] (what the engines can compute with; see kMaxLength).
  double number(const YAML::Node& n, const std::string& path, double lo = -kMaxLength, double hi = kMaxLength) const {
    if (!n.IsScalar()) fail(n, "'" + path + "' must be a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, "'" + path + "' must be a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(n, "'" + path + "' must be a finite number, got '" + n.Scalar() + "'");
    if (v < lo || v > hi) {
      std::ostringstream os;
      os << "'" << path << "' must lie within [" << lo << ", " << hi << "], got " << n.Scalar();
      fail(n, os.str());
    }
    return v;
  }

  int integer(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, "'" + path + "' must be an integer");
    try {
      return n.as<int>();
    } catch (const YAML::Exception&) {
      fail(n, "'" + path + "' must be an integer, got '" + n.Scalar() + "'");
    }
  }

  std::string text(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, "'" + path + "' must be a string");
    return n.Scalar();
  }

  Interval interval(const YAML::Node& n, const std::string& path, double limit) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, "'" + path + "' must be a pair [lo, hi]");
    Interval iv{number(n[0], path + "[0]", -limit, limit), number(n[1], path + "[1]", -limit, limit)};
    if (!(iv.lo < iv.hi)) {
      std::ostringstream os;
      os << "'" << path << "' is empty: [" << iv.lo << ", " << iv.hi << "] needs lo < hi";
      fail(n, os.str());
    }
    return iv;
  }

  // A length in the file's units, within +-max_length() planner units, in planner units.
  double length(const YAML::Node& n, const std::string& path) const {
    return to_planner(number(n, path, -max_length_ * scale_, max_length_ * scale_));
  }
  Interval length_interval(const YAML::Node& n, const std::string& path) const {
    const Interval iv = interval(n, path, max_length_ * scale_);
    return {to_planner(iv.lo), to_planner(iv.hi)};
  }

  // A box over the space's coordinates, each read by its axis name.
  Region region(const StateSpace& space, const YAML::Node& n, const std::string& path, bool named) const {
    std::vector<std::string> keys;
    for (int a = 0; a < space.dim(); ++a) keys.push_back(space.axis_name(a));
    if (named) keys.push_back("name");
    check_keys(n, path, keys);
    Region r = space.region("");
    for (int a = 0; a < space.dim(); ++a) {
      const YAML::Node v = require(n, space.axis_name(a), path);
      const std::string at = path + "." + space.axis_name(a);
      r.axis[a] = a < space.length_axes() ? length_interval(v, at) : interval(v, at, space.coordinate_limit(a));
    }
    if (named && n["name"]) r.name = text(n["name"], path + ".name");
    return r;
  }

  const std::string& source() const { return source_; }
  double to_planner(double length) const { return length / scale_; }
  double scale() const { return scale_; }
  double max_length() const { return max_length_; }
  double min_size() const { return min_size_; }  // a solid's thinnest, planner units
  bool surveying() const { return surveying_; }
  // What a message giving planner-unit lengths adds when the scale is not 1.
  std::string scale_note() const {
    if (scale_ == 1.0) return "";
    std::ostringstream os;
    os << " (lengths in units of the scene's scale, " << scale_ << ")";
    return os.str();
  }
  // A planner-unit length as the file says it ("0.01", or "0.0002 (0.01 of the scale)").
  std::string in_file_units(double planner_length) const {
    std::ostringstream os;
    os << planner_length * scale_;
    if (scale_ != 1.0) os << " (" << planner_length << " of the scale)";
    return os.str();
  }

 private:
  std::string source_;
  double scale_ = 1.0;  // the file's units per planner unit
  double max_length_ = kMaxLength;
  double min_size_ = 0.01;  // what Bullet's skins leave room for
  bool surveying_ = false;
};

}  // namespace cmdp
