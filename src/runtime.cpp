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

// The scene's units in and out: the executor works in planner units (cmdp/scene.hpp SceneUnits).
Pose PlanRuntime::planner_pose(const Pose& measured) const {
  const Pose p = pose_to_planner(artifact_.scene, measured);
  check_pose(artifact_.scene, p, "runtime", 0, "the measured pose");
  return p;
}

Decision PlanRuntime::decide(const Pose& pose) {
  Decision d = supervisor_.decide(planner_pose(pose));
  d.command = twist_to_scene(artifact_.scene, d.command);
  return d;
}

Decision PlanRuntime::decide(const Pose& pose, double seconds) {
  Decision d = supervisor_.decide_at(planner_pose(pose), artifact_.scene.units.planner_time(seconds));
  d.command = twist_to_scene(artifact_.scene, d.command);
  return d;
}

void PlanRuntime::set_step_budget(int steps) { supervisor_.set_step_budget(steps); }

Twist PlanRuntime::act(const Pose& pose) { return twist_to_scene(artifact_.scene, controller_->act(planner_pose(pose))); }

}  // namespace cmdp
