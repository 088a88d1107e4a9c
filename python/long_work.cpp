#include "long_work.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "cmdp/planner.hpp"
#include "cmdp/progress.hpp"

namespace cmdp_py {

PyObject* g_interrupted = nullptr;

namespace {
std::mutex g_long_work;  // one at a time (the progress observer is the process's)
}  // namespace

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

}  // namespace cmdp_py
