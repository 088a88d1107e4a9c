// The narrow-corridor choice (paper V-B): from the neutral start, which way does the composite
// policy enter, and what does each way cost when the policy may use only that goal region? With the
// scene's noise and without noise, and against the noise-free ground truth (a beam search).
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cmdp/engine/sim_pool.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/noise_free_search.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/scene.hpp"
#include "experiments.hpp"
#include "output.hpp"

namespace cmdp_app {
namespace {

struct BestPaths {
  std::string goal;
  std::vector<int> steps;  // per start, -1 where none was found
  int found = 0;
  double mean_steps = NAN;
};

// The beam-search shortest primitive path (eval/noise_free_search.hpp) from the first `starts`
// evaluation start poses into goal g alone.
BestPaths noise_free_reference(const cmdp::Scene& scene, const CorridorArgs& a, const RunArgs& r, std::size_t g) {
  cmdp::Scene only = scene;
  only.goals = {scene.goals[g]};
  const int threads = cmdp::resolve_threads(r.settings.threads);
  cmdp::EngineOptions def;
  def.analytic_free_space = !r.engine_only;
  const auto engine = cmdp::make_engine(only, def);
  cmdp::SimPool sims(*engine, threads);
  const auto actions = only.space->actions(r.plan.action_resolution);
  cmdp::BeamSearchOptions bo;
  bo.beam = a.beam;
  BestPaths out;
  out.goal = scene.goals[g].name;
  out.steps.assign(static_cast<std::size_t>(a.reference_starts), -1);
  cmdp::parallel_for(out.steps.size(), threads, [&](std::size_t t, int worker) {
    const cmdp::Pose start = cmdp::start_pose(only, sims[worker], r.plan.seed, t);
    out.steps[t] = cmdp::noise_free_shortest_path(only, sims[worker], start, actions, bo).steps;
  }, 1);
  double sum = 0.0;
  for (int s : out.steps)
    if (s >= 0) sum += s, ++out.found;
  if (out.found) out.mean_steps = sum / out.found;
  return out;
}

}  // namespace

int run_corridor(const CorridorArgs& a) {
  const cmdp::Scene scene = cmdp::load_scene(a.base.run.scene);
  if (scene.goals.size() < 2) throw cmdp::InputError(scene.source, 0, "the corridor study needs two goal regions");
  const RunArgs run = a.base.for_method(cmdp::Method::Composite, scene);
  json out;
  out["scene"] = scene.name;
  std::printf("| sigma | policy | success %% | angled first %% | mean steps |\n|---|---|---|---|---|\n");
  const std::vector<double> sigmas = {a.sigma >= 0 ? a.sigma : scene.noise.sigma[0], 0.0};
  for (double sigma : sigmas) {
    cmdp::Scene s = scene;
    s.noise.sigma.assign(s.noise.sigma.size(), sigma);
    json runs = json::object();
    auto report = [&](const std::string& label, const cmdp::Scene& variant) {
      std::fprintf(stderr, "corridor: sigma %g, %s ...\n", sigma, label.c_str());
      const RunReport rep = run_method(variant, run);
      const cmdp::Evaluation& e = rep.evaluation->result;
      int angled = 0;
      for (std::size_t g = 0; g < variant.goals.size(); ++g)
        if (variant.goals[g].name == "angled_first") angled = e.goal_counts[g];
      const double angled_share = e.successes ? double(angled) / e.successes : 0.0;
      std::printf("| %g | %s | %.1f | %.1f | %.2f |\n", sigma, label.c_str(), 100 * e.success_rate, 100 * angled_share,
                  e.mean_steps);
      std::fflush(stdout);
      json row = to_json(rep)["evaluation"];
      row["angled_first_share"] = angled_share;
      row["plan_s"] = rep.plan_s();
      runs[label] = row;
    };
    report("both goals", s);
    for (const auto& g : scene.goals) {
      cmdp::Scene only = s;
      only.goals = {g};
      report("only " + g.name, only);
    }
    out[sigma == 0.0 ? "noise_free" : "noisy"] = {{"sigma", sigma}, {"runs", runs}};
  }
  if (a.reference_starts > 0) {
    // What the best noise-free primitive path costs each way, from the first trials' starts.
    RunArgs r = run;
    prepare(r);
    json refs = json::array();
    for (std::size_t g = 0; g < scene.goals.size(); ++g) {
      std::fprintf(stderr, "corridor: noise-free beam search into %s from %d starts ...\n", scene.goals[g].name.c_str(),
                   a.reference_starts);
      const BestPaths ref = noise_free_reference(scene, a, r, g);
      std::printf("| 0 | best path, only %s (beam search, first %d starts) | %.1f | | %.2f |\n",
                  scene.goals[g].name.c_str(), a.reference_starts, 100.0 * ref.found / a.reference_starts,
                  ref.mean_steps);
      std::fflush(stdout);
      refs.push_back({{"goal", ref.goal},
                      {"starts", ref.steps.size()},
                      {"found", ref.found},
                      {"beam", a.beam},
                      {"mean_steps", std::isfinite(ref.mean_steps) ? json(ref.mean_steps) : json(nullptr)},
                      {"steps", ref.steps}});
    }
    out["noise_free"]["best_paths"] = refs;
  }
  if (a.base.run.json) std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace cmdp_app
