#pragma once
// Plans whose outcomes come from more than one contact model (issue 33 item 4): an engine named
// "A+B" (say "bullet+mujoco") whose every step is simulated by one of its engines, chosen by a hash
// of the step's arguments, so each engine gives about an equal share of every action's Monte Carlo
// outcomes, of every flight's steps and of every rollout's. A plan built on it has seen each
// engine's contacts and must work under all of them. Geometry (validity, clearance, coercion: the
// states themselves) is the first engine's. Deterministic: a step depends on its arguments only.
#include <memory>
#include <string>
#include <vector>

#include "cmdp/engine/simulator.hpp"

namespace cmdp {

// "A+B" -> {"A", "B"}; a name without '+' -> {name}.
std::vector<std::string> mixed_engine_parts(const std::string& name);

// Of two or more engines of one space, in order (the first's geometry). What the plan file records is
// the name "A+B" and each engine's parameters prefixed by its name ("bullet.margin").
std::unique_ptr<Engine> make_mixed_engine(std::vector<std::unique_ptr<Engine>> engines);

// Which of `n` engines simulates the step (pose, command, noise, dt): a hash of their bits.
int mixed_engine_choice(const Pose& pose, const Twist& command, const Twist& noise, double dt, int n);

}  // namespace cmdp
