// The paper's Fig. 5 data: the composite MDP over samples x depth, and the full MDP over samples.
#include <cmath>
#include <cstdio>

#include "cmdp/scene.hpp"
#include "cmdp/viz/plots.hpp"
#include "experiments.hpp"
#include "output.hpp"

namespace cmdp_app {

int run_sweep(const SweepArgs& a) {
  using cmdp::Method;
  const cmdp::Scene scene = cmdp::load_scene(a.base.run.scene);
  const auto samples = parse_list<std::size_t>(a.samples, "--samples");
  const auto depths = parse_list<double>(a.depths, "--depths");
  if (!a.plots.empty()) make_plot_dir(a.plots);
  std::vector<cmdp::SweepPoint> points;
  std::string csv = "method,samples,depth,success_rate,mean_steps,plan_s,num_states,feedback_searches\n";
  const std::string path = a.out.empty() ? "sweep_" + scene.name + ".csv" : a.out;
  auto add = [&](Method method, std::size_t n, double depth) {
    RunArgs r = a.base.for_method(method, scene);
    r.plan.samples = n;
    r.plan.composite.depth = depth;
    const bool composite = method == Method::Composite;
    std::fprintf(stderr, "sweep: %s, %zu samples%s ...\n", cmdp::to_string(method), n,
                 composite ? (", depth " + csv_number(depth)).c_str() : "");
    const RunReport rep = run_method(scene, r);
    const cmdp::Evaluation& e = rep.evaluation->result;
    csv += std::string(cmdp::to_string(method)) + "," + std::to_string(n) + "," + (composite ? csv_number(depth) : "") +
           "," + csv_number(e.success_rate) + "," + csv_number(e.mean_steps) + "," + csv_number(rep.plan_s()) + "," +
           std::to_string(rep.states()) + "," + std::to_string(e.searches) + "\n";
    write_text(path, csv);  // after every run: an interrupted sweep keeps what it measured
    cmdp::SweepPoint p;
    p.method = method;
    p.depth = depth;
    p.samples = static_cast<double>(n);
    p.success_rate = e.success_rate;
    p.mean_steps = e.mean_steps;
    points.push_back(p);
    if (!a.plots.empty()) {
      cmdp::PlotOptions po;
      po.width = 900;
      po.height = 650;
      po.title = scene.name + ": solution length against samples (the paper's Fig. 5)";
      cmdp::plot_sweep(a.plots + "/sweep_" + scene.name + ".png", points, po);
    }
  };
  for (std::size_t n : samples) {
    for (double d : depths) add(Method::Composite, n, d);
    if (!a.no_full) add(Method::Full, n, 0.0);
  }
  std::printf("%s", csv.c_str());
  std::fprintf(stderr, "wrote %s\n", path.c_str());
  return 0;
}

}  // namespace cmdp_app
