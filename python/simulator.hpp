#pragma once
// cmdp.Simulator: a scene's physics for Python, single poses under the GIL and batches without it.
#include <algorithm>
#include <cmath>
#include <memory>

#include "cmdp/engine/simulator.hpp"
#include "cmdp/eval/evaluate.hpp"
#include "cmdp/noise.hpp"
#include "cmdp/parallel.hpp"
#include "convert.hpp"

namespace cmdp_py {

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

struct PyTrialNoise {
  std::shared_ptr<PySimulator> sim;  // owns the noise model
  cmdp::TrialNoise noise;
};

// A simulator of `scene`, or of it changed by `perturb`.
std::shared_ptr<PySimulator> make_simulator(const cmdp::Scene& scene, const py::object& perturb, bool analytic_free_space);

// cmdp.TrialNoise and cmdp.Simulator.
void bind_simulator(py::module_& m);

}  // namespace cmdp_py
