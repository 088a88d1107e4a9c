#pragma once
// The paper's "simple feedback-guided waypoint policy" / "default controller": the feedback law
// towards a pre-insertion waypoint above the goal, then towards the goal. Optionally (not in the
// paper) it backs up to the waypoint and tries again when the descent stalls, jammed on an edge.
#include "cmdp/policy/controller.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/engine/simulator.hpp"

namespace cmdp {

struct WaypointPlan {
  Pose waypoint;             // the goal pose moved out along `approach` until the body is clear
  Pose goal;                 // centre of the target goal region
  Twist approach;            // unit translation from the goal to the waypoint (zero: goal already clear)
  double arrive = 0.03;      // command distance at which the waypoint counts as reached
  int retry_after = 0;       // descent steps without progress before a retry; 0: never retry
  double progress = 0.02;    // distance to the goal the descent must gain within retry_after steps
  SpacePtr space;            // the scene's state space (its feedback law and command distance)
};

// Goal region `goal_index` (or, when -1, the one whose centre is nearest the start region's
// centre) and its waypoint: the goal centre moved out of the goal along the shortest free straight
// line (the space's translations, in steps of 0.01) until clearance >= margin; for the paper's
// tasks that is straight up. Throws InputError when no straight line gets out.
// The defaults are the best of the grid `cmdp tune-waypoint` searches on peg_in_hole.
WaypointPlan make_waypoint_plan(const Scene& scene, const GeometryChecker& sim, int goal_index = -1,
                                double margin = 0.03);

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

#include <vector>

#include "cmdp/eval/evaluate.hpp"

namespace cmdp {

struct WaypointCandidate {
  WaypointPlan plan;
  double margin = 0.0;
  Evaluation evaluation;
};

// Evaluates the waypoint controller over a grid of margins (waypoint heights), arrival tolerances
// and retry settings; best success rate first (ties: fewer mean steps). Tune on a seed other than
// the one you report.
std::vector<WaypointCandidate> tune_waypoint(const Scene& scene, const Engine& engine, const EvalOptions& eval,
                                             const std::vector<double>& margins, const std::vector<double>& arrivals,
                                             const std::vector<int>& retries);

}  // namespace cmdp
