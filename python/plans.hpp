#pragma once
// cmdp.Plan, cmdp.plan(), cmdp.resume() and cmdp.Controller: plans in Python, over the library's verbs
// (cmdp/api).
#include <memory>
#include <string>

#include "cmdp/policy/robot_loop.hpp"
#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/policy/controller.hpp"
#include "convert.hpp"

namespace cmdp_py {

struct PyPlan {
  cmdp::PlanArtifact art;
  std::unique_ptr<cmdp::Engine> engine;  // the engine that built it (executors' free-space tests)
  std::string file;                      // where it was read from or last written to ("" in memory)

  const cmdp::Plan& plan() const { return *art.plan; }
  const cmdp::Mdp& mdp() const { return art.plan->mdp; }
  void make_engine() { engine = cmdp::make_engine(art.scene, art.engine, file.empty() ? "plan" : file); }
  // What cmdp plan warns of (cmdp/mdp/goal_reach.hpp): empty when the plan has a way into the goal.
  std::vector<std::string> warnings() const;
};

struct PyController {
  std::shared_ptr<PyPlan> plan;
  std::unique_ptr<cmdp::Controller> controller;
  std::unique_ptr<cmdp::RobotLoop> loop;  // over `controller`: the robot's frames, units and limits
};

// cmdp.Plan, cmdp.plan, cmdp.resume, cmdp.Controller; cmdp.PlanWarning.
void bind_plans(py::module_& m);

}  // namespace cmdp_py
