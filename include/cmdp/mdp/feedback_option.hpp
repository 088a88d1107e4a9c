#pragma once
// Feedback options (paper III-B, III-C, FBSIM of Alg. 3): the feedback law u = (x_g - x)/|x_g - x|
// flown with noise from a start towards a target state until the pose comes close to a state of
// the cloud away from where it started, or to the target. Used to build option transitions and,
// at run time, by the composite executor.
#include <cstdint>
#include <vector>

#include "cmdp/nn/kdtree.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/engine/simulator.hpp"

namespace cmdp {

struct FlightRule {
  double close_radius = 0.06;   // "too close to any state": ends the flight
  double contact_depth = 0.13;  // clearance at which contact is likely (the cloud's depth)
  int max_steps = 60;
};

// Whether a flight from `origin` towards `target` is over at `pose`: it reached the target, or,
// away from where it took off, it came close to a state or into the contact-likely band (the
// paper's criterion, eq. 5, for which the distance to the nearest state is its proxy).
// `nearest`/`nearest_distance` describe the state closest to pose, `clearance` is pose's.
bool flight_over(const Pose& pose, const Pose& origin, const Pose& target, const Pose& nearest, double nearest_distance,
                 double clearance, const FlightRule& rule, const StateSpace& space);

struct Flight {
  std::uint32_t state = 0;  // nearest state where the flight ended
  int steps = 0;
  Pose pose;                // where it ended
};

Flight fly_feedback(const Scene& scene, const NoiseModel& noise, Simulator& sim, const KdTree& tree,
                    const std::vector<Pose>& states, const Pose& start, const Pose& target, const FlightRule& rule,
                    CounterRng& rng, std::vector<Pose>* path = nullptr,  // path: start and every pose flown
                    double noise_scale = 1.0);                           // a robust flight's world's

}  // namespace cmdp
