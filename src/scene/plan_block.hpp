#pragma once
// A scene's `plan` block: its own defaults for its plans, per method (Scene::plan_defaults).
#include "cmdp/scene.hpp"
#include "scene/reader.hpp"

namespace cmdp {

// `plan: {composite: {samples: 500, ...}, full: {...}}`: each value checked as its flag's would be.
void read_plan_defaults(const Reader& rd, const YAML::Node& plan, Scene& scene);

}  // namespace cmdp
