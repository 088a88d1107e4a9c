#include "cmdp/mdp/feedback_option.hpp"


namespace cmdp {

bool flight_over(const Pose& pose, const Pose& origin, const Pose& target, const Pose& nearest, double nearest_distance,
                 double clearance, const FlightRule& rule, const StateSpace& space) {
  if (space.distance(pose, target) <= rule.close_radius) return true;
  if (space.distance(pose, origin) <= rule.close_radius) return false;  // still taking off
  return (nearest_distance <= rule.close_radius && space.distance(nearest, origin) > rule.close_radius) ||
         clearance <= rule.contact_depth;
}

Flight fly_feedback(const Scene& scene, const NoiseModel& noise, Simulator& sim, const KdTree& tree,
                    const std::vector<Pose>& states, const Pose& start, const Pose& target, const FlightRule& rule,
                    CounterRng& rng, std::vector<Pose>* path, double noise_scale) {
  Pose pose = start;
  Flight f;
  if (path) path->assign(1, start);
  const EpisodeNoise flight_noise(noise, rng, noise_scale);  // a biased model's bias for the whole flight
  for (f.steps = 1; f.steps <= rule.max_steps; ++f.steps) {
    const Twist u = scene.space->feedback(pose, target);
    pose = sim.propagate(pose, u, flight_noise.sample(pose, u, rng), scene.physics.dt);
    if (path) path->push_back(pose);
    double d = 0.0;
    f.state = tree.nearest(pose, &d);
    if (scene.goal_index(pose) >= 0 ||
        flight_over(pose, start, target, states[f.state], d, sim.clearance(pose), rule, *scene.space)) {
      f.pose = pose;
      return f;
    }
  }
  f.steps = rule.max_steps;
  f.pose = pose;
  return f;
}

}  // namespace cmdp
