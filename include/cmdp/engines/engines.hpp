#pragma once
// The engine for a scene: Box2D for SE2 scenes (engines/box2d.hpp), Bullet for SE3 scenes
// (engines/bullet.hpp), each with its definition struct's defaults but for what is asked here.
#include <memory>
#include <string>

#include "cmdp/engine/simulator.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

struct EngineOptions {
  bool analytic_free_space = true;  // false: every step in the engine (--engine-only)
};

std::unique_ptr<Engine> make_engine(const Scene& scene, const EngineOptions& options = {});
// The engine a plan file recorded (by its name); InputError naming `source` if it is not one of
// cmdp's, or not the one for the scene's space.
std::unique_ptr<Engine> make_engine(const Scene& scene, const EngineInfo& info, const std::string& source);

}  // namespace cmdp
