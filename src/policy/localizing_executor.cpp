#include "cmdp/policy/localizing_executor.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>

namespace cmdp {

// One thread that runs one job at a time: post() hands it over, wait() returns when it is done
// (rethrowing what it threw).
class LocalizingExecutor::Worker {
 public:
  Worker() : thread_([this] { loop(); }) {}
  ~Worker() {
    {
      std::lock_guard<std::mutex> lock(m_);
      quit_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void post(std::function<void()> job) {
    wait();
    std::lock_guard<std::mutex> lock(m_);
    job_ = std::move(job);
    busy_ = true;
    cv_.notify_all();
  }
  void wait() {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait(lock, [this] { return !busy_; });
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> lock(m_);
    for (;;) {
      cv_.wait(lock, [this] { return quit_ || job_; });
      if (quit_) return;
      std::function<void()> job = std::move(job_);
      job_ = nullptr;
      lock.unlock();
      try {
        job();
      } catch (...) {
        lock.lock();
        error_ = std::current_exception();
        lock.unlock();
      }
      lock.lock();
      busy_ = false;
      cv_.notify_all();
    }
  }
  std::mutex m_;
  std::condition_variable cv_;
  std::function<void()> job_;
  bool busy_ = false, quit_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: started once the rest is made
};

namespace {

// How far apart two fixtures are as the body feels them: a turn counts by the body's radius.
double offset_distance2(const FixtureCandidate& a, const FixtureCandidate& b, double radius) {
  const double dx = a.dx - b.dx, dy = a.dy - b.dy, da = (a.angle - b.angle) * radius;
  return dx * dx + dy * dy + da * da;
}

// The candidate nearest `to` among those `eligible` says, the lower index on a tie.
template <class Eligible>
std::size_t nearest(const std::vector<FixtureCandidate>& candidates, const FixtureCandidate& to, double radius,
                    Eligible eligible, std::size_t otherwise) {
  double best = std::numeric_limits<double>::infinity();
  std::size_t pick = otherwise;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (!eligible(i)) continue;
    const double d = offset_distance2(candidates[i], to, radius);
    if (d < best) best = d, pick = i;
  }
  return pick;
}

}  // namespace

LocalizingExecutor::LocalizingExecutor(const Scene& scene, const Engine& engine, std::unique_ptr<Controller> inner)
    : scene_(scene), inner_(std::move(inner)), sim_(engine.make_simulator()), noise_(make_noise_model(scene)),
      candidates_(localization_grid(scene, scene.localize, scene.source)) {
  if (candidates_.empty()) throw std::invalid_argument("LocalizingExecutor: the scene has no localize block");
  // The scene's own fixture, or the candidate nearest it, is where the belief starts.
  nominal_ = nearest(candidates_, FixtureCandidate{}, scene.body_radius(), [](std::size_t) { return true; }, 0);
  nuisance_.friction = scene.robust.friction;
  nuisance_.sigma = scene.robust.sigma;
  kernel_ = noise_->scale() * scene.physics.dt;
  if (!(kernel_ > 0.0)) kernel_ = 1e-3 * scene.body_radius();  // noise-free: outcomes must match closely
  reset();
}

LocalizingExecutor::~LocalizingExecutor() = default;

void LocalizingExecutor::run_ahead(bool on) {
  settle();
  pending_ = false;
  if (on && !worker_) worker_ = std::make_unique<Worker>();
  if (!on) worker_.reset();
}

void LocalizingExecutor::settle() {
  if (worker_) worker_->wait();
}

void LocalizingExecutor::reset() {
  settle();
  pending_ = false;
  inner_->reset();
  log_w_.assign(candidates_.size(), 0.0);
  current_ = nominal_;
  has_last_ = false;
  updates_ = 0;
}

void LocalizingExecutor::simulate() {
  // The same noise and nuisance (friction, noise size from the plan's robust spread) for every
  // candidate: only where the fixture is differs.
  Twist draws[kOutcomes];
  double friction[kOutcomes];
  for (int k = 0; k < kOutcomes; ++k) {
    CounterRng rng(0, Stream::Localization, updates_, static_cast<std::uint64_t>(k));
    const World w = draw_world(scene_, nuisance_, rng);
    draws[k] = noise_->sample(last_pose_, last_command_, rng);
    for (int i = 0; i < kMaxCoords; ++i) draws[k][i] *= w.noise_scale;
    friction[k] = w.friction;
  }
  outcomes_.resize(candidates_.size() * kOutcomes);
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    if (!simulate_[i]) continue;
    // sim_ is this executor's alone: each call below sets the world it runs in.
    World world = candidates_[i].world;
    for (int k = 0; k < kOutcomes; ++k) {
      world.friction = friction[k];
      sim_->set_world(world);
      outcomes_[i * kOutcomes + static_cast<std::size_t>(k)] = sim_->propagate(last_pose_, last_command_, draws[k], scene_.physics.dt);
    }
  }
}

void LocalizingExecutor::update(const Pose& measured) {
  const StateSpace& space = *scene_.space;
  if (pending_) worker_->wait();  // it simulated every candidate not dropped; sim_ is free again
  // A body overlapping a candidate's fixture rules it out, unsimulated.
  std::vector<char> valid(candidates_.size(), 0);
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    if (!std::isfinite(log_w_[i])) continue;  // dropped
    sim_->set_world(candidates_[i].world);
    valid[i] = sim_->is_valid(measured);
  }
  if (pending_) {
    pending_ = false;
  } else {
    simulate_ = valid;
    simulate();
  }
  ++updates_;
  const double inv2h2 = 1.0 / (2.0 * kernel_ * kernel_);
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    if (!std::isfinite(log_w_[i])) continue;
    double mean = 0.0;
    for (int k = 0; valid[i] && k < kOutcomes; ++k) {
      const double d = space.distance(outcomes_[i * kOutcomes + static_cast<std::size_t>(k)], measured);
      mean += std::exp(-d * d * inv2h2) / kOutcomes;
    }
    log_w_[i] += std::log(mean + kFloor);
    top = std::max(top, log_w_[i]);
  }
  for (double& w : log_w_) {
    w -= top;
    if (w < -kDropped) w = -std::numeric_limits<double>::infinity();
  }
  if (log_w_[current_] >= 0.0) return;  // still among the most likely: keep it
  current_ = nearest(candidates_, candidates_[current_], scene_.body_radius(),
                     [&](std::size_t i) { return log_w_[i] >= 0.0; }, current_);
}

Twist LocalizingExecutor::act(const Pose& pose) {
  if (has_last_) update(pose);
  const World& world = candidates_[current_].world;
  const Twist u = from_fixture_frame(scene_, world, inner_->act(to_fixture_frame(scene_, world, pose)));
  last_pose_ = pose;
  last_command_ = u;
  has_last_ = true;
  if (worker_) {  // the next update's outcomes, while the robot moves: every candidate not dropped
    simulate_.assign(candidates_.size(), 0);
    for (std::size_t i = 0; i < candidates_.size(); ++i) simulate_[i] = std::isfinite(log_w_[i]);
    pending_ = true;
    worker_->post([this] { simulate(); });
  }
  return u;
}

}  // namespace cmdp
