#include "cmdp/engines/engines.hpp"

#include <algorithm>

#include "cmdp/engines/box2d.hpp"
#include "cmdp/engines/bullet.hpp"
#include "cmdp/engines/dart.hpp"
#include "cmdp/engines/mixed.hpp"
#include "cmdp/engines/mujoco.hpp"
#include "cmdp/error.hpp"

namespace cmdp {

const std::vector<EngineEntry>& engine_registry() {
  static const std::vector<EngineEntry> engines = {
      // Measured on the bench (tests/engines): slide error 3e-7, creep 8e-5, clearance -0.0095
      // (its skins, 0.01 per shape, overlap; the true shapes stay apart).
      {"box2d", "se2", "Box2D 2.4.1: planar polygons, exact Coulomb friction", {1e-4, 5e-4, 0.012},
       [](const Scene& scene, const EngineOptions& o) {
         Box2DDef def = box2d_def_for(scene);
         def.analytic_free_space = o.analytic_free_space;
         return make_box2d_engine(scene, def);
       },
       [](const Scene& scene, const EngineInfo& info, const std::string& source) {
         return make_box2d_engine(scene, info, source);
       }},
      // Measured: slide error 5e-7, creep 3e-8, clearance -0.0027 (0.001 of penetration and both skins).
      {"bullet", "se3", "Bullet 3.24 (Debian's single-precision build): convex solids", {1e-4, 1e-6, 0.003},
       [](const Scene& scene, const EngineOptions& o) {
         BulletDef def = bullet_def_for(scene);
         def.analytic_free_space = o.analytic_free_space;
         return make_bullet_engine(scene, def);
       },
       [](const Scene& scene, const EngineInfo& info, const std::string& source) {
         return make_bullet_engine(scene, info, source);
       }},
      // Measured: slide error 0.022, creep 2.3e-4, clearance -0.0055 (soft contacts sink in; no skins).
      {"mujoco", "se3", "MuJoCo 2.2.2: soft convex contacts, elliptic cones", {0.025, 5e-4, 0.006},
       [](const Scene& scene, const EngineOptions& o) {
         MujocoDef def = mujoco_def_for(scene);
         def.analytic_free_space = o.analytic_free_space;
         return make_mujoco_engine(scene, def);
       },
       [](const Scene& scene, const EngineInfo& info, const std::string& source) {
         return make_mujoco_engine(scene, info, source);
       }},
      // Measured: slide error 1.6e-7, creep 4.6e-6, clearance -6.5e-4 (no skins; a first contact's sinking in).
      {"dart", "se3", "DART 6.12: axis-aligned boxes only, rigid contacts, boxed LCP", {1e-4, 5e-5, 0.002},
       [](const Scene& scene, const EngineOptions& o) {
         DartDef def = dart_def_for(scene);
         def.analytic_free_space = o.analytic_free_space;
         return make_dart_engine(scene, def);
       },
       [](const Scene& scene, const EngineInfo& info, const std::string& source) {
         return make_dart_engine(scene, info, source);
       }},
  };
  return engines;
}

const EngineEntry* find_engine(const std::string& name) {
  for (const EngineEntry& e : engine_registry())
    if (name == e.name) return &e;
  return nullptr;
}

std::vector<const EngineEntry*> engines_for(const StateSpace& space) {
  std::vector<const EngineEntry*> out;
  for (const EngineEntry& e : engine_registry())
    if (space.name() == e.space) out.push_back(&e);
  return out;
}

std::string engine_names(const StateSpace& space) {
  std::string out;
  for (const EngineEntry* e : engines_for(space)) out += (out.empty() ? "" : ", ") + std::string(e->name);
  return out;
}

namespace {
// `name` as an engine for the scene's space, or InputError(source, line, ...).
const EngineEntry& engine_for(const Scene& scene, const std::string& name, const std::string& source, int line,
                              const std::string& what) {
  const EngineEntry* e = find_engine(name);
  const std::string known = engine_names(*scene.space);
  if (!e) throw InputError(source, line, what + " '" + name + "' is no engine of cmdp's (for this scene: " + known + ")");
  if (scene.space->name() != e->space)
    throw InputError(source, line, what + " '" + name + "' simulates " + e->space + " scenes; " + scene.name + " is " +
                                       scene.space->name() + " (" + known + ")");
  return *e;
}

// Each engine `name` names ("A+B": several, mixed), or InputError as engine_for.
std::vector<const EngineEntry*> engines_named(const Scene& scene, const std::string& name, const std::string& source,
                                              int line, const std::string& what) {
  std::vector<const EngineEntry*> out;
  for (const std::string& part : mixed_engine_parts(name)) {
    const EngineEntry* e = &engine_for(scene, part, source, line, what);
    for (const EngineEntry* seen : out)
      if (seen == e) throw InputError(source, line, what + " '" + name + "' names " + part + " twice");
    out.push_back(e);
  }
  return out;
}

std::unique_ptr<Engine> made(const Scene& scene, const std::vector<const EngineEntry*>& entries,
                             const EngineOptions& options) {
  if (entries.size() == 1) return entries.front()->make(scene, options);
  std::vector<std::unique_ptr<Engine>> engines;
  for (const EngineEntry* e : entries) engines.push_back(e->make(scene, options));
  return make_mixed_engine(std::move(engines));
}
}  // namespace

std::vector<const EngineEntry*> resolve_engines(const Scene& scene, const EngineOptions& options) {
  if (!options.name.empty()) return engines_named(scene, options.name, options.source, 0, "engine");
  if (!scene.engine.empty()) return engines_named(scene, scene.engine, scene.source, scene.engine_line, "'engine'");
  const std::string fallback = scene.space->default_engine();
  if (fallback.empty())
    throw InputError(scene.source, 0, "the " + scene.space->name() + " space has no default engine: name one (engine:)");
  return {&engine_for(scene, fallback, scene.source, 0, "the space's default engine")};
}

std::unique_ptr<Engine> make_engine(const Scene& scene, const EngineOptions& options) {
  return made(scene, resolve_engines(scene, options), options);
}

std::unique_ptr<Engine> make_engine(const Scene& scene, const EngineInfo& info, const std::string& source) {
  const std::vector<const EngineEntry*> entries = engines_named(scene, info.name, source, 0, "the plan's engine");
  if (entries.size() == 1) return entries.front()->from_info(scene, info, source);
  // A mixed engine's parameters are its engines', each prefixed by its engine's name.
  std::vector<EngineInfo> parts;
  for (const EngineEntry* e : entries) parts.push_back({e->name, {}});
  for (const auto& [key, value] : info.parameters) {
    const std::size_t dot = key.find('.');
    const std::string prefix = key.substr(0, dot);  // named: C++17 lambdas cannot capture a structured binding
    auto part = std::find_if(parts.begin(), parts.end(), [&](const EngineInfo& p) { return prefix == p.name; });
    if (dot == std::string::npos || part == parts.end())
      throw InputError(source, 0, "engine parameter '" + key + "' belongs to none of " + info.name + "'s engines");
    part->parameters.emplace_back(key.substr(dot + 1), value);
  }
  std::vector<std::unique_ptr<Engine>> engines;
  for (std::size_t i = 0; i < entries.size(); ++i) engines.push_back(entries[i]->from_info(scene, parts[i], source));
  return make_mixed_engine(std::move(engines));
}

}  // namespace cmdp
