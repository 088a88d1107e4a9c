#include "cmdp/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "cmdp/error.hpp"
#include "cmdp/method.hpp"
#include "cmdp/noise.hpp"
#include "scene/plan_block.hpp"
#include "scene/reader.hpp"
#include "scene/spaces.hpp"

namespace cmdp {

double coordinate_limit(const Scene& scene, int axis) { return scene.space->coordinate_limit(axis); }

const std::vector<std::string>& length_units() {
  static const std::vector<std::string> units = {"m", "mm", "unitless"};
  return units;
}

namespace {
// What a planner-unit coordinate (pose) or component (twist) is multiplied by in the file's units:
// lengths by the scale; a twist's translation by the speed, its rotation by speed / scale rad/s (a
// unit command moves the body one scale, and turns it a radian, per planner time unit).
double pose_unit(const Scene& scene, int axis) { return axis < scene.space->length_axes() ? scene.units.scale : 1.0; }
double twist_unit(const Scene& scene, int axis) {
  return axis < scene.space->length_axes() ? scene.units.speed : scene.units.angular_speed();
}
}  // namespace

Pose pose_to_scene(const Scene& scene, const Pose& planner) {
  Pose p = planner;
  for (int a = 0; a < scene.space->dim(); ++a) p[a] = planner[a] * pose_unit(scene, a);
  return p;
}

Pose pose_to_planner(const Scene& scene, const Pose& in_file_units) {
  Pose p = in_file_units;
  for (int a = 0; a < scene.space->dim(); ++a) p[a] = in_file_units[a] / pose_unit(scene, a);
  return p;
}

Region region_to_scene(const Scene& scene, const Region& planner) {
  Region r = planner;
  for (int a = 0; a < scene.space->dim(); ++a)
    r.axis[a] = {planner.axis[a].lo * pose_unit(scene, a), planner.axis[a].hi * pose_unit(scene, a)};
  return r;
}

Twist twist_to_scene(const Scene& scene, const Twist& command) {
  Twist t = command;
  for (int a = 0; a < scene.space->twist_dim(); ++a) t[a] = command[a] * twist_unit(scene, a);
  return t;
}

Twist twist_to_planner(const Scene& scene, const Twist& per_second) {
  Twist t = per_second;
  for (int a = 0; a < scene.space->twist_dim(); ++a) t[a] = per_second[a] / twist_unit(scene, a);
  return t;
}

void check_pose(const Scene& scene, const Pose& pose, const std::string& source, int line, const std::string& what) {
  for (int i = 0; i < scene.space->dim(); ++i) {
    const double limit = coordinate_limit(scene, i);
    if (!std::isfinite(pose[i]) || std::abs(pose[i]) > limit) {
      char b[64];
      std::snprintf(b, sizeof b, "%g", limit * pose_unit(scene, i));  // said in the scene's units
      throw InputError(source, line, what + ": " + scene.space->axis_name(i) + " must be a finite number within +-" + b);
    }
  }
}

namespace {
// The parts of kind P of `s` (const or not, as `s` is), or std::logic_error.
template <class P, class S>
auto& parts_as(S& s, const char* kind) {
  if (auto* p = std::get_if<P>(&s.parts)) return *p;
  throw std::logic_error("scene '" + s.name + "' (" + s.space->name() + ") has no " + kind);
}
}  // namespace

const PlanarParts& Scene::polygons() const { return parts_as<PlanarParts>(*this, "polygons"); }
PlanarParts& Scene::polygons() { return parts_as<PlanarParts>(*this, "polygons"); }
const SolidParts& Scene::solids() const { return parts_as<SolidParts>(*this, "solids"); }
SolidParts& Scene::solids() { return parts_as<SolidParts>(*this, "solids"); }

int Scene::goal_index(const Pose& p) const {
  for (size_t i = 0; i < goals.size(); ++i)
    if (goals[i].contains(p)) return static_cast<int>(i);
  return -1;
}

double Scene::body_radius() const { return space->body_radius(parts); }

bool collides(const Scene& scene, const Pose& pose) { return scene.space->collides(scene.parts, pose); }

namespace {

bool is_shift(const std::string& spread_key) { return spread_key.rfind("shift", 0) == 0; }  // a length

bool inside(const Interval& inner, const Interval& outer) { return outer.lo <= inner.lo && inner.hi <= outer.hi; }

// The body's largest side (of its bounding box over every piece): a scene's scale when it names
// none. Read once without the limits that depend on it; 1 if the body cannot be read (the scene's
// own reading then says why, at its line).
double body_scale(const SceneSpace& space, const YAML::Node& root, const std::string& source) {
  try {
    YAML::Node body_only = YAML::Clone(root);
    body_only["obstacles"] = YAML::Node(YAML::NodeType::Sequence);
    Scene probe;
    probe.space = space.make(1.0);
    space.read_parts(Reader::survey(source), body_only, probe);
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    const auto extend = [&](int a, double v) { lo[a] = std::min(lo[a], v), hi[a] = std::max(hi[a], v); };
    int axes = 0;
    if (const auto* planar = std::get_if<PlanarParts>(&probe.parts)) {
      axes = 2;
      for (const Polygon& p : planar->body)
        for (const Vec2& v : p) extend(0, v.x), extend(1, v.y);
    } else if (const auto* solid = std::get_if<SolidParts>(&probe.parts)) {
      axes = 3;
      for (const Solid& p : solid->body)
        for (const Vec3& v : p) extend(0, v.x), extend(1, v.y), extend(2, v.z);
    }
    double side = 0.0;
    for (int a = 0; a < axes; ++a) side = std::max(side, hi[a] - lo[a]);
    return std::isfinite(side) && side > 0 ? side : 1.0;
  } catch (const InputError&) {
    return 1.0;
  }
}

// About how many vertices one pose's collision test visits: each body shape against every obstacle.
double collision_cost(const SceneGeometry& parts) {
  return std::visit(
      [](const auto& g) {
        std::size_t body_points = 0, obstacle_points = 0;
        for (const auto& b : g.body) body_points += b.size();
        for (const auto& o : g.obstacles) obstacle_points += o.size();
        return static_cast<double>(body_points * g.obstacles.size() + obstacle_points * g.body.size());
      },
      parts);
}

// A region whose every pose on a grid collides holds no valid pose worth planning for. The grid
// has 15 values per axis in three dimensions, 5 in six (15625 poses); its centre is tried first.
// The tests are bounded (2e7 vertex visits, about 0.1 s of SE3's GJK; the grid then strided): a
// region found in collision that far is given the benefit of the doubt, and the sampler reports it
// if it cannot draw a valid state there.
bool region_has_valid_pose(const Scene& scene, const Region& r) {
  const int dim = scene.space->dim(), grid = dim <= 3 ? 15 : 5;
  Pose centre;
  for (int a = 0; a < dim; ++a) centre[a] = 0.5 * (r.axis[a].lo + r.axis[a].hi);
  if (!collides(scene, centre)) return true;
  long total = 1;
  for (int a = 0; a < dim; ++a) total *= grid;
  const double per_pose = collision_cost(scene.parts);
  const long stride = per_pose > 0 ? std::max(1L, static_cast<long>(std::ceil(total * per_pose / 2e7))) : 1;
  for (long n = 0; n < total; n += stride) {
    Pose p;
    for (long a = 0, rest = n; a < dim; ++a, rest /= grid)
      p[static_cast<int>(a)] = r.axis[a].lo + r.axis[a].width() * static_cast<double>(rest % grid) / (grid - 1);
    if (!collides(scene, p)) return true;
  }
  return false;
}

void check_region(const Reader& rd, const Scene& s, const YAML::Node& node, const Region& r, const std::string& what) {
  for (int a = 0; a < r.dim; ++a) {
    const Interval &in = r.axis[a], &ws = s.workspace.axis[a];
    if (!inside(in, ws)) {
      std::ostringstream os;
      os << what << " is outside the workspace: " << s.space->axis_name(a) << " [" << in.lo << ", " << in.hi
         << "] is not within [" << ws.lo << ", " << ws.hi << "]";
      rd.fail(node, os.str());
    }
  }
  if (!region_has_valid_pose(s, r))
    rd.fail(node, what + " is entirely in collision with the obstacles");
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& source, double scale_if_unsaid) {
  if (text.size() > kMaxSceneBytes)
    throw InputError(source, 0, "the scene file is " + std::to_string(text.size() >> 20) + " MB; at most " +
                                    std::to_string(kMaxSceneBytes >> 20) + " MB are read");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source, e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML syntax: " + e.msg);
  }
  Reader rd(source);  // lengths as they are, until the scale is known
  if (!root.IsDefined() || root.IsNull()) throw InputError(source, 1, "the scene file is empty (see docs/scene-format.md)");
  if (!root.IsMap()) rd.fail(root, "a scene file must be a YAML mapping (see docs/scene-format.md)");
  rd.check_keys(root, "scene",
                {"name", "description", "space", "units", "scale", "clearance", "engine", "body", "obstacles", "workspace",
                 "goals", "start", "physics", "noise", "robust", "localize", "task", "plan"});

  Scene s;
  s.source = source;
  s.text = text;
  s.name = root["name"] ? rd.text(root["name"], "name") : source;
  if (root["description"]) s.description = rd.text(root["description"], "description");
  // The space (SE2, polygons in the plane, unless the scene names another) and its parts.
  const SceneSpace* space = &scene_spaces().front();
  if (root["space"]) {
    const std::string name = rd.text(root["space"], "space");
    space = find_scene_space(name);
    if (!space) {
      std::string names;
      for (const SceneSpace& k : scene_spaces()) names += std::string(names.empty() ? "" : " or ") + k.name;
      rd.fail(root["space"], "'space' must be " + names + ", got '" + name + "'");
    }
  }
  // Units and scale before anything with a length: from here on the reader converts them.
  if (root["units"]) {
    s.units.length = rd.text(root["units"], "units");
    const auto& known = length_units();
    if (std::find(known.begin(), known.end(), s.units.length) == known.end())
      rd.fail(root["units"], "'units' must be m, mm or unitless, got '" + s.units.length + "'");
  }
  if (root["scale"]) {
    s.units.scale = rd.number(root["scale"], "scale", 0, 1e9);
    if (!(s.units.scale > 0)) rd.fail(root["scale"], "'scale' must be positive (a length: the part's size)");
    s.units.scale_given = true;
  } else {
    s.units.scale = scale_if_unsaid > 0 ? scale_if_unsaid : body_scale(*space, root, source);
  }
  rd = Reader(source, s.units.scale);
  space->read_parts(rd, root, s);
  if (root["clearance"]) {
    s.units.clearance = rd.length(root["clearance"], "clearance");
    if (!(s.units.clearance > 0)) rd.fail(root["clearance"], "'clearance' must be positive (the play per side)");
  }
  if (root["engine"]) {
    s.engine = rd.text(root["engine"], "engine");
    s.engine_line = root["engine"].Mark().line + 1;
  }

  const YAML::Node ws = rd.require(root, "workspace", "scene");
  {
    const SpacePtr axes = space->make(1.0);  // the space's axes, by name, and the metric's weight
    std::vector<std::string> keys;
    for (int a = 0; a < axes->dim(); ++a) keys.push_back(axes->axis_name(a));
    keys.push_back("angular_weight");
    rd.check_keys(ws, "workspace", keys);
  }
  double angular_weight = 0.5;
  if (ws["angular_weight"]) {
    angular_weight = rd.length(ws["angular_weight"], "workspace.angular_weight");
    if (!(angular_weight > 0) || !std::isfinite(angular_weight))
      rd.fail(ws["angular_weight"], "'workspace.angular_weight' must be positive");
  }
  s.space = space->make(angular_weight);
  s.noise.sigma.assign(static_cast<std::size_t>(s.space->twist_dim()), 0.167);  // the paper's, on every component
  s.workspace = s.space->region("workspace");
  for (int a = 0; a < s.space->dim(); ++a) {
    const std::string axis = s.space->axis_name(a);
    const YAML::Node n = rd.require(ws, axis, "workspace");
    s.workspace.axis[a] = a < s.space->length_axes() ? rd.length_interval(n, "workspace." + axis)
                                                     : rd.interval(n, "workspace." + axis, s.space->coordinate_limit(a));
  }

  const YAML::Node phys = rd.require(root, "physics", "scene");
  rd.check_keys(phys, "physics", {"friction", "dt", "speed", "substeps"});
  s.physics.friction = rd.number(rd.require(phys, "friction", "physics"), "physics.friction", -kMaxFriction, kMaxFriction);
  if (s.physics.friction < 0) rd.fail(phys["friction"], "'physics.friction' must not be negative");
  if (phys["speed"]) {  // a length per second
    s.units.speed = rd.number(phys["speed"], "physics.speed", 0, 1e9);
    if (!(s.units.speed > 0)) rd.fail(phys["speed"], "'physics.speed' must be positive (the scene's units per second)");
  }
  {  // seconds in the file; in planner time, at most kMaxDt (a step of ten scales)
    const YAML::Node dt = rd.require(phys, "dt", "physics");
    const double seconds_per_unit = s.units.scale / s.units.speed;
    const double seconds = rd.number(dt, "physics.dt", -kMaxDt * seconds_per_unit, kMaxDt * seconds_per_unit);
    if (seconds <= 0) rd.fail(dt, "'physics.dt' must be positive");
    s.physics.dt = seconds / seconds_per_unit;
  }
  if (phys["substeps"]) {
    s.physics.substeps = rd.integer(phys["substeps"], "physics.substeps");
    if (s.physics.substeps < 1 || s.physics.substeps > 10000)
      rd.fail(phys["substeps"], "'physics.substeps' must be between 1 and 10000");
  }

  if (const YAML::Node noise = root["noise"]) {
    rd.check_keys(noise, "noise", {"model", "sigma", "nu", "contact_sigma", "contact_distance", "bias"});
    if (noise["model"]) s.noise.model = rd.text(noise["model"], "noise.model");
    const std::string& model = s.noise.model;
    if (!is_noise_model(model))
      rd.fail(noise["model"], "unknown noise model '" + model + "' (known: " + noise_model_names() + ")");
    // One number for every component, or one per component (SE2: [vx, vy, omega]; SE3: [vx, vy, vz,
    // wx, wy, wz]); standard deviations.
    const int n = s.space->twist_dim();
    std::string components;
    for (int a = 0; a < n; ++a) components += std::string(a ? ", " : "") + s.space->twist_name(a);
    const auto read_sigma = [&](const YAML::Node& sig, const std::string& key) {
      std::vector<double> out(static_cast<std::size_t>(n));
      if (sig.IsSequence()) {
        if (static_cast<int>(sig.size()) != n)
          rd.fail(sig, "'" + key + "' must be one number or " + std::to_string(n) + " [" + components + "]");
        for (int a = 0; a < n; ++a) out[a] = rd.number(sig[a], key + "[" + std::to_string(a) + "]", -kMaxSigma, kMaxSigma);
      } else {
        out.assign(static_cast<std::size_t>(n), rd.number(sig, key, -kMaxSigma, kMaxSigma));
      }
      for (double v : out)
        if (v < 0) rd.fail(sig, "'" + key + "' must not be negative");
      return out;
    };
    if (const YAML::Node sig = noise["sigma"]) s.noise.sigma = read_sigma(sig, "noise.sigma");
    const auto only_for = [&](const char* key, const char* for_model) {
      if (noise[key] && model != for_model)
        rd.fail(noise[key], std::string("'noise.") + key + "' belongs to the " + for_model + " model, not " + model);
    };
    only_for("nu", "student_t");
    only_for("contact_sigma", "contact_gaussian");
    only_for("contact_distance", "contact_gaussian");
    only_for("bias", "biased_gaussian");
    if (model == "biased_gaussian") s.noise.bias = read_sigma(rd.require(noise, "bias", "noise"), "noise.bias");
    if (noise["nu"]) {
      s.noise.nu = rd.integer(noise["nu"], "noise.nu");
      if (s.noise.nu < 3 || s.noise.nu > 100)
        rd.fail(noise["nu"], "'noise.nu' must be from 3 to 100 (below 3 the variance is infinite)");
    }
    if (model == "contact_gaussian") {
      s.noise.contact_sigma = read_sigma(rd.require(noise, "contact_sigma", "noise"), "noise.contact_sigma");
      if (noise["contact_distance"]) {
        s.noise.contact_distance = rd.length(noise["contact_distance"], "noise.contact_distance");
        if (s.noise.contact_distance < 0) rd.fail(noise["contact_distance"], "'noise.contact_distance' must not be negative");
      }
    }
  }

  if (const YAML::Node robust = root["robust"]) {
    if (!s.space->fixture_motions().turn && robust.IsMap() && robust["rotate"])
      rd.fail(robust["rotate"], "'robust.rotate': " + fixture_turn_refusal(*s.space));
    rd.check_keys(robust, "robust", world_spread_keys());
    for (const std::string& key : world_spread_keys()) {
      const YAML::Node n = robust[key];
      if (!n) continue;
      const Interval range = is_shift(key) ? rd.length_interval(n, "robust." + key) : rd.interval(n, "robust." + key, kMaxLength);
      if (const auto why = world_range_problem(key, range)) rd.fail(n, "'robust." + key + "' " + *why);
      spread_range(s.robust, key) = range;
    }
  }

  if (const YAML::Node localize = root["localize"]) {
    if (!s.space->fixture_motions().turn && localize.IsMap() && localize["rotate"])
      rd.fail(localize["rotate"], "'localize.rotate': " + fixture_turn_refusal(*s.space));
    rd.check_keys(localize, "localize", localization_keys());
    for (const std::string& key : localization_keys()) {
      const YAML::Node n = localize[key];
      if (!n || key == "step") continue;
      const Interval range = is_shift(key) ? rd.length_interval(n, "localize." + key) : rd.interval(n, "localize." + key, kMaxLength);
      if (const auto why = world_range_problem(key, range)) rd.fail(n, "'localize." + key + "' " + *why);
      spread_range(s.localize.fixture, key) = range;
    }
    if (localize["step"]) s.localize.step = rd.to_planner(rd.number(localize["step"], "localize.step", 1e-9 * rd.scale(), 1000 * rd.scale()));
    if (s.localize.empty()) rd.fail(localize, "'localize' needs a range to search: shift_x, shift_y or rotate");
  }

  if (const YAML::Node task = root["task"]) {
    rd.check_keys(task, "task", {"gamma", "step_budget"});
    if (task["gamma"]) {
      s.gamma = rd.number(task["gamma"], "task.gamma");
      if (!(s.gamma > 0 && s.gamma < 1)) rd.fail(task["gamma"], "'task.gamma' must be in (0, 1)");
    }
    if (task["step_budget"]) {
      s.step_budget = rd.integer(task["step_budget"], "task.step_budget");
      if (s.step_budget < 1 || s.step_budget > kMaxStepBudget)
        rd.fail(task["step_budget"], "'task.step_budget' must be between 1 and " + std::to_string(kMaxStepBudget));
    }
  }

  // The space's own sizes first, then the scene's plan block over them.
  for (const StateSpace::PlanDefault& d : s.space->plan_defaults())
    s.plan_defaults.push_back({*parse_method(d.method), d.name, d.value});
  if (const YAML::Node plan = root["plan"]) read_plan_defaults(rd, plan, s);

  const YAML::Node goals = rd.require(root, "goals", "scene");
  rd.require_map(goals, "goals");
  if (goals.size() == 0) rd.fail(goals, "'goals' needs at least one named region");
  for (auto it = goals.begin(); it != goals.end(); ++it) {
    if (!it->first.IsScalar()) rd.fail(it->first, "goal region names must be plain names");
    const std::string name = it->first.Scalar();
    for (const auto& g : s.goals)
      if (g.name == name) rd.fail(it->first, "duplicate goal region '" + name + "'");
    Region g = rd.region(*s.space, it->second, "goals." + name, false);
    g.name = name;
    check_region(rd, s, it->second, g, "goal region '" + name + "'");
    s.goals.push_back(g);
    s.goal_lines[name] = it->first.Mark().line + 1;
  }

  const YAML::Node start = rd.require(root, "start", "scene");
  s.start = rd.region(*s.space, start, "start", true);
  if (s.start.name.empty()) s.start.name = "start";
  check_region(rd, s, start, s.start, "start region '" + s.start.name + "'");
  if (!s.localize.empty()) {  // the grid's size, once the goal it turns about is known
    try {
      (void)localization_grid(s, s.localize, source);
    } catch (const InputError& e) {
      rd.fail(root["localize"], std::string("'localize': ") + e.reason());
    }
  }
  return s;
}

Scene load_scene(const std::string& name_or_path) {
  std::ifstream in(name_or_path);
  if (in) {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(name_or_path, ec);
    if (ec) throw InputError(name_or_path, 0, "not a readable scene file (" + ec.message() + ")");
    if (bytes > kMaxSceneBytes)
      throw InputError(name_or_path, 0, "the scene file is " + std::to_string(bytes >> 20) + " MB; at most " +
                                            std::to_string(kMaxSceneBytes >> 20) + " MB are read");
    std::stringstream buf;
    buf << in.rdbuf();
    return parse_scene(buf.str(), name_or_path);
  }
  for (const auto& b : builtin_scenes())
    if (name_or_path == b.name) return parse_scene(b.text, b.file);
  std::string names;
  for (const auto& b : builtin_scenes()) names += (names.empty() ? "" : ", ") + std::string(b.name);
  throw InputError(name_or_path, 0, "no such scene file, and no built-in scene of that name (built-in: " + names + ")");
}

}  // namespace cmdp
