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

// Fault: a safety limit or a bad measurement (policy/robot_loop.hpp), until reset().
enum class DecisionStatus { Acting, Reached, Outside, Stuck, BudgetSpent, Stopped, Fault };
// acting, reached, outside, stuck, budget_spent, stopped, fault
const char* to_string(DecisionStatus status);

struct Decision {
  Twist command;  // zero unless acting
  DecisionStatus status = DecisionStatus::Acting;
  std::string reason;  // why not acting ("" when acting)
  int step = 0;        // the plan step the command belongs to (1, 2, ...; 0 before the first)
};

class Supervisor {
 public:
  // step_budget: decisions that act before the budget is spent (0: no budget); the scene's
  // task.step_budget is what the plan's evaluation measured. A negative budget is an InputError.
  Supervisor(const Scene& scene, Controller& controller, int step_budget);

  // One plan step per call: the executor's command for `pose`, or why not.
  Decision decide(const Pose& pose);
  // The decision for `pose` measured at time t (planner time, not decreasing; InputError if it
  // does or is not finite), whatever the loop's rate: a new plan step begins when dt has passed
  // since the last began (the first call begins one), and until then the step's command is held.
  // Stopped, reached and outside are checked at every measurement, stuck and the budget at each
  // step, so the plan's steps, flights and stuck test keep their dt.
  Decision decide_at(const Pose& pose, double t);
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
  // Stopped, reached or outside: d's status and reason set, true.
  bool halted(const Pose& pose, Decision& d) const;
  Decision step(const Pose& pose);
  const Scene* scene_;
  Controller* controller_;
  int budget_ = 0;
  int steps_ = 0;
  bool stopped_ = false;
  std::deque<Pose> recent_;  // the poses of the last acting decisions, at most kStuckWindow + 1
  bool timed_ = false;        // decide_at has begun a step
  double step_began_ = 0.0;   // when (planner time)
  Decision held_;             // that step's decision
};

}  // namespace cmdp
