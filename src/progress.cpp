#include "cmdp/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace cmdp {
namespace {
std::atomic<const ProgressObserver*> g_observer{nullptr};
}  // namespace

ProgressObserver::ProgressObserver(Callback callback) : callback_(std::move(callback)) { g_observer.store(this); }
ProgressObserver::~ProgressObserver() { g_observer.store(nullptr); }
const ProgressObserver* ProgressObserver::current() { return g_observer.load(); }

Progress::Progress(std::string label, std::uint64_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled), observer_(ProgressObserver::current()) {
  start_ = last_draw_ = std::chrono::steady_clock::now();
}

Progress::~Progress() { finish(); }

bool Progress::wanted(bool quiet) { return !quiet && isatty(STDERR_FILENO); }

void Progress::tick(std::uint64_t n) {
  done_.fetch_add(n, std::memory_order_relaxed);
  if (!enabled_ && !observer_) return;
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  report(false);
}

void Progress::finish() {
  if ((!enabled_ && !observer_) || finished_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  finished_ = true;
  report(true);
  if (enabled_) std::fputc('\n', stderr);
}

void Progress::report(bool final) {
  if (enabled_) draw(final);
  if (observer_) observer_->notify(label_, final ? total_ : std::min(done_.load(), total_), total_);
}

void Progress::draw(bool final) {
  const std::uint64_t done = final ? total_ : std::min(done_.load(), total_);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
  constexpr int kWidth = 30;
  const int filled = total_ ? static_cast<int>(kWidth * done / total_) : kWidth;
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kWidth] = '\0';
  std::fprintf(stderr, "\r%-12s [%s] %llu/%llu  %.0f/s  %s %.1fs   ", label_.c_str(), bar,
               static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_), rate,
               final ? "took" : "eta", final ? elapsed : eta);
  std::fflush(stderr);
}

}  // namespace cmdp
