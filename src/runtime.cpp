#include "cmdp/runtime.hpp"

#include "cmdp/engines/engines.hpp"
#include "cmdp/planner.hpp"

namespace cmdp {

PlanRuntime::PlanRuntime(const std::string& plan_file)
    : artifact_(read_complete_plan(plan_file)),
      engine_(make_engine(artifact_.scene, artifact_.engine, plan_file)),
      controller_(make_executor(artifact_.scene, *engine_, *artifact_.plan)),
      loop_(artifact_.scene, *controller_, artifact_.scene.step_budget) {}

}  // namespace cmdp
