#include "plans.hpp"

#include <atomic>
#include <cstdio>
#include <filesystem>

#include "cmdp/api/describe.hpp"
#include "cmdp/api/evaluation.hpp"
#include "cmdp/api/plan_files.hpp"
#include "cmdp/api/view.hpp"
#include "cmdp/mdp/goal_reach.hpp"
#include "cmdp/parallel.hpp"
#include "cmdp/parameters.hpp"
#include "cmdp/planner.hpp"
#include "long_work.hpp"
#include "simulator.hpp"

namespace cmdp_py {

std::vector<std::string> PyPlan::warnings() const {
  return cmdp::plan_warnings(art.scene, plan());
}

namespace {

PyObject* g_plan_warning = nullptr;

// A freshly built plan's warnings as Python warnings (cmdp.PlanWarning), as cmdp plan prints them.
std::shared_ptr<PyPlan> warned(std::shared_ptr<PyPlan> p) {
  for (const std::string& w : p->warnings())
    if (PyErr_WarnEx(g_plan_warning, w.c_str(), 2) != 0) throw py::error_already_set();
  return p;
}

std::shared_ptr<PyPlan> load_plan(const std::string& path) {
  auto p = std::make_shared<PyPlan>();
  {
    py::gil_scoped_release release;
    p->art = cmdp::read_complete_plan(path);
  }
  p->file = path;
  p->make_engine();
  return warned(p);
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
  def.source = "engine";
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
  return warned(p);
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
  return load_plan(path);  // warned there
}

}  // namespace

namespace {

// A measured pose: one number per axis, not checked for finiteness (RobotLoop makes that a fault).
cmdp::Pose measured_pose(const cmdp::Scene& scene, py::handle obj) {
  const cmdp::StateSpace& space = *scene.space;
  const Doubles a = as_doubles(obj, "pose");
  if (a.ndim() != 1 || a.shape(0) != space.dim())
    throw cmdp::InputError("cmdp", 0, "pose (" + names_of(space, false) + ") must be " + std::to_string(space.dim()) + " numbers");
  cmdp::Pose p;
  for (int i = 0; i < space.dim(); ++i) p[i] = a.data()[i];
  return p;
}

cmdp::SafetyLimits safety_limits(const py::object& obj) {
  cmdp::SafetyLimits l;
  for (const auto& [key, value] : obj.cast<py::dict>()) {
    const std::string k = py::str(key);
    if (k == "box") {
      for (py::handle axis : value) {
        const Doubles a = as_doubles(axis, "limits['box']");
        if (a.ndim() != 1 || a.shape(0) != 2) throw cmdp::InputError("cmdp", 0, "limits['box'] must be (lo, hi) pairs");
        l.box.push_back({a.data()[0], a.data()[1]});
      }
    } else {
      double* field = k == "max_speed" ? &l.max_speed
                      : k == "max_angular_speed" ? &l.max_angular_speed
                      : k == "watchdog" ? &l.watchdog
                      : k == "max_jump" ? &l.max_jump
                      : k == "max_jump_angle" ? &l.max_jump_angle
                      : nullptr;
      if (!field)
        throw cmdp::InputError("cmdp", 0, "limits has no '" + k + "' (box, max_speed, max_angular_speed, watchdog, "
                                          "max_jump, max_jump_angle)");
      *field = value.cast<double>();
    }
  }
  return l;
}

}  // namespace

void bind_plans(py::module_& m) {
  g_plan_warning = PyErr_NewException("cmdp.PlanWarning", PyExc_UserWarning, nullptr);
  m.attr("PlanWarning") = py::handle(g_plan_warning);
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
      .def_property_readonly("warnings", &PyPlan::warnings,
                             "What cmdp plan warns of (a plan without a way into the goal); [] for a sound plan.")
      .def_property_readonly("method", [](const PyPlan& p) { return std::string(cmdp::to_string(p.plan().method)); })
      .def_property_readonly("scene", [](const PyPlan& p) { return p.art.scene; })
      .def_property_readonly("digest", [](const PyPlan& p) { return p.art.digest; },
                             "transitions_digest: equal for equal transition functions.")
      .def_property_readonly("parameters", [](const PyPlan& p) {
        return json_to_python(cmdp::parameters_json(p.art.options, p.plan().method));
      })
      .def_property_readonly("sizing", [](const PyPlan& p) {
        const cmdp::Plan& plan = p.plan();
        return json_to_python(cmdp::sizing_json(plan.sizing_stopped, plan.refine_successes, plan.round_trials,
                                                p.art.options));
      }, "Adaptive sizing's outcome (refine_rounds 'auto', the composite default): rounds, stopped (why), "
         "trials, successes, estimate and its 95% interval ci, target, samples, samples_per_action; None for "
         "fixed rounds.")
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
        a.engine_source = "engine";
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
      .def("view", [](const PyPlan& p, const std::string& output, int trials, const py::object& seed, int threads,
                      const py::object& perturb, const std::string& engine, const std::string& rollouts,
                      const std::vector<std::shared_ptr<PyPlan>>& beside) {
        cmdp::ViewRequest r;
        std::vector<const cmdp::PlanArtifact*> plans = {&p.art};
        r.files = {p.file.empty() ? "plan" : p.file};
        for (const auto& other : beside) {
          plans.push_back(&other->art);
          r.files.push_back(other->file.empty() ? "plan " + std::to_string(r.files.size() + 1) : other->file);
        }
        r.trials = trials;
        if (!seed.is_none()) r.seed = seed.cast<std::uint64_t>();
        r.threads = threads;
        r.perturb = items_of(perturb, "perturb");
        r.engine = engine;
        r.shown = rollouts;
        cmdp::ViewSummary v;
        {
          py::gil_scoped_release release;
          v = cmdp::write_view(output, plans, r);
        }
        py::list parts;
        for (const auto& part : v.plans)
          parts.append(py::dict("states"_a = part.states, "options"_a = part.options, "rollouts"_a = part.rollouts,
                                "trials"_a = part.trials, "successes"_a = part.successes));
        return py::dict("file"_a = output, "bytes"_a = v.bytes, "plans"_a = parts);
      }, "output"_a, "trials"_a = 20, "seed"_a = py::none(), "threads"_a = 0, "perturb"_a = py::none(),
         "engine"_a = "", "rollouts"_a = "all", "beside"_a = std::vector<std::shared_ptr<PyPlan>>{},
         "Writes the 3D page `cmdp view` writes (one HTML file that opens from disk): this plan, and the plans "
         "`beside` it side by side under one camera, each with `trials` evaluation rollouts (rollouts='all', "
         "'failures' or 'successes' kept). Returns the page's file, size and per plan its counts.")
      .def("rollout", [](const PyPlan& p, std::uint64_t trial, const py::object& seed, const py::object& perturb,
                         const py::object& localize, const std::string& engine) {
        cmdp::Scene believed = p.art.scene;
        if (!localize.is_none()) cmdp::set_localization(believed, localize_items(localize), "localize");
        const cmdp::Scene& scene = believed;
        const auto pert = perturbation_of(perturb);
        const cmdp::Scene world = cmdp::evaluation_world(scene, pert);
        const auto world_engine = cmdp::trials_engine(world, p.art, *p.engine, engine, "engine", "plan");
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
      }, "trial"_a = 0, "seed"_a = py::none(), "perturb"_a = py::none(), "localize"_a = py::none(), "engine"_a = "",
         "Evaluation trial `trial` as cmdp evaluate runs it: its poses from the start, success, steps, goal "
         "(localize= and engine= as evaluate's).")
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

  py::class_<PyController>(m, "Controller",
      "The executor of a plan for a control loop (cmdp/policy/robot_loop.hpp): the tool measured in the robot's "
      "base frame in, the tool's twist out, both in the scene's units (as cmdp_act: translation in its units per "
      "second at physics.speed, rotation in rad/s), with safety limits on every decision.")
      .def(py::init([](std::shared_ptr<PyPlan> plan, const py::object& step_budget, const py::object& scene_in_base,
                       const py::object& pivot_in_tool, const std::string& twist_in, const py::object& limits) {
        const cmdp::Scene& scene = plan->art.scene;
        auto c = cmdp::make_executor(scene, *plan->engine, plan->plan());
        const int budget = step_budget.is_none() ? scene.step_budget : step_budget.cast<int>();
        auto loop = std::make_unique<cmdp::RobotLoop>(scene, *c, budget);
        cmdp::RobotFrames frames;
        if (!scene_in_base.is_none()) frames.scene_in_base = read_pose(scene, scene_in_base, "scene_in_base");
        if (!pivot_in_tool.is_none()) frames.pivot_in_tool = read_pose(scene, pivot_in_tool, "pivot_in_tool");
        if (twist_in != "base" && twist_in != "tool")
          throw cmdp::InputError("cmdp", 0, "twist_in must be 'base' or 'tool', got '" + twist_in + "'");
        frames.twist_in = twist_in == "tool" ? cmdp::TwistAxes::Tool : cmdp::TwistAxes::Base;
        loop->set_frames(frames);
        if (!limits.is_none()) loop->set_limits(safety_limits(limits));
        return PyController{std::move(plan), std::move(c), std::move(loop)};
      }), "plan"_a, py::kw_only(), "step_budget"_a = py::none(), "scene_in_base"_a = py::none(),
         "pivot_in_tool"_a = py::none(), "twist_in"_a = "base", "limits"_a = py::none(),
         "step_budget: decisions that act per execution (decide(); default the scene's task.step_budget, 0 none). "
         "scene_in_base: the scene's frame in the robot's base frame, pivot_in_tool: the grasp pivot in the tool frame "
         "(poses in the scene's units; default: the same frame); twist_in: 'base' or 'tool', the axes of the tool's "
         "twist. limits: {'box': [(lo, hi), ...] per length axis (the tool's position, base frame), 'max_speed', "
         "'max_angular_speed' (rad/s), 'watchdog' (s between timed measurements), 'max_jump', 'max_jump_angle' "
         "(rad, between measurements)}; a broken limit is status 'fault' until reset().")
      .def("reset", [](PyController& c, py::handle pose) {
        if (!pose.is_none()) to_planner_pose(c.plan->art.scene, pose);  // checked like act's
        c.loop->reset();
      }, "pose"_a = py::none(),
         "A new execution (forgets a feedback flight in progress, decide()'s step count, stop and fault); a pose "
         "given is checked like act's.")
      .def("decide", [](PyController& c, py::handle pose, const py::object& t) {
        const cmdp::Scene& scene = c.plan->art.scene;
        const cmdp::Pose p = measured_pose(scene, pose);
        const cmdp::Decision d = t.is_none() ? c.loop->decide(p) : c.loop->decide(p, t.cast<double>());
        return py::dict("command"_a = from_twist(*scene.space, d.command), "status"_a = cmdp::to_string(d.status),
                        "reason"_a = d.reason, "step"_a = d.step);
      }, "pose"_a, "t"_a = py::none(),
         "The decision for the tool measured at `pose` (as cmdp_act's lines): {'command': twist, 'status': 'acting' | "
         "'reached' | 'outside' | 'stuck' | 'budget_spent' | 'stopped' | 'fault', 'reason': text, 'step': the plan "
         "step}; a zero command for every status but acting. With t (seconds, not decreasing) at any loop rate: a new "
         "plan step once the plan's dt has passed, the step's command held until then. A measurement that is not "
         "finite, or goes back in time, is a fault, not an exception.")
      .def("stop", [](PyController& c) { c.loop->stop(); }, "decide() gives 'stopped' until reset().")
      .def("act", [](PyController& c, py::handle pose) {
        const cmdp::Scene& scene = c.plan->art.scene;
        return from_twist(*scene.space, c.loop->act(read_pose(scene, pose, "pose")));
      }, "pose"_a, "The command for the tool measured at `pose`, in the scene's units per second (the plan's dt); no "
                   "status and no limits (a robot calls decide()).")
      .def_property_readonly("searches", [](const PyController& c) { return c.controller->searches(); },
                             "Feedback-target searches so far (composite plans).");
}

}  // namespace cmdp_py
