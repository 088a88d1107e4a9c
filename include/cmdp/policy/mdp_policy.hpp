#pragma once
// Executes a solved MDP: at each step, the policy action of the nearest state (paper II-G).
#include "cmdp/mdp/mdp.hpp"
#include "cmdp/mdp/value_iteration.hpp"
#include "cmdp/nn/kdtree.hpp"
#include "cmdp/policy/controller.hpp"

namespace cmdp {

class MdpPolicy final : public Controller {
 public:
  MdpPolicy(const Mdp& mdp, const Solution& solution, const KdTree& tree)
      : mdp_(mdp), solution_(solution), tree_(tree) {}
  Twist act(const Pose& pose) override;

 private:
  const Mdp& mdp_;
  const Solution& solution_;
  const KdTree& tree_;
};

}  // namespace cmdp
