#pragma once
// Executes a composite MDP (paper III-E): from free space, search the best feedback target (the
// highest gamma^tau-discounted value among the states reachable from the pose, Alg. 2), fly the
// feedback law to it, then take the policy action of the nearest state; a policy option flies to
// its target the same way. Whenever noise drops the pose back into free space, search again.
#include <cstdint>

#include "cmdp/mdp/feedback_option.hpp"
#include "cmdp/mdp/mdp.hpp"
#include "cmdp/mdp/reachable.hpp"
#include "cmdp/mdp/value_iteration.hpp"
#include "cmdp/nn/kdtree.hpp"
#include "cmdp/policy/controller.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/sim/box2d_simulator.hpp"

namespace cmdp {

struct ExecutorOptions {
  FlightRule flight;          // when a flight ends; free space = clearance above flight.contact_depth
  ReachableOptions search;    // targets considered by a search
};

class CompositeExecutor final : public Controller {
 public:
  // The executor knows the scene's geometry (as a robot's controller would) to tell free space.
  CompositeExecutor(const Scene& scene, const Mdp& mdp, const Solution& solution, const KdTree& tree,
                    const ExecutorOptions& options)
      : scene_(scene), mdp_(mdp), solution_(solution), tree_(tree), options_(options), geometry_(scene) {}
  void reset() override;
  Twist act(const Pose& pose) override;
  std::uint64_t searches() const override { return searches_; }

  // The best feedback target from a free-space pose: argmax over reachable t of
  // gamma^(|pose - t| / dt) (R(t) + V(t)). Returns the state index.
  std::uint32_t search(const Pose& pose) const;

 private:
  void fly(std::uint32_t target, const Pose& origin);

  const Scene& scene_;
  const Mdp& mdp_;
  const Solution& solution_;
  const KdTree& tree_;
  ExecutorOptions options_;
  Box2DSimulator geometry_;  // clearance queries only
  bool flying_ = false;
  std::uint32_t target_ = 0;
  Pose origin_;
  int flight_steps_ = 0;
  std::uint64_t searches_ = 0;
};

}  // namespace cmdp
