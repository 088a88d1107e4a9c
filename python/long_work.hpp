#pragma once
// Long work from Python: planning in a worker thread while the Python thread stays responsive.
#include <pybind11/pybind11.h>

#include <atomic>
#include <functional>
#include <string>

namespace cmdp_py {

namespace py = pybind11;

// cmdp.Interrupted (a KeyboardInterrupt), made by the module.
extern PyObject* g_interrupted;

// Runs `work` in a thread of its own while this (the Python) thread waits without the GIL, checks
// for signals (Ctrl-C) and calls `progress(label, done, total)` every 0.1 s with the newest count.
// A signal or an exception of `progress` sets `stop` (the transition build ends at its next chunk,
// having saved every completed one) and is raised once the work has ended; `interrupted` says
// what a Ctrl-C that stopped the build saved (raised as cmdp.Interrupted). One at a time.
void run_long(const std::function<void()>& work, const py::object& progress, std::atomic<bool>& stop,
              const std::string& interrupted);

}  // namespace cmdp_py
