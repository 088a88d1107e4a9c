#pragma once
// A plan's executor in a robot's loop: every measured pose gets a decision -- the command and
// whether to go on -- not just a twist. The command is zero whenever the loop should not move:
// the pose is in a goal region (reached), outside the plan's workspace (the plan has no states
// there), the body has not moved over the last decisions (stuck: the plan's commands no longer
// move it, e.g. wedged), the step budget is spent, or stop() was called (until reset()).
#include <deque>
#include <string>

#include "cmdp/policy/controller.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

enum class DecisionStatus { Acting, Reached, Outside, Stuck, BudgetSpent, Stopped };
// acting, reached, outside, stuck, budget_spent, stopped
const char* to_string(DecisionStatus status);

struct Decision {
  Twist command;  // zero unless acting
  DecisionStatus status = DecisionStatus::Acting;
  std::string reason;  // why not acting ("" when acting)
};

class Supervisor {
 public:
  // step_budget: decisions that act before the budget is spent (0: no budget); the scene's
  // task.step_budget is what the plan's evaluation measured. A negative budget is an InputError.
  Supervisor(const Scene& scene, Controller& controller, int step_budget);

  Decision decide(const Pose& pose);
  // Stuck: the last kStuckWindow acting decisions moved the body less than kStuckShare of what one
  // unit command moves it in a step (dt in the space's metric): a tenth of a step in ten.
  static constexpr int kStuckWindow = 10;
  static constexpr double kStuckShare = 0.1;
  void stop() { stopped_ = true; }
  void set_step_budget(int steps);  // from now on (the decisions already made count)
  void reset();  // a new execution: the executor's too
  int steps() const { return steps_; }
  int step_budget() const { return budget_; }

 private:
  bool stuck(const Pose& pose) const;
  const Scene* scene_;
  Controller* controller_;
  int budget_ = 0;
  int steps_ = 0;
  bool stopped_ = false;
  std::deque<Pose> recent_;  // the poses of the last acting decisions, at most kStuckWindow + 1
};

}  // namespace cmdp
