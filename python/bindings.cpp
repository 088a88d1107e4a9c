// The cmdp Python module (docs/python.md): scenes, the simulator on numpy arrays, planning, plan
// files, evaluation and the controller a robot's loop calls. Everything goes through the same
// functions as the CLI (apps/), so a plan made here is the plan `cmdp plan` makes and evaluate()
// returns what `cmdp evaluate --json` prints.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "cmdp/api/describe.hpp"
#include "cmdp/api/evaluation.hpp"
#include "cmdp/api/plan_files.hpp"
#include "cmdp/api/report.hpp"
#include "cmdp/artifact.hpp"
#include "cmdp/engines/engines.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/parameters.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/progress.hpp"
#include "cmdp/scene.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

// ---- numbers in, numbers out ------------------------------------------------------------------

// `obj` as `n` finite numbers; ValueError naming `what` otherwise.
const double* numbers(const Doubles& a, py::ssize_t n, const std::string& what) {
  if (a.ndim() != 1 || a.shape(0) != n)
    throw cmdp::InputError("cmdp", 0, what + " must be " + std::to_string(n) + " numbers");
  for (py::ssize_t i = 0; i < n; ++i)
    if (!std::isfinite(a.data()[i])) throw cmdp::InputError("cmdp", 0, what + " must be finite numbers");
  return a.data();
}

Doubles as_doubles(py::handle obj, const std::string& what) {
  Doubles a;
  try {
    a = Doubles::ensure(obj);  // null when numpy cannot make numbers of it
  } catch (const py::error_already_set&) {
  }
  if (!a) throw cmdp::InputError("cmdp", 0, what + " must be numbers");
  return a;
}

std::string names_of(const cmdp::StateSpace& space, bool twist) {
  const int n = twist ? space.twist_dim() : space.dim();
  std::string out;
  for (int i = 0; i < n; ++i) out += std::string(i ? ", " : "") + (twist ? space.twist_name(i) : space.axis_name(i));
  return out;
}

cmdp::Pose to_pose(const cmdp::Scene& scene, py::handle obj, const char* what = "pose") {
  const cmdp::StateSpace& space = *scene.space;
  const Doubles a = as_doubles(obj, what);
  const double* d = numbers(a, space.dim(), std::string(what) + " (" + names_of(space, false) + ")");
  cmdp::Pose p;
  for (int i = 0; i < space.dim(); ++i) p[i] = d[i];
  cmdp::check_pose(scene, p, "cmdp", 0, what);
  return p;
}

cmdp::Twist to_twist(const cmdp::StateSpace& space, py::handle obj, const char* what = "command") {
  const Doubles a = as_doubles(obj, what);
  const double* d = numbers(a, space.twist_dim(), std::string(what) + " (" + names_of(space, true) + ")");
  cmdp::Twist t;
  for (int i = 0; i < space.twist_dim(); ++i) t[i] = d[i];
  return t;
}

py::array_t<double> from_coords(const double* q, int n) {
  py::array_t<double> out(n);
  for (int i = 0; i < n; ++i) out.mutable_data()[i] = q[i];
  return out;
}
py::array_t<double> from_pose(const cmdp::StateSpace& space, const cmdp::Pose& p) { return from_coords(p.q, space.dim()); }
py::array_t<double> from_twist(const cmdp::StateSpace& space, const cmdp::Twist& t) {
  return from_coords(t.v, space.twist_dim());
}

// An (N, width) array of finite numbers (a single row of `width` is broadcast when `broadcast`).
struct Rows {
  Doubles a;
  py::ssize_t n = 0;
  bool single = false;
  const double* row(py::ssize_t i) const { return a.data() + (single ? 0 : i * a.shape(1)); }
};
Rows rows_of(py::handle obj, int width, const std::string& what, py::ssize_t n_expected, bool broadcast) {
  Rows r{as_doubles(obj, what)};
  if (broadcast && r.a.ndim() == 1 && r.a.shape(0) == width) {
    r.single = true;
    r.n = n_expected;
  } else if (r.a.ndim() == 2 && r.a.shape(1) == width) {
    r.n = r.a.shape(0);
  } else {
    throw cmdp::InputError("cmdp", 0, what + " must be an array of shape (N, " + std::to_string(width) + ")" +
                                          (broadcast ? " or (" + std::to_string(width) + ",)" : ""));
  }
  if (n_expected >= 0 && r.n != n_expected)
    throw cmdp::InputError("cmdp", 0, what + " must have " + std::to_string(n_expected) + " rows, got " +
                                          std::to_string(r.n));
  const py::ssize_t count = r.single ? width : r.n * width;
  for (py::ssize_t i = 0; i < count; ++i)
    if (!std::isfinite(r.a.data()[i])) throw cmdp::InputError("cmdp", 0, what + " must be finite numbers");
  return r;
}

// An (N, dim) array of poses, each checked as to_pose checks one.
Rows pose_rows(const cmdp::Scene& scene, py::handle obj) {
  Rows r = rows_of(obj, scene.space->dim(), "poses", -1, false);
  for (py::ssize_t i = 0; i < r.n; ++i) {
    cmdp::Pose p;
    for (int k = 0; k < scene.space->dim(); ++k) p[k] = r.row(i)[k];
    cmdp::check_pose(scene, p, "cmdp", 0, "poses[" + std::to_string(i) + "]");
  }
  return r;
}

// A read-only array over memory `owner` keeps alive (no copy).
template <class T>
py::array view(const T* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides, py::handle owner) {
  py::array a(py::dtype::of<T>(), std::move(shape), std::move(strides), data, owner);
  a.attr("setflags")("write"_a = false);
  return a;
}
template <class T>
py::array view(const std::vector<T>& v, py::handle owner) {
  return view(v.data(), {static_cast<py::ssize_t>(v.size())}, {static_cast<py::ssize_t>(sizeof(T))}, owner);
}

// {"shift_x": (-0.05, 0.05), "sigma": 0.3, "noise": "uniform"} -> {"shift_x=-0.05,0.05", ...}
std::vector<std::string> items_of(const py::object& dict, const char* what) {
  std::vector<std::string> items;
  if (dict.is_none()) return items;
  if (!py::isinstance<py::dict>(dict)) throw cmdp::InputError("cmdp", 0, std::string(what) + " must be a dict");
  auto text = [&](py::handle v, const std::string& key) -> std::string {
    if (py::isinstance<py::str>(v)) return v.cast<std::string>();
    if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)))
      throw cmdp::InputError("cmdp", 0, std::string(what) + "['" + key + "'] must be a number, a name or numbers");
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v.cast<double>());
    return b;
  };
  for (const auto& [k, v] : dict.cast<py::dict>()) {
    const std::string key = py::str(k);
    std::string value;
    if (py::isinstance<py::str>(v) || !py::isinstance<py::sequence>(v)) {
      value = text(v, key);
    } else {
      for (py::handle e : v.cast<py::sequence>()) value += (value.empty() ? "" : ",") + text(e, key);
    }
    items.push_back(key + "=" + value);
  }
  return items;
}

// A `perturb=` dict as cmdp evaluate --perturb's items (errors name "perturb").
std::optional<cmdp::Perturbation> perturbation_of(const py::object& dict) {
  const std::vector<std::string> items = items_of(dict, "perturb");
  if (items.empty()) return std::nullopt;
  const cmdp::Perturbation p = cmdp::parse_perturbation(items, "perturb");
  if (p.empty()) return std::nullopt;
  return p;
}

// ---- errors -----------------------------------------------------------------------------------

PyObject* g_interrupted = nullptr;  // cmdp.Interrupted (a KeyboardInterrupt)

// ---- long work: in a worker thread, the caller's thread watching signals and reporting progress

// Runs `work` in a thread of its own while this (the Python) thread waits without the GIL, checks
// for signals (Ctrl-C) and calls `progress(label, done, total)` every 0.1 s with the newest count.
// A signal or an exception of `progress` sets `stop` (the transition build ends at its next chunk,
// having saved every completed one) and is raised once the work has ended.
std::mutex g_long_work;  // one at a time (the progress observer is the process's)

// `interrupted`: what a Ctrl-C that stopped the build saved (raised as cmdp.Interrupted).
void run_long(const std::function<void()>& work, const py::object& progress, std::atomic<bool>& stop,
              const std::string& interrupted) {
  struct Snapshot {
    std::mutex m;
    std::condition_variable cv;
    std::string label;
    std::uint64_t done = 0, total = 0;
    bool fresh = false, finished = false;
  } snap;
  std::unique_lock<std::mutex> one_at_a_time(g_long_work, std::defer_lock);
  {
    py::gil_scoped_release release;
    one_at_a_time.lock();
  }
  cmdp::ProgressObserver observer([&](const std::string& label, std::uint64_t done, std::uint64_t total) {
    std::lock_guard<std::mutex> lock(snap.m);
    snap.label = label;
    snap.done = done;
    snap.total = total;
    snap.fresh = true;
  });
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(snap.m);
    snap.finished = true;
    snap.cv.notify_all();
  });
  std::unique_ptr<py::error_already_set> python_error;
  for (;;) {
    bool finished = false, fresh = false;
    std::string label;
    std::uint64_t done = 0, total = 0;
    {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(snap.m);
      snap.cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return snap.finished; });
      finished = snap.finished;
      fresh = snap.fresh;
      snap.fresh = false;
      label = snap.label;
      done = snap.done;
      total = snap.total;
    }
    if (!python_error) {
      try {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (fresh && !progress.is_none()) progress(label, done, total);
      } catch (py::error_already_set& e) {
        python_error = std::make_unique<py::error_already_set>(std::move(e));
        stop = true;
      }
    }
    if (finished) break;
  }
  {
    py::gil_scoped_release release;
    worker.join();
  }
  if (failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const cmdp::BuildInterrupted&) {
      if (!python_error) throw;  // a stop nobody here asked for
      if (python_error->matches(PyExc_KeyboardInterrupt)) {
        python_error.reset();  // replaced by what the interruption saved
        PyErr_SetString(g_interrupted, interrupted.empty()
                                           ? "planning interrupted: nothing was saved (plan with output=PATH to make "
                                             "the build resumable)"
                                           : interrupted.c_str());
        throw py::error_already_set();
      }
    }
  }
  if (python_error) throw std::move(*python_error);
}

// ---- plans --------------------------------------------------------------------------------------

struct PyPlan {
  cmdp::PlanArtifact art;
  std::unique_ptr<cmdp::Engine> engine;  // the engine that built it (executors' free-space tests)
  std::string file;                      // where it was read from or last written to ("" in memory)

  const cmdp::Plan& plan() const { return *art.plan; }
  const cmdp::Mdp& mdp() const { return art.plan->mdp; }
  void make_engine() { engine = cmdp::make_engine(art.scene, art.engine, file.empty() ? "plan" : file); }
};

std::shared_ptr<PyPlan> load_plan(const std::string& path) {
  auto p = std::make_shared<PyPlan>();
  {
    py::gil_scoped_release release;
    p->art = cmdp::read_complete_plan(path);
  }
  p->file = path;
  p->make_engine();
  return p;
}

// A plan of `method` for `scene`: the defaults, the scene's plan block, then registry parameters
// from `kwargs`; written (resumably) to `output` when given.
cmdp::PlanOptions plan_options(cmdp::Method method, const cmdp::Scene& scene, const py::kwargs& kwargs) {
  cmdp::PlanOptions o = cmdp::default_options(method, scene);
  std::vector<cmdp::NamedValue> values;
  for (const auto& [k, v] : kwargs) {
    std::string text;
    if (py::isinstance<py::bool_>(v)) text = v.cast<bool>() ? "true" : "false";
    else if (py::isinstance<py::float_>(v)) {
      char b[40];
      std::snprintf(b, sizeof b, "%.17g", v.cast<double>());
      text = b;
    } else text = py::str(v);
    values.push_back({py::str(k), text});
  }
  cmdp::apply_parameters(o, method, values, "cmdp.plan", cmdp::ParameterNaming::Names);
  return o;
}

cmdp::Method method_of(const std::string& name) {
  const auto m = cmdp::parse_method(name);
  if (!m || !cmdp::plans(*m))
    throw cmdp::InputError("cmdp.plan", 0, "method must be full, composite or sarsa, got '" + name + "'");
  return *m;
}

// A localize= dict ({'shift_x': (lo, hi), 'step': s}; {}: none) as --localize's items.
std::vector<std::string> localize_items(const py::object& localize) {
  std::vector<std::string> items = items_of(localize, "localize");
  if (items.empty()) items = {"none"};
  return items;
}

std::shared_ptr<PyPlan> make_plan(cmdp::Scene scene, const std::string& method_name, const py::object& output,
                                  int threads, const py::object& progress, const py::object& robust,
                                  const py::object& localize, bool engine_only, const std::string& engine_name,
                                  const py::kwargs& kwargs) {
  const cmdp::Method method = method_of(method_name);
  if (!localize.is_none()) cmdp::set_localization(scene, localize_items(localize), "localize");
  const std::vector<std::string> spread = items_of(robust, "robust");
  if (!spread.empty()) {
    if (!cmdp::builds_transitions(method))
      throw cmdp::InputError("cmdp.plan", 0, "robust plans over a spread of worlds: use it with full or composite");
    scene.robust = cmdp::parse_world_spread(spread, "robust");
    cmdp::check_spread(scene, scene.robust, "robust");
  }
  auto p = std::make_shared<PyPlan>();
  p->art.options = plan_options(method, scene, kwargs);
  const std::string path = output.is_none() ? std::string() : py::str(output).cast<std::string>();
  if (!path.empty()) {
    if (!cmdp::builds_transitions(method))
      throw cmdp::InputError("cmdp.plan", 0, "output= writes a plan file: use it with full or composite");
    cmdp::check_plan_target(path);
  }
  cmdp::check_memory(scene, p->art.options, method);
  cmdp::EngineOptions def;
  def.name = engine_name;
  def.analytic_free_space = !engine_only;
  const auto engine = cmdp::make_engine(scene, def);
  cmdp::RunSettings run;
  run.threads = cmdp::resolve_threads(threads);
  std::atomic<bool> stop{false};
  run.stop = &stop;
  std::unique_ptr<cmdp::Plan> plan;
  std::string interrupted;
  run_long(
      [&] {
        if (path.empty()) {
          plan = cmdp::make_plan(scene, *engine, p->art.options, method, run);
          return;
        }
        try {
          plan = cmdp::plan_to_file(path, scene, *engine, p->art.options, method, run);
        } catch (const cmdp::BuildInterrupted& e) {
          interrupted = cmdp::interrupted_message(path, e) + " (from Python: cmdp.resume('" + path + "'))";
          throw;
        }
      },
      progress, stop, interrupted);
  p->art.scene = std::move(scene);
  p->art.engine = engine->info();
  p->art.plan = std::move(plan);
  p->art.complete = true;
  p->art.provenance = cmdp::provenance(run.threads);
  p->art.digest = cmdp::transitions_digest(p->art.plan->mdp);
  p->file = path;
  p->make_engine();
  return p;
}

std::shared_ptr<PyPlan> resume_plan(const std::string& path, int threads, const py::object& progress) {
  cmdp::PlanArtifact art;
  {
    py::gil_scoped_release release;
    art = cmdp::read_plan_file(path);
  }
  if (art.complete) return load_plan(path);
  cmdp::RunSettings run;
  run.threads = cmdp::resolve_threads(threads);
  std::atomic<bool> stop{false};
  run.stop = &stop;
  std::string interrupted;
  run_long(
      [&] {
        try {
          cmdp::resume_plan_file(path, art, run);
        } catch (const cmdp::BuildInterrupted& e) {
          interrupted = cmdp::interrupted_message(path, e) + " (from Python: cmdp.resume('" + path + "'))";
          throw;
        }
      },
      progress, stop, interrupted);
  return load_plan(path);
}

py::object json_to_python(const cmdp::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// ---- the simulator ------------------------------------------------------------------------------

struct PySimulator {
  cmdp::Scene scene;  // the world it simulates (perturbed if asked)
  std::unique_ptr<cmdp::Engine> engine;
  std::unique_ptr<cmdp::Simulator> sim;  // single-pose calls (under the GIL)
  std::unique_ptr<cmdp::NoiseModel> noise;

  PySimulator(cmdp::Scene s, std::unique_ptr<cmdp::Engine> e) : scene(std::move(s)), engine(std::move(e)) {
    sim = engine->make_simulator();
    noise = cmdp::make_noise_model(scene);
  }
  const cmdp::StateSpace& space() const { return *scene.space; }
  double dt_or(const py::object& dt) const {
    if (dt.is_none()) return scene.physics.dt;
    const double v = dt.cast<double>();
    if (!(v > 0.0) || !std::isfinite(v)) throw cmdp::InputError("cmdp", 0, "dt must be a positive number");
    return v;
  }

  // `fn(simulator, i)` for i in [0, n) over `threads` threads (simulators of their own), no GIL.
  template <class Fn>
  void batch(py::ssize_t n, int threads, Fn&& fn) const {
    const int t = std::max(1, std::min<int>(cmdp::resolve_threads(threads), static_cast<int>(std::max<py::ssize_t>(n, 1))));
    std::vector<std::unique_ptr<cmdp::Simulator>> sims;
    for (int i = 0; i < t; ++i) sims.push_back(engine->make_simulator());
    py::gil_scoped_release release;
    cmdp::parallel_for(static_cast<std::size_t>(n), t, [&](std::size_t i, int w) { fn(*sims[w], i); }, 64);
  }

  // One value per pose of an (N, dim) array: value(simulator, pose), batched as above.
  template <class T, class Fn>
  py::array_t<T> per_pose(py::handle poses, int threads, Fn&& value) const;
};

template <class T, class Fn>
py::array_t<T> PySimulator::per_pose(py::handle poses, int threads, Fn&& value) const {
  const Rows p = pose_rows(scene, poses);
  py::array_t<T> out(p.n);
  T* o = out.mutable_data();
  batch(p.n, threads, [&](cmdp::Simulator& sim, std::size_t i) {
    cmdp::Pose q;
    for (int k = 0; k < space().dim(); ++k) q[k] = p.row(i)[k];
    o[i] = value(sim, q);
  });
  return out;
}

std::shared_ptr<PySimulator> make_simulator(const cmdp::Scene& scene, const py::object& perturb,
                                            bool analytic_free_space) {
  const auto p = perturbation_of(perturb);
  cmdp::Scene world = cmdp::evaluation_world(scene, p);
  cmdp::EngineOptions def;
  def.analytic_free_space = analytic_free_space;
  auto engine = cmdp::make_engine(world, def);
  return std::make_shared<PySimulator>(std::move(world), std::move(engine));
}

struct PyTrialNoise {
  std::shared_ptr<PySimulator> sim;  // owns the noise model
  cmdp::TrialNoise noise;
};

// ---- the controller -----------------------------------------------------------------------------

struct PyController {
  std::shared_ptr<PyPlan> plan;
  std::unique_ptr<cmdp::Controller> controller;
};

// ---- scenes -------------------------------------------------------------------------------------

py::dict region_dict(const cmdp::StateSpace& space, const cmdp::Region& r) {
  py::array_t<double> lo(r.dim), hi(r.dim);
  for (int i = 0; i < r.dim; ++i) {
    lo.mutable_data()[i] = r.axis[i].lo;
    hi.mutable_data()[i] = r.axis[i].hi;
  }
  py::dict d("name"_a = r.name, "lo"_a = lo, "hi"_a = hi);
  py::list axes;
  for (int i = 0; i < space.dim(); ++i) axes.append(space.axis_name(i));
  d["axes"] = axes;
  return d;
}

// The scene's parts of one kind, empty where its space holds the other (Scene.body of an SE3 scene is []).
template <class P>
const P& parts_or_none(const cmdp::Scene& s) {
  static const P none;
  const P* p = std::get_if<P>(&s.parts);
  return p ? *p : none;
}
const cmdp::PlanarParts& planar(const cmdp::Scene& s) { return parts_or_none<cmdp::PlanarParts>(s); }
const cmdp::SolidParts& solid(const cmdp::Scene& s) { return parts_or_none<cmdp::SolidParts>(s); }

py::list polygons(const std::vector<cmdp::Polygon>& polys) {
  py::list out;
  for (const auto& poly : polys) {
    py::array_t<double> a({static_cast<py::ssize_t>(poly.size()), py::ssize_t{2}});
    for (std::size_t i = 0; i < poly.size(); ++i) {
      a.mutable_at(i, 0) = poly[i].x;
      a.mutable_at(i, 1) = poly[i].y;
    }
    out.append(a);
  }
  return out;
}

py::list solids(const std::vector<cmdp::Solid>& list) {
  py::list out;
  for (const auto& solid : list) {
    py::array_t<double> a({static_cast<py::ssize_t>(solid.size()), py::ssize_t{3}});
    for (std::size_t i = 0; i < solid.size(); ++i) {
      a.mutable_at(i, 0) = solid[i].x;
      a.mutable_at(i, 1) = solid[i].y;
      a.mutable_at(i, 2) = solid[i].z;
    }
    out.append(a);
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(_cmdp, m) {
  m.doc() = "cmdp: near-optimal compliant manipulation plans (docs/python.md)";

  static py::exception<cmdp::BuildInterrupted> interrupted(m, "Interrupted", PyExc_KeyboardInterrupt);
  g_interrupted = interrupted.ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const cmdp::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const cmdp::BuildInterrupted& e) {
      PyErr_SetString(g_interrupted, e.what());
    }
  });

  m.def("builtin_scenes", [] {
    std::vector<std::string> names;
    for (const auto& b : cmdp::builtin_scenes()) names.push_back(b.name);
    return names;
  }, "The names of the built-in scenes.");

  // ---- Scene
  py::class_<cmdp::Scene, std::shared_ptr<cmdp::Scene>>(m, "Scene",
      "A scene: body, obstacles, workspace, goal and start regions, physics, noise and task.")
      .def(py::init([](const std::string& name_or_path) { return cmdp::load_scene(name_or_path); }), "name_or_path"_a,
           "A built-in scene by name, or a YAML scene file (ValueError with FILE:LINE for a bad one).")
      .def_static("from_yaml", [](const std::string& text, const std::string& source) { return cmdp::parse_scene(text, source); },
                  "text"_a, "source"_a = "<string>", "A scene from YAML text; `source` names it in error messages.")
      .def_readonly("name", &cmdp::Scene::name)
      .def_readonly("description", &cmdp::Scene::description)
      .def_readonly("source", &cmdp::Scene::source)
      .def_readonly("text", &cmdp::Scene::text)
      .def_property_readonly("space", [](const cmdp::Scene& s) { return s.space->name(); })
      .def_property_readonly("dim", [](const cmdp::Scene& s) { return s.space->dim(); })
      .def_property_readonly("axes", [](const cmdp::Scene& s) {
        std::vector<std::string> a;
        for (int i = 0; i < s.space->dim(); ++i) a.push_back(s.space->axis_name(i));
        return a;
      })
      .def_property_readonly("twist_axes", [](const cmdp::Scene& s) {
        std::vector<std::string> a;
        for (int i = 0; i < s.space->twist_dim(); ++i) a.push_back(s.space->twist_name(i));
        return a;
      })
      .def_property_readonly("body", [](const cmdp::Scene& s) { return polygons(planar(s).body); },
                             "The body's convex polygons in its frame (origin: the grasp pivot), (n, 2) arrays.")
      .def_property_readonly("obstacles", [](const cmdp::Scene& s) { return polygons(planar(s).obstacles); },
                             "The obstacles' convex polygons in the world frame, (n, 2) arrays.")
      .def_property_readonly("body_solids", [](const cmdp::Scene& s) { return solids(solid(s).body); },
                             "SE3: the body's convex solids (their points, (n, 3) arrays) in its frame.")
      .def_property_readonly("obstacle_solids", [](const cmdp::Scene& s) { return solids(solid(s).obstacles); },
                             "SE3: the obstacles' convex solids (their points, (n, 3) arrays).")
      .def_property_readonly("workspace", [](const cmdp::Scene& s) { return region_dict(*s.space, s.workspace); })
      .def_property_readonly("start", [](const cmdp::Scene& s) { return region_dict(*s.space, s.start); })
      .def_property_readonly("goals", [](const cmdp::Scene& s) {
        py::list out;
        for (const auto& g : s.goals) out.append(region_dict(*s.space, g));
        return out;
      })
      .def_property_readonly("friction", [](const cmdp::Scene& s) { return s.physics.friction; })
      .def_property_readonly("dt", [](const cmdp::Scene& s) { return s.physics.dt; })
      .def_property_readonly("substeps", [](const cmdp::Scene& s) { return s.physics.substeps; })
      .def_property_readonly("noise", [](const cmdp::Scene& s) { return json_to_python(cmdp::noise_json(s.noise)); })
      .def_property_readonly("robust", [](const cmdp::Scene& s) { return json_to_python(cmdp::to_json(s.robust)); })
      .def_property_readonly("localize", [](const cmdp::Scene& s) {
        if (s.localize.empty()) return json_to_python(nlohmann::json::object());
        return json_to_python(cmdp::to_json(s.localize, cmdp::localization_grid(s, s.localize, s.source).size()));
      }, "Where the executor looks for the fixture: {'shift_x': [lo, hi], ..., 'step': s, 'candidates': n}, or {}.")
      .def_readonly("gamma", &cmdp::Scene::gamma)
      .def_readonly("step_budget", &cmdp::Scene::step_budget)
      .def("goal_index", [](const cmdp::Scene& s, py::handle pose) { return s.goal_index(to_pose(s, pose)); },
           "pose"_a, "Index of the first goal region holding the pose, or -1.")
      .def("collides", [](const cmdp::Scene& s, py::handle pose) { return cmdp::collides(s, to_pose(s, pose)); },
           "pose"_a, "The true body shapes overlap an obstacle at the pose.")
      .def("__repr__", [](const cmdp::Scene& s) { return "<cmdp.Scene '" + s.name + "' from " + s.source + ">"; });

  // ---- Simulator
  py::class_<PyTrialNoise>(m, "TrialNoise", "One evaluation trial's noise, drawn as `cmdp evaluate` draws it.")
      .def("sample", [](const PyTrialNoise& t, int step, py::handle pose, py::handle command) {
        const cmdp::StateSpace& sp = t.sim->space();
        if (step < 1) throw cmdp::InputError("cmdp", 0, "step counts from 1 (the first command)");
        return from_twist(sp, t.noise.sample(step, to_pose(t.sim->scene, pose), to_twist(sp, command)));
      }, "step"_a, "pose"_a, "command"_a, "The noise added to `command` at `pose` in step `step` (1-based).");

  py::class_<PySimulator, std::shared_ptr<PySimulator>>(m, "Simulator",
      "The scene's physics (Box2D): quasi-static compliant motion under Coulomb friction.")
      .def(py::init(&make_simulator), "scene"_a, "perturb"_a = py::none(), "analytic_free_space"_a = true,
           "A simulator of `scene`, or of it changed by `perturb` (the keys of cmdp evaluate --perturb).")
      .def_property_readonly("scene", [](const PySimulator& s) { return s.scene; })
      .def("propagate", [](PySimulator& s, py::handle pose, py::handle command, py::handle noise, const py::object& dt) {
        cmdp::Twist w;
        if (!noise.is_none()) w = to_twist(s.space(), noise, "noise");
        return from_pose(s.space(), s.sim->propagate(to_pose(s.scene, pose), to_twist(s.space(), command), w, s.dt_or(dt)));
      }, "pose"_a, "command"_a, "noise"_a = py::none(), "dt"_a = py::none(),
         "One step: the pose after following command + noise for dt (the scene's by default).")
      .def("propagate_batch", [](PySimulator& s, py::handle poses, py::handle commands, py::handle noises,
                                 const py::object& dt, int threads) {
        const cmdp::StateSpace& sp = s.space();
        const Rows p = pose_rows(s.scene, poses);
        const Rows c = rows_of(commands, sp.twist_dim(), "commands", p.n, true);
        const bool has_noise = !noises.is_none();
        const Rows w = has_noise ? rows_of(noises, sp.twist_dim(), "noises", p.n, true) : Rows{};
        const double step = s.dt_or(dt);
        py::array_t<double> out({p.n, static_cast<py::ssize_t>(sp.dim())});
        double* o = out.mutable_data();
        const int d = sp.dim(), td = sp.twist_dim();
        s.batch(p.n, threads, [&](cmdp::Simulator& sim, std::size_t i) {
          cmdp::Pose q;
          cmdp::Twist u, n;
          for (int k = 0; k < d; ++k) q[k] = p.row(i)[k];
          for (int k = 0; k < td; ++k) u[k] = c.row(i)[k];
          if (has_noise)
            for (int k = 0; k < td; ++k) n[k] = w.row(i)[k];
          const cmdp::Pose r = sim.propagate(q, u, n, step);
          for (int k = 0; k < d; ++k) o[i * d + k] = r[k];
        });
        return out;
      }, "poses"_a, "commands"_a, "noises"_a = py::none(), "dt"_a = py::none(), "threads"_a = 1,
         "propagate over N poses ((N, dim) arrays; one command or noise row is used for all), "
         "without the GIL, on `threads` threads (0: all cores).")
      .def("is_valid", [](PySimulator& s, py::handle pose) { return s.sim->is_valid(to_pose(s.scene, pose)); }, "pose"_a)
      .def("is_valid_batch", [](PySimulator& s, py::handle poses, int threads) {
        return s.per_pose<bool>(poses, threads, [](cmdp::Simulator& sim, const cmdp::Pose& q) { return sim.is_valid(q); });
      }, "poses"_a, "threads"_a = 1)
      .def("clearance", [](PySimulator& s, py::handle pose) { return s.sim->clearance(to_pose(s.scene, pose)); }, "pose"_a,
           "Signed gap between the engine's contact surfaces: > 0 free, <= 0 touching.")
      .def("clearance_batch", [](PySimulator& s, py::handle poses, int threads) {
        return s.per_pose<double>(poses, threads, [](cmdp::Simulator& sim, const cmdp::Pose& q) { return sim.clearance(q); });
      }, "poses"_a, "threads"_a = 1)
      .def("coerce", [](PySimulator& s, py::handle pose, int max_iterations) {
        if (max_iterations < 0) throw cmdp::InputError("cmdp", 0, "max_iterations must not be negative");
        const cmdp::CoerceResult r = s.sim->coerce(to_pose(s.scene, pose), max_iterations);
        return py::make_tuple(from_pose(s.space(), r.pose), r.ok, r.iterations);
      }, "pose"_a, "max_iterations"_a = 100, "Zero-command steps until valid: (pose, ok, iterations).")
      .def("coerce_batch", [](PySimulator& s, py::handle poses, int max_iterations, int threads) {
        if (max_iterations < 0) throw cmdp::InputError("cmdp", 0, "max_iterations must not be negative");
        const int d = s.space().dim();
        const Rows p = pose_rows(s.scene, poses);
        py::array_t<double> out({p.n, static_cast<py::ssize_t>(d)});
        py::array_t<bool> ok(p.n);
        py::array_t<int> its(p.n);
        double* o = out.mutable_data();
        bool* k_ok = ok.mutable_data();
        int* k_its = its.mutable_data();
        s.batch(p.n, threads, [&](cmdp::Simulator& sim, std::size_t i) {
          cmdp::Pose q;
          for (int k = 0; k < d; ++k) q[k] = p.row(i)[k];
          const cmdp::CoerceResult r = sim.coerce(q, max_iterations);
          for (int k = 0; k < d; ++k) o[i * d + k] = r.pose[k];
          k_ok[i] = r.ok;
          k_its[i] = r.iterations;
        });
        return py::make_tuple(out, ok, its);
      }, "poses"_a, "max_iterations"_a = 100, "threads"_a = 1)
      .def("start_pose", [](PySimulator& s, std::uint64_t seed, std::uint64_t trial) {
        return from_pose(s.space(), cmdp::start_pose(s.scene, *s.sim, seed, trial));
      }, "seed"_a, "trial"_a, "Evaluation trial `trial`'s start pose, as cmdp evaluate draws it.")
      .def("trial_noise", [](const std::shared_ptr<PySimulator>& s, std::uint64_t seed, std::uint64_t trial) {
        return PyTrialNoise{s, cmdp::TrialNoise(*s->noise, seed, trial)};
      }, "seed"_a, "trial"_a, "Evaluation trial `trial`'s noise, as cmdp evaluate draws it.")
      .def_property_readonly("calls", [](const PySimulator& s) { return s.sim->stats().calls; },
                             "Single-pose propagate and coercion steps so far (batches not counted).");

  // ---- Plan
  py::class_<PyPlan, std::shared_ptr<PyPlan>>(m, "Plan", "A solved plan: states, actions, transitions, values, policy.")
      .def_static("load", &load_plan, "path"_a, "A complete plan file (ValueError naming the file otherwise).")
      .def("save", [](PyPlan& p, const std::string& path) {
        if (!cmdp::builds_transitions(p.plan().method))
          throw cmdp::InputError(path, 0, "only full and composite plans are written to plan files");
        cmdp::check_output_directory(path);
        cmdp::check_plan_output(path);
        py::gil_scoped_release release;
        cmdp::write_plan_file(path, p.art.scene, p.art.engine, p.art.options, p.plan(), p.art.provenance);
        p.file = path;
      }, "path"_a, "Writes the plan file (atomically: PATH.tmp, then renamed).")
      .def_property_readonly("file", [](const PyPlan& p) { return p.file; })
      .def_property_readonly("method", [](const PyPlan& p) { return std::string(cmdp::to_string(p.plan().method)); })
      .def_property_readonly("scene", [](const PyPlan& p) { return p.art.scene; })
      .def_property_readonly("digest", [](const PyPlan& p) { return p.art.digest; },
                             "transitions_digest: equal for equal transition functions.")
      .def_property_readonly("parameters", [](const PyPlan& p) {
        return json_to_python(cmdp::parameters_json(p.art.options, p.plan().method));
      })
      .def_property_readonly("states", [](py::object self) {
        const cmdp::Mdp& m = self.cast<PyPlan&>().mdp();
        return view(m.states.empty() ? nullptr : m.states[0].q,
                    {static_cast<py::ssize_t>(m.states.size()), m.state_dim},
                    {static_cast<py::ssize_t>(sizeof(cmdp::Pose)), static_cast<py::ssize_t>(sizeof(double))}, self);
      }, "(S, dim) float64, read-only, no copy.")
      .def_property_readonly("actions", [](py::object self) {
        const cmdp::Mdp& m = self.cast<PyPlan&>().mdp();
        return view(m.actions.empty() ? nullptr : m.actions[0].v,
                    {static_cast<py::ssize_t>(m.actions.size()), m.action_dim},
                    {static_cast<py::ssize_t>(sizeof(cmdp::Twist)), static_cast<py::ssize_t>(sizeof(double))}, self);
      }, "(A, twist dim) float64: the primitive commands, read-only, no copy.")
      .def_property_readonly("goal", [](const PyPlan& p) { return py::array_t<std::int32_t>(p.mdp().goal.size(), p.mdp().goal.data()); },
                             "(S,) int32: goal region per state, -1 for none (a copy: resolve changes it).")
      .def_property_readonly("values", [](const PyPlan& p) {
        const std::vector<double> v = cmdp::state_values(p.plan());
        return py::array_t<double>(v.size(), v.data());
      }, "(S,) float64: each state's value (a copy: resolve changes it).")
      .def_property_readonly("policy", [](const PyPlan& p) {
        const auto& pol = p.plan().solution.policy;
        return py::array_t<std::int64_t>(pol.size(), pol.data());
      }, "(S,) int64: each state's best row (an index of transitions' rows), -1 for none (a copy).")
      .def_property_readonly("transitions", [](py::object self) {
        const cmdp::Mdp& m = self.cast<PyPlan&>().mdp();
        py::dict d;
        d["state_rows"] = view(m.state_rows, self);
        d["row_action"] = view(m.row_action, self);
        d["row_outcomes"] = view(m.row_outcomes, self);
        d["next"] = view(m.next, self);
        d["prob"] = view(m.prob, self);
        d["tau"] = view(m.tau, self);
        d["option_target"] = view(m.option_target, self);
        return d;
      }, "The CSR arrays (read-only, no copy): state s owns rows state_rows[s]:state_rows[s+1]; row r has "
         "outcomes row_outcomes[r]:row_outcomes[r+1] (next state, probability, steps tau); row_action[r] >= 0 "
         "is a primitive action, -(k+1) the option towards state option_target[k].")
      .def("resolve", [](PyPlan& p, const std::string& goal, int threads) {
        cmdp::json out;
        {
          py::gil_scoped_release release;
          out = cmdp::resolve_plan(p.art, goal, threads);
        }
        return json_to_python(out);
      }, "goal"_a, "threads"_a = 0,
         "Solves the stored transitions for another goal (a goal region of the scene by name, or "
         "'x0,x1,y0,y1,theta0,theta1'), in place; returns what cmdp resolve --json reports.")
      .def("evaluate", [](const PyPlan& p, int trials, const py::object& seed, int threads, const py::object& perturb,
                          const py::object& localize, const std::string& engine) {
        cmdp::EvaluateRequest a;
        a.engine = engine;
        a.file = p.file;
        a.trials = trials;
        if (!seed.is_none()) a.seed = seed.cast<std::uint64_t>();
        a.threads = threads;
        a.perturb = items_of(perturb, "perturb");
        if (!localize.is_none()) a.localize = localize_items(localize);
        cmdp::RunReport r;
        {
          py::gil_scoped_release release;
          r = cmdp::evaluate_plan(p.art, a);
        }
        return json_to_python(cmdp::to_json(r));
      }, "trials"_a = 500, "seed"_a = py::none(), "threads"_a = 0, "perturb"_a = py::none(), "localize"_a = py::none(),
         "engine"_a = "",
         "Rolls the plan out in the simulator: the dictionary `cmdp evaluate --json` prints. localize= in place of "
         "the plan's localization ({'shift_x': (lo, hi), 'step': s}; {}: none); engine= runs the trials in another "
         "registered engine for the scene's space (default: the plan's).")
      .def("rollout", [](const PyPlan& p, std::uint64_t trial, const py::object& seed, const py::object& perturb,
                         const py::object& localize) {
        cmdp::Scene believed = p.art.scene;
        if (!localize.is_none()) cmdp::set_localization(believed, localize_items(localize), "localize");
        const cmdp::Scene& scene = believed;
        const auto pert = perturbation_of(perturb);
        const cmdp::Scene world = cmdp::evaluation_world(scene, pert);
        const auto world_engine = cmdp::make_engine(world, p.art.engine, "plan");
        const auto sim = world_engine->make_simulator();
        const auto noise = cmdp::make_noise_model(world);
        const auto controller = cmdp::make_executor(scene, *p.engine, p.plan());
        std::vector<cmdp::Pose> path;
        const std::uint64_t s = seed.is_none() ? p.art.options.seed : seed.cast<std::uint64_t>();
        cmdp::TrialResult r;
        {
          py::gil_scoped_release release;
          r = cmdp::rollout(world, *noise, *controller, *sim, s, trial, &path);
        }
        const int d = scene.space->dim();
        py::array_t<double> a({static_cast<py::ssize_t>(path.size()), static_cast<py::ssize_t>(d)});
        for (std::size_t i = 0; i < path.size(); ++i)
          for (int k = 0; k < d; ++k) a.mutable_at(i, k) = path[i][k];
        return py::dict("path"_a = a, "success"_a = r.success, "steps"_a = r.steps, "goal"_a = r.goal);
      }, "trial"_a = 0, "seed"_a = py::none(), "perturb"_a = py::none(), "localize"_a = py::none(),
         "Evaluation trial `trial` as cmdp evaluate runs it: its poses from the start, success, steps, goal "
         "(localize= as evaluate's).")
      .def("simulator", [](const PyPlan& p, const py::object& perturb) {
        const auto pert = perturbation_of(perturb);
        cmdp::Scene world = cmdp::evaluation_world(p.art.scene, pert);
        auto engine = cmdp::make_engine(world, p.art.engine, "plan");
        return std::make_shared<PySimulator>(std::move(world), std::move(engine));
      }, "perturb"_a = py::none(), "A simulator of the plan's scene with the plan's engine settings (as evaluate runs).")
      .def("report", [](const PyPlan& p) {
        cmdp::RunReport r = cmdp::plan_report(p.art.scene, *p.engine, p.plan().method, p.art.options, &p.plan());
        r.threads = p.art.provenance.threads;
        r.plan_file = p.file;
        return json_to_python(cmdp::to_json(r));
      }, "What cmdp plan --json reports: sizes, timing, simulator calls, solver status.")
      .def("describe", [](const PyPlan& p) { return json_to_python(cmdp::describe_plan(p.art, p.file)); },
           "What cmdp info --json prints of the plan: counts, parameters, engine, goals, noise, provenance, "
           "digest (file and file_bytes only for a plan on disk).")
      .def("__repr__", [](const PyPlan& p) {
        return "<cmdp.Plan " + std::string(cmdp::to_string(p.plan().method)) + " '" + p.art.scene.name + "', " +
               std::to_string(p.mdp().num_states()) + " states>";
      });

  m.def("plan", &make_plan, "scene"_a, "method"_a = "composite", py::kw_only(), "output"_a = py::none(),
        "threads"_a = 0, "progress"_a = py::none(), "robust"_a = py::none(), "localize"_a = py::none(),
        "engine_only"_a = false, "engine"_a = "",
        "Plans `scene` with `method` (full, composite, sarsa) and the parameters of cmdp plan by their "
        "registry names (samples=..., samples_per_action=..., depth=...). output=PATH writes the plan file as "
        "the build goes, resumably (Ctrl-C raises cmdp.Interrupted with every completed chunk saved); "
        "progress(label, done, total) is called from this thread about every 0.1 s; robust={'shift_x': (lo, hi), ...} "
        "plans over a spread of worlds; localize={'shift_x': (lo, hi), 'step': s} makes its executors find the fixture by touch; "
        "engine='bullet' names the physics engine (default: the scene's, else its space's).");
  m.def("resume", &resume_plan, "path"_a, py::kw_only(), "threads"_a = 0, "progress"_a = py::none(),
        "Finishes an interrupted build (as cmdp plan --resume) and returns the plan; a complete file is loaded.");

  // ---- Controller
  py::class_<PyController>(m, "Controller",
      "The executor of a plan for a control loop: a measured pose in, a unit command out.")
      .def(py::init([](std::shared_ptr<PyPlan> plan) {
        auto c = cmdp::make_executor(plan->art.scene, *plan->engine, plan->plan());
        return PyController{std::move(plan), std::move(c)};
      }), "plan"_a)
      .def("reset", [](PyController& c, py::handle pose) {
        if (!pose.is_none()) to_pose(c.plan->art.scene, pose);  // checked like act's
        c.controller->reset();
      }, "pose"_a = py::none(),
         "A new execution (forgets a feedback flight in progress); a pose given is checked like act's.")
      .def("act", [](PyController& c, py::handle pose) {
        const cmdp::StateSpace& sp = *c.plan->art.scene.space;
        return from_twist(sp, c.controller->act(to_pose(c.plan->art.scene, pose)));
      }, "pose"_a, "The command for the body measured at `pose` (unit twist, for the plan's dt).")
      .def_property_readonly("searches", [](const PyController& c) { return c.controller->searches(); },
                             "Feedback-target searches so far (composite plans).");
}
