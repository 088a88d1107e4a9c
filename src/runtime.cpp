#include "cmdp/runtime.hpp"

#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/planner.hpp"

namespace cmdp {

namespace {

PlanArtifact complete_plan(const std::string& plan_file) {
  PlanArtifact a = read_plan_file(plan_file);
  if (!a.complete)
    throw InputError(plan_file, 0, "this plan is unfinished: run 'cmdp plan --resume " + plan_file + "' first");
  return a;
}

}  // namespace

PlanRuntime::PlanRuntime(const std::string& plan_file)
    : artifact_(complete_plan(plan_file)),
      engine_(make_engine(artifact_.scene, artifact_.engine, plan_file)),
      controller_(make_executor(artifact_.scene, *engine_, *artifact_.plan)),
      supervisor_(artifact_.scene, *controller_, artifact_.scene.step_budget) {}

void PlanRuntime::reset() { supervisor_.reset(); }

Decision PlanRuntime::decide(const Pose& pose) {
  check_pose(artifact_.scene, pose, "runtime", 0, "the measured pose");
  return supervisor_.decide(pose);
}

void PlanRuntime::set_step_budget(int steps) {
  if (steps < 0) throw InputError("runtime", 0, "the step budget must not be negative, got " + std::to_string(steps));
  supervisor_ = Supervisor(artifact_.scene, *controller_, steps);
}

Twist PlanRuntime::act(const Pose& pose) {
  check_pose(artifact_.scene, pose, "runtime", 0, "the measured pose");
  return controller_->act(pose);
}

}  // namespace cmdp
