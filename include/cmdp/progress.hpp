#pragma once
// A progress bar on stderr (count, rate, ETA) for phases that can take more than a second. Silent
// when stderr is not a terminal or when disabled. Thread-safe: workers call tick(). An observer
// (ProgressObserver, e.g. the Python module's) sees every bar's count whether it is drawn or not.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

namespace cmdp {

// Told (label, done, total) at most every 100 ms per bar and once when a bar finishes, from
// whichever thread ticked: it must be quick and thread-safe. One per process at a time: made on the
// stack around the work it watches (not nested).
class ProgressObserver {
 public:
  using Callback = std::function<void(const std::string& label, std::uint64_t done, std::uint64_t total)>;
  explicit ProgressObserver(Callback callback);
  ~ProgressObserver();
  ProgressObserver(const ProgressObserver&) = delete;
  ProgressObserver& operator=(const ProgressObserver&) = delete;
  static const ProgressObserver* current();
  void notify(const std::string& label, std::uint64_t done, std::uint64_t total) const { callback_(label, done, total); }

 private:
  Callback callback_;
};

class Progress {
 public:
  Progress(std::string label, std::uint64_t total, bool enabled);
  ~Progress();
  void tick(std::uint64_t n = 1);
  void finish();
  // Whether progress is shown for a run with `quiet` set as given (stderr must be a terminal).
  static bool wanted(bool quiet);

 private:
  void draw(bool final);
  void report(bool final);  // to the terminal (if enabled) and the observer (if any)
  std::string label_;
  std::uint64_t total_;
  bool enabled_;
  const ProgressObserver* observer_;
  bool finished_ = false;
  std::atomic<std::uint64_t> done_{0};
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace cmdp
