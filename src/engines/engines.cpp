#include "cmdp/engines/engines.hpp"

#include "cmdp/engines/box2d.hpp"
#include "cmdp/engines/bullet.hpp"
#include "cmdp/error.hpp"

namespace cmdp {

namespace {
bool is_se3(const Scene& scene) { return scene.space->name() == "se3"; }
}  // namespace

std::unique_ptr<Engine> make_engine(const Scene& scene, const EngineOptions& options) {
  if (is_se3(scene)) {
    BulletDef def;
    def.analytic_free_space = options.analytic_free_space;
    return make_bullet_engine(scene, def);
  }
  Box2DDef def;
  def.analytic_free_space = options.analytic_free_space;
  return make_box2d_engine(scene, def);
}

std::unique_ptr<Engine> make_engine(const Scene& scene, const EngineInfo& info, const std::string& source) {
  const char* expected = is_se3(scene) ? "bullet" : "box2d";
  if (info.name != expected)
    throw InputError(source, 0, "the plan's engine is '" + info.name + "', but its " + scene.space->name() +
                                    " scene runs on " + expected);
  return is_se3(scene) ? make_bullet_engine(scene, info, source) : make_box2d_engine(scene, info, source);
}

}  // namespace cmdp
