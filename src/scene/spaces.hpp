#pragma once
// The spaces a scene file may name (`space:`), each with its parts' reader: the one place where a
// space is found by its name. A new space is one entry here and its parts reader.
#include <string>
#include <vector>

#include "cmdp/scene.hpp"
#include "scene/reader.hpp"

namespace cmdp {

struct SceneSpace {
  const char* name;  // as a scene file says it
  SpacePtr (*make)(double angular_weight);
  // The scene's `body` and `obstacles` lists into scene.parts (its text rewritten where it must be,
  // so that a plan file holds the scene whole).
  void (*read_parts)(const Reader& rd, const YAML::Node& root, Scene& scene);
};

// In order; the first is a scene's space when it names none.
const std::vector<SceneSpace>& scene_spaces();
// The entry named `name`, or nullptr.
const SceneSpace* find_scene_space(const std::string& name);

void read_planar_parts(const Reader& rd, const YAML::Node& root, Scene& scene);  // scene/planar_parts.cpp
void read_solid_parts(const Reader& rd, const YAML::Node& root, Scene& scene);   // scene/solid_parts.cpp

}  // namespace cmdp
