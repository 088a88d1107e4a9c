#pragma once
// The paper's "simple feedback-guided waypoint policy" / "default controller": the feedback law
// towards a pre-insertion waypoint above the goal, then towards the goal; when the descent stalls
// (jammed on an edge), it backs up to the waypoint and tries again.
#include "cmdp/policy/controller.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/sim/box2d_simulator.hpp"

namespace cmdp {

struct WaypointPlan {
  Pose waypoint;             // the goal pose raised along +y until the body is clear of obstacles
  Pose goal;                 // centre of the target goal region
  double arrive = 0.05;      // metric distance at which the waypoint counts as reached
  int stall_steps = 6;       // descent steps without progress before a retry
  double progress = 0.02;    // distance to the goal the descent must gain within stall_steps
};

// Goal region `goal_index` (or, when -1, the one whose centre is nearest the start region's
// centre) and its waypoint: raised from the goal centre in steps of 0.01 until clearance >= margin.
WaypointPlan make_waypoint_plan(const Scene& scene, const Box2DSimulator& sim, int goal_index = -1,
                                double margin = 0.1);

class WaypointController final : public Controller {
 public:
  explicit WaypointController(const WaypointPlan& plan) : plan_(plan) {}
  void reset() override;
  Twist act(const Pose& pose) override;

 private:
  WaypointPlan plan_;
  bool descending_ = false;
  int since_progress_ = 0;
  double best_ = 0.0;
};

}  // namespace cmdp
