// The waypoint controller's parameters, grid-searched (tune on a seed other than the one you report).
#include <cstdio>

#include "cmdp/baselines/waypoint.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/scene.hpp"
#include "experiments.hpp"

namespace cmdp_app {

int run_tune_waypoint(const TuneArgs& a) {
  const cmdp::Scene scene = cmdp::load_scene(a.scene);
  cmdp::EvalOptions eo;
  eo.trials = a.trials;
  eo.seed = a.seed;
  eo.threads = cmdp::resolve_threads(a.threads);
  eo.late_steps = 0;  // the grid ranks success only
  const auto grid = cmdp::tune_waypoint(scene, *cmdp::make_engine(scene), eo, {0.0, 0.03, 0.06, 0.1, 0.2},
                                        {0.03, 0.05, 0.1, 0.2}, {0, 2, 3, 6});
  // "out": how far the waypoint lies from the goal centre along the approach direction.
  std::printf("%-8s %-8s %-7s %-6s %9s %10s\n", "margin", "out", "arrive", "retry", "success%", "mean_steps");
  for (const auto& c : grid)
    std::printf("%-8.2f %-8.2f %-7.2f %-6d %9.1f %10.2f\n", c.margin,
                scene.space->command_distance(c.plan.goal, c.plan.waypoint), c.plan.arrive, c.plan.retry_after,
                100 * c.evaluation.success_rate, c.evaluation.mean_steps);
  return 0;
}

}  // namespace cmdp_app
