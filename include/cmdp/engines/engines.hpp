#pragma once
// The engine registry: every physics engine cmdp has, by name, with the space it simulates -- the
// one place an engine is found by its name. A scene runs on the engine it names (`engine:`), or on
// its space's default (StateSpace::default_engine: Box2D for SE2, Bullet for SE3); `--engine NAME`
// on the command line and engine= in Python choose another registered for the same space. A new
// engine is an entry here (engines.cpp) and meets the engine-generic tests by being one.
#include <memory>
#include <string>
#include <vector>

#include "cmdp/engine/simulator.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

struct EngineOptions {
  std::string name;                 // a registry name; empty: the scene's engine, else its space's default
  std::string source = "--engine";  // where the name was given, for messages ("engine" in Python)
  bool analytic_free_space = true;  // false: every step in the engine (--engine-only)
};

// How closely an engine follows the contact model (quasi-static compliant motion, Coulomb friction),
// as measured by the engine-generic tests (tests/engines/engine_properties.cpp), which hold it to
// these: a body pressed on a floor at an angle phi from its normal, per unit command.
struct EngineFidelity {
  double slide_error;  // |tangential speed - (sin phi - mu cos phi)| outside the friction cone
  double creep;        // |tangential speed| inside it
  double penetration;  // how far below 0 the clearance goes while pressing
};

struct EngineEntry {
  const char* name;   // as scenes, flags and plan files say it ("box2d")
  const char* space;  // the space whose scenes it simulates (StateSpace::name)
  const char* what;   // one line for help texts
  EngineFidelity fidelity;
  // The engine for a scene of that space, with its definition struct's defaults but for `options`.
  std::unique_ptr<Engine> (*make)(const Scene& scene, const EngineOptions& options);
  // The same from what a plan file recorded (EngineInfo of this engine's name); InputError naming
  // `source` if a parameter is not the engine's.
  std::unique_ptr<Engine> (*from_info)(const Scene& scene, const EngineInfo& info, const std::string& source);
};

// Every engine, in order.
const std::vector<EngineEntry>& engine_registry();
// The entry of that name, or nullptr.
const EngineEntry* find_engine(const std::string& name);
// The engines for scenes of `space`, in the registry's order; their names as "a, b".
std::vector<const EngineEntry*> engines_for(const StateSpace& space);
std::string engine_names(const StateSpace& space);

// The engine a scene's plans run on: options.name, else the scene's `engine:`, else its space's
// default; a name "A+B" mixes the engines A and B (engines/mixed.hpp), and this gives each. InputError
// if a name is no engine for the scene's space or one is named twice (naming "--engine", or the
// scene's file and line).
std::vector<const EngineEntry*> resolve_engines(const Scene& scene, const EngineOptions& options = {});
std::unique_ptr<Engine> make_engine(const Scene& scene, const EngineOptions& options = {});
// The engine a plan file recorded (by its name; "A+B" with each engine's parameters prefixed "A.");
// InputError naming `source` if it is not one of cmdp's, or not one for the scene's space.
std::unique_ptr<Engine> make_engine(const Scene& scene, const EngineInfo& info, const std::string& source);

}  // namespace cmdp
