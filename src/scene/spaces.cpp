#include "scene/spaces.hpp"

#include "cmdp/space/se2.hpp"
#include "cmdp/space/se3.hpp"

namespace cmdp {

const std::vector<SceneSpace>& scene_spaces() {
  static const std::vector<SceneSpace> spaces = {
      {"se2", [](double w) -> SpacePtr { return std::make_shared<Se2Space>(w); }, read_planar_parts},
      {"se3", [](double w) -> SpacePtr { return std::make_shared<Se3Space>(w); }, read_solid_parts},
  };
  return spaces;
}

const SceneSpace* find_scene_space(const std::string& name) {
  for (const SceneSpace& s : scene_spaces())
    if (name == s.name) return &s;
  return nullptr;
}

}  // namespace cmdp
