#pragma once
// A scene's copy scaled by k (issue 31's scale property): every length -- the parts, the
// workspace's, goals' and start's positions, the angular weight, a stated scale or clearance --
// and dt times k; angles, friction and the noise (relative to the unit command) as they are. With
// the speed of a unit command unchanged (one unit per second), a step moves k times as far: the
// same task drawn k times as large.
#include <yaml-cpp/yaml.h>

#include <string>

namespace cmdp_test {

inline void scale_numbers(YAML::Node n, double k) {  // every number under n
  if (n.IsScalar()) {
    n = n.as<double>() * k;
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) scale_numbers(n[i], k);
  } else if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) scale_numbers(it->second, k);
  }
}

inline void scale_solid(YAML::Node solid, double k) {
  if (solid.IsSequence()) return scale_numbers(solid, k);  // an SE2 polygon
  for (auto it = solid.begin(); it != solid.end(); ++it) {
    const std::string kind = it->first.Scalar();
    YAML::Node body = it->second;
    if (kind == "box" || kind == "hull") scale_numbers(body, k);
    if (kind == "prism") {
      scale_numbers(body["radius"], k);
      scale_numbers(body["z"], k);
      if (body["center"]) scale_numbers(body["center"], k);
    }
  }
}

inline void scale_region(YAML::Node region, double k) {
  for (const char* axis : {"x", "y", "z"})
    if (region[axis]) scale_numbers(region[axis], k);
}

inline std::string scaled_scene(const std::string& text, double k) {
  YAML::Node root = YAML::Load(text);
  for (const char* list : {"body", "obstacles"})
    for (std::size_t i = 0; i < root[list].size(); ++i) scale_solid(root[list][i], k);
  scale_region(root["workspace"], k);
  if (root["workspace"]["angular_weight"]) scale_numbers(root["workspace"]["angular_weight"], k);
  for (auto it = root["goals"].begin(); it != root["goals"].end(); ++it) scale_region(it->second, k);
  scale_region(root["start"], k);
  scale_numbers(root["physics"]["dt"], k);
  for (const char* key : {"scale", "clearance"})
    if (root[key]) scale_numbers(root[key], k);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  return out.c_str();
}

}  // namespace cmdp_test
