#include "cmdp/runtime.hpp"

#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/planner.hpp"

namespace cmdp {

PlanRuntime::PlanRuntime(const std::string& plan_file) : artifact_(read_plan_file(plan_file)) {
  if (!artifact_.complete)
    throw InputError(plan_file, 0, "this plan is unfinished: run 'cmdp plan --resume " + plan_file + "' first");
  engine_ = make_engine(artifact_.scene, artifact_.engine, plan_file);
  controller_ = make_executor(artifact_.scene, *engine_, *artifact_.plan);
}

void PlanRuntime::reset() { controller_->reset(); }

Twist PlanRuntime::act(const Pose& pose) {
  check_pose(artifact_.scene, pose, "runtime", 0, "the measured pose");
  return controller_->act(pose);
}

}  // namespace cmdp
