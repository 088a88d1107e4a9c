// The cmdp Python module (_cmdp): its exceptions and one binder per concept (docs/python.md). The
// bindings convert types; what they do is the library's (include/cmdp/api).
#include "cmdp/api/view.hpp"
#include "cmdp/error.hpp"
#include "cmdp/planner.hpp"
#include "cmdp/scene.hpp"
#include "long_work.hpp"
#include "plans.hpp"
#include "simulator.hpp"

namespace cmdp_py {
void bind_scene(py::module_& m);  // scene.cpp
}  // namespace cmdp_py

using namespace cmdp_py;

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
  m.def("viewer_built", &cmdp::viewer_built,
        "Whether this build has cmdp view's page script (three.js from npm at build time): Plan.view needs it.");

  bind_scene(m);
  bind_simulator(m);
  bind_plans(m);
}
