// Composite cost scales with the contact surface, the full MDP's with the volume: the workspace is
// made F times taller (F times the free space above the obstacles; start and goal unchanged), the
// full MDP gets F times the samples to keep its density, the composite MDP the same sample count.
#include <cmath>
#include <cstdio>

#include "cmdp/scene.hpp"
#include "experiments.hpp"
#include "output.hpp"

namespace cmdp_app {

int run_scaling(const ScalingArgs& a) {
  using cmdp::Method;
  const cmdp::Scene base = cmdp::load_scene(a.base.run.scene);
  const auto factors = parse_list<double>(a.factors, "--factors");
  std::string csv = "factor,method,samples,num_states,plan_s,mdp_bytes,success_rate,mean_steps\n";
  std::printf("| free space | method | samples | states | plan (s) | MDP memory (MB) | success %% | mean steps |\n"
              "|---|---|---|---|---|---|---|---|\n");
  const std::string path = a.out.empty() ? "scaling_" + base.name + ".csv" : a.out;
  for (double f : factors) {
    cmdp::Scene scene = base;
    const cmdp::Interval& height = base.workspace.axis[cmdp::se2::kY];  // the SE2 scenes' free space is above
    scene.workspace.axis[cmdp::se2::kY].hi = height.lo + f * height.width();
    for (Method method : {Method::Full, Method::Composite}) {
      RunArgs r = a.base.for_method(method, scene);
      r.plan.samples =
          method == Method::Full ? static_cast<std::size_t>(std::llround(f * a.full_samples)) : a.composite_samples;
      std::fprintf(stderr, "scaling: x%g, %s ...\n", f, cmdp::to_string(method));
      const RunReport rep = run_method(scene, r);
      const cmdp::Evaluation& e = rep.evaluation->result;
      const std::size_t bytes = rep.plan->mdp_bytes;
      std::printf("| x%g | %s | %zu | %zu | %.1f | %.1f | %.1f | %.2f |\n", f, cmdp::to_string(method), r.plan.samples,
                  rep.states(), rep.plan_s(), bytes / 1e6, 100 * e.success_rate, e.mean_steps);
      std::fflush(stdout);
      csv += csv_number(f) + "," + cmdp::to_string(method) + "," + std::to_string(r.plan.samples) + "," +
             std::to_string(rep.states()) + "," + csv_number(rep.plan_s()) + "," + std::to_string(bytes) + "," +
             csv_number(e.success_rate) + "," + csv_number(e.mean_steps) + "\n";
      write_text(path, csv);
    }
  }
  std::fprintf(stderr, "wrote %s\n", path.c_str());
  return 0;
}

}  // namespace cmdp_app
