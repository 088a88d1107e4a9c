#pragma once
// A progress bar on stderr (count, rate, ETA) for phases that can take more than a second. Silent
// when stderr is not a terminal or when disabled. Thread-safe: workers call tick().
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace cmdp {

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
  std::string label_;
  std::uint64_t total_;
  bool enabled_;
  bool finished_ = false;
  std::atomic<std::uint64_t> done_{0};
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace cmdp
