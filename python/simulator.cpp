#include "simulator.hpp"

#include "cmdp/api/evaluation.hpp"
#include "cmdp/engines/engines.hpp"

namespace cmdp_py {

std::shared_ptr<PySimulator> make_simulator(const cmdp::Scene& scene, const py::object& perturb,
                                            bool analytic_free_space) {
  const auto p = perturbation_of(perturb);
  cmdp::Scene world = cmdp::evaluation_world(scene, p);
  cmdp::EngineOptions def;
  def.analytic_free_space = analytic_free_space;
  auto engine = cmdp::make_engine(world, def);
  return std::make_shared<PySimulator>(std::move(world), std::move(engine));
}

void bind_simulator(py::module_& m) {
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
}

}  // namespace cmdp_py
