#include "cmdp/runtime.hpp"

#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/planner.hpp"

namespace cmdp {

PlanRuntime::PlanRuntime(const std::string& plan_file)
    : artifact_(read_complete_plan(plan_file)),
      engine_(make_engine(artifact_.scene, artifact_.engine, plan_file)),
      controller_(make_executor(artifact_.scene, *engine_, *artifact_.plan)),
      supervisor_(artifact_.scene, *controller_, artifact_.scene.step_budget) {}

void PlanRuntime::reset() { supervisor_.reset(); }

Decision PlanRuntime::decide(const Pose& pose) {
  check_pose(artifact_.scene, pose, "runtime", 0, "the measured pose");
  return supervisor_.decide(pose);
}

void PlanRuntime::set_step_budget(int steps) { supervisor_.set_step_budget(steps); }

Twist PlanRuntime::act(const Pose& pose) {
  check_pose(artifact_.scene, pose, "runtime", 0, "the measured pose");
  return controller_->act(pose);
}

}  // namespace cmdp
