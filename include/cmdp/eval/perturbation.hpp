#pragma once
// A changed world to evaluate a plan in (issue 19): the controller keeps believing the scene it was
// planned in, the trials run in this one. The fixture (obstacles and goal regions together) shifted
// or turned, as a camera that locates it might be off; the friction, the body's size, the noise or
// the engine's substeps other than planned.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cmdp/geometry.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

struct Perturbation {
  std::optional<double> friction;             // Coulomb coefficient
  Vec2 shift;                                 // fixture translation (x, y)
  double rotate = 0.0;                        // fixture rotation (radians) about the first goal's centre
  double body_scale = 1.0;                    // body-frame vertices times this (about the grasp pivot)
  std::optional<std::vector<double>> sigma;   // noise per twist component
  std::optional<std::string> noise;           // noise model (NoiseSpec::model)
  std::optional<int> nu;                      // student_t's degrees of freedom
  std::optional<std::vector<double>> contact_sigma;  // contact_gaussian's sigma in contact
  std::optional<std::vector<double>> bias;           // biased_gaussian's per-trial offset sigma
  std::optional<int> substeps;                // engine substeps per step
  // Not the world but the trial's length: a slower world may need more steps than the task gives
  // (whether its failures are timeouts or traps).
  std::optional<int> step_budget;

  bool empty() const;
  // What is changed, as (key, value text) in the order above; the keys parse_perturbation reads.
  std::vector<std::pair<std::string, std::string>> items() const;
};

// From KEY=VALUE items ("friction=2.5", "shift=0.05,0", "rotate=0.02", "body_scale=1.02",
// "sigma=0.3" or "sigma=0.2,0.2,0.1", "noise=student_t", "nu=3", "contact_sigma=0.3", "bias=0.05",
// "substeps=10", "step_budget=100"); InputError naming `source` for an unknown key, a value that is not a number or
// out of range, or a key given twice.
Perturbation parse_perturbation(const std::vector<std::string>& items, const std::string& source = "--perturb");

// A robust plan's spread of worlds (engine/world.hpp) from KEY=LO,HI items ("shift_x=-0.05,0.05",
// "friction=0.1,2.5", "sigma=0.167,0.5"; keys: world_spread_keys()); InputError naming `source`
// for an unknown or repeated key, anything but two numbers, or a range world_range_problem refuses.
WorldSpread parse_world_spread(const std::vector<std::string>& items, const std::string& source = "--robust");

// Where the fixture may be (engine/world.hpp's Localization) from KEY=LO,HI items over shift_x,
// shift_y, rotate and an optional "step=S"; InputError naming `source` as parse_world_spread, and for
// a step that is not a number from 1e-9 to 1000 or no range at all.
Localization parse_localization(const std::vector<std::string>& items, const std::string& source = "--localize");

// `nominal` changed by `p`. The goal regions move with the fixture: under a rotation each box's
// centre turns about the pivot and its theta range turns with it, its extents kept (exact for the
// centre; for a box not symmetric under the turn, an approximation of the turned box).
// InputError if a changed shape is no longer a polygon Box2D can use.
Scene perturbed(const Scene& nominal, const Perturbation& p);

}  // namespace cmdp
