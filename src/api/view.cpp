#include "cmdp/api/view.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <variant>

#include "cmdp/api/evaluation.hpp"
#include "cmdp/error.hpp"
#include "cmdp/planner.hpp"
#include "api/viewer_script.hpp"

namespace cmdp {
namespace {



std::string base64(const void* data, std::size_t bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes; i += 3) {
    const unsigned v = p[i] << 16 | (i + 1 < bytes ? p[i + 1] << 8 : 0) | (i + 2 < bytes ? p[i + 2] : 0);
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += i + 1 < bytes ? kAlphabet[v >> 6 & 63] : '=';
    out += i + 2 < bytes ? kAlphabet[v & 63] : '=';
  }
  return out;
}

// A typed array as the page decodes it (viewer/src/plan_data.js): little-endian, as x86 and ARM store it.
template <class T>
json typed(const std::vector<T>& v, const char* type) {
  return {{"type", type}, {"b64", base64(v.data(), v.size() * sizeof(T))}};
}

// Poses in the scene's units, float32, dim coordinates each.
std::vector<float> flat_poses(const Scene& scene, const std::vector<Pose>& poses) {
  const int dim = scene.space->dim();
  std::vector<float> out;
  out.reserve(poses.size() * static_cast<std::size_t>(dim));
  for (const Pose& p : poses) {
    const Pose q = pose_to_scene(scene, p);
    for (int a = 0; a < dim; ++a) out.push_back(static_cast<float>(q[a]));
  }
  return out;
}

json region_json(const Scene& scene, const Region& planner) {
  const Region r = region_to_scene(scene, planner);
  json lo = json::array(), hi = json::array();
  for (int a = 0; a < r.dim; ++a) {
    lo.push_back(r.axis[a].lo);
    hi.push_back(r.axis[a].hi);
  }
  return {{"name", r.name}, {"lo", lo}, {"hi", hi}};
}

// The parts in the scene's units: SE2 polygons as flat [x, y, ...], SE3 solids as flat [x, y, z, ...].
json shapes_json(const Scene& scene, bool body) {
  const double k = scene.units.scale;
  json out = json::array();
  std::visit(
      [&](const auto& parts) {
        for (const auto& shape : body ? parts.body : parts.obstacles) {
          json flat = json::array();
          for (const auto& v : shape) {
            if constexpr (std::is_same_v<std::decay_t<decltype(v)>, Vec2>) {
              flat.push_back(v.x * k);
              flat.push_back(v.y * k);
            } else {
              flat.push_back(v.x * k);
              flat.push_back(v.y * k);
              flat.push_back(v.z * k);
            }
          }
          out.push_back(flat);
        }
      },
      scene.parts);
  return out;
}

json plan_json(const PlanArtifact& art, const std::string& file, const ViewRequest& request,
               ViewSummary::PlanPart& part) {
  const Scene& scene = art.scene;
  const Plan& plan = *art.plan;
  const Mdp& mdp = plan.mdp;
  const std::size_t n = mdp.num_states();
  const int dim = scene.space->dim();

  json axes = json::array(), twist_axes = json::array();
  for (int a = 0; a < dim; ++a) axes.push_back(scene.space->axis_name(a));
  for (int a = 0; a < scene.space->twist_dim(); ++a) twist_axes.push_back(scene.space->twist_name(a));

  json s;
  s["obstacles"] = shapes_json(scene, false);
  s["body"] = shapes_json(scene, true);
  s["thickness"] = 0.5 * scene.body_radius() * scene.units.scale;  // SE2's extrusion, for the eye only
  s["goals"] = json::array();
  for (const Region& g : scene.goals) s["goals"].push_back(region_json(scene, g));
  s["start"] = region_json(scene, scene.start);
  s["workspace"] = region_json(scene, scene.workspace);

  // The policy's row per state: its action and its outcomes.
  const std::vector<double> value = state_values(plan);
  std::vector<float> values(value.begin(), value.end());
  std::vector<std::int8_t> goal(n);
  std::vector<std::int32_t> action(n, std::numeric_limits<std::int32_t>::max());
  std::vector<std::uint32_t> first(n + 1, 0), next;
  std::vector<float> prob, tau;
  for (std::size_t i = 0; i < n; ++i) {
    goal[i] = static_cast<std::int8_t>(std::max(-1, std::min(127, static_cast<int>(mdp.goal[i]))));
    first[i] = static_cast<std::uint32_t>(next.size());
    const std::int64_t row = i < plan.solution.policy.size() ? plan.solution.policy[i] : -1;
    if (row < 0) continue;
    const auto r = static_cast<std::size_t>(row);
    action[i] = mdp.row_action[r];
    for (std::uint64_t o = mdp.row_outcomes[r]; o < mdp.row_outcomes[r + 1]; ++o) {
      next.push_back(mdp.next[o]);
      prob.push_back(mdp.prob[o]);
      tau.push_back(mdp.tau[o]);
    }
  }
  first[n] = static_cast<std::uint32_t>(next.size());

  json actions = json::array();
  for (const Twist& t : mdp.actions) {
    json c = json::array();
    for (int a = 0; a < mdp.action_dim; ++a) c.push_back(t[a]);
    actions.push_back(c);
  }

  // Feedback options as (from, to) state pairs, evenly strided down to max_options.
  std::size_t total_options = 0;
  for (std::int32_t a : mdp.row_action) total_options += a < 0;
  const std::size_t every = std::max<std::size_t>(1, (total_options + request.max_options - 1) / std::max<std::size_t>(1, request.max_options));
  std::vector<std::uint32_t> options;
  for_each_option(mdp, every, [&](std::size_t from, std::uint32_t to) {
    options.push_back(static_cast<std::uint32_t>(from));
    options.push_back(to);
  });
  part.states = n;
  part.options = options.size() / 2;

  // Rollouts: the evaluation's trials, run as `cmdp evaluate` runs them, kept as asked.
  json rollouts = json::array();
  json evaluation = nullptr;
  if (request.trials > 0) {
    Rollouts kept;
    EvaluateRequest e;
    e.file = file;
    e.trials = request.trials;
    e.seed = request.seed;
    e.threads = request.threads;
    e.progress = request.progress;
    e.perturb = request.perturb;
    e.engine = request.engine;
    e.rollouts = &kept;
    const RunReport report = evaluate_plan(art, e);
    const Evaluation& ev = report.evaluation->result;
    evaluation = {{"trials", ev.trials}, {"successes", ev.successes}, {"lo", ev.ci_lo}, {"hi", ev.ci_hi},
                  {"seed", report.evaluation->seed},
                  {"engine", report.evaluation_engine.empty() ? art.engine.name : report.evaluation_engine},
                  {"perturbed", report.perturbation.has_value()}};
    part.trials = ev.trials;
    part.successes = ev.successes;
    for (std::size_t t = 0; t < kept.results.size(); ++t) {
      const TrialResult& r = kept.results[t];
      if ((request.shown == "failures" && r.success) || (request.shown == "successes" && !r.success)) continue;
      rollouts.push_back({{"trial", t}, {"success", r.success}, {"steps", r.steps},
                          {"path", typed(flat_poses(scene, kept.paths[t]), "f32")}});
      ++part.rollouts;
    }
  }

  json p;
  p["label"] = std::filesystem::path(file).filename().string() + ": " + scene.name + ", " + to_string(plan.method) + " (" + std::to_string(n) + " states)";
  p["space"] = scene.space->name();
  p["axes"] = axes;
  p["twist_axes"] = twist_axes;
  p["units"] = scene.units.length == "unitless" ? "" : scene.units.length;
  p["scene"] = s;
  p["states"] = {{"count", n}, {"dim", dim}, {"pose", typed(flat_poses(scene, mdp.states), "f32")},
                 {"value", typed(values, "f32")}, {"goal", typed(goal, "i8")}};
  p["policy"] = {{"action", typed(action, "i32")}, {"first", typed(first, "u32")}, {"next", typed(next, "u32")},
                 {"prob", typed(prob, "f32")}, {"tau", typed(tau, "f32")}};
  p["actions"] = actions;
  p["option_target"] = typed(mdp.option_target, "u32");
  p["options"] = typed(options, "u32");
  p["rollouts"] = rollouts;
  p["evaluation"] = evaluation;
  return p;
}

// JSON inside <script>: "</" could close the element, so it is written "<\/" (the same string to JSON).
std::string script_safe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

}  // namespace

bool viewer_built() { return !viewer_script().empty(); }

ViewSummary write_view(const std::string& output, const std::vector<const PlanArtifact*>& plans,
                       const ViewRequest& request) {
  if (!viewer_built())
    throw InputError("cmdp", 0,
                     "this cmdp was built without its 3D viewer: three.js and esbuild from npm are needed at build time "
                     "(bash scripts/setup.sh installs them into viewer/node_modules; then rebuild)");
  if (plans.empty()) throw InputError("cmdp", 0, "cmdp view needs at least one plan file");
  if (plans.size() != request.files.size()) throw InputError("cmdp", 0, "cmdp view: one name per plan is needed");
  if (request.trials < 0 || request.trials > 100000) throw InputError("cmdp", 0, "--trials must be between 0 and 100000");
  if (request.shown != "all" && request.shown != "failures" && request.shown != "successes")
    throw InputError("cmdp", 0, "--rollouts must be all, failures or successes, got '" + request.shown + "'");
  if (request.max_options < 1) throw InputError("cmdp", 0, "--max-options must be at least 1");
  for (std::size_t i = 0; i < plans.size(); ++i)
    if (!plans[i]->complete)
      throw InputError(request.files[i], 0, "this plan is unfinished: run 'cmdp plan --resume " + request.files[i] + "' first");

  ViewSummary summary;
  json page;
  page["cmdp_view"] = 1;
  std::string title;
  json parts = json::array();
  for (std::size_t i = 0; i < plans.size(); ++i) {
    ViewSummary::PlanPart part;
    parts.push_back(plan_json(*plans[i], request.files[i], request, part));
    summary.plans.push_back(part);
    title += (i ? " | " : "") + plans[i]->scene.name + ", " + to_string(plans[i]->plan->method);
  }
  page["title"] = "cmdp view: " + title;
  page["plans"] = parts;

  const std::string tmp = output + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(output, 0, "cannot write this file");
    const std::string_view script = viewer_script();
    out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
        << "cmdp view</title>\n</head>\n<body>\n<script id=\"cmdp-data\" type=\"application/json\">"
        << script_safe(page.dump()) << "</script>\n<script>\n" << script << "\n</script>\n</body>\n</html>\n";
    if (!out) throw InputError(output, 0, "cannot write this file (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, output, ec);
  if (ec) throw InputError(output, 0, "cannot write this file: " + ec.message());
  summary.bytes = std::filesystem::file_size(output);
  return summary;
}

}  // namespace cmdp
