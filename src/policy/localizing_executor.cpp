#include "cmdp/policy/localizing_executor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace cmdp {

LocalizingExecutor::LocalizingExecutor(const Scene& scene, const Engine& engine, std::unique_ptr<Controller> inner)
    : scene_(scene), inner_(std::move(inner)), sim_(engine.make_simulator()), noise_(make_noise_model(scene)),
      candidates_(localization_grid(scene, scene.localize, scene.source)) {
  if (candidates_.empty()) throw std::invalid_argument("LocalizingExecutor: the scene has no localize block");
  // The scene's own fixture, or the candidate nearest it, is where the belief starts.
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    const FixtureCandidate& c = candidates_[i];
    const double d = c.dx * c.dx + c.dy * c.dy + c.angle * c.angle;
    if (d < best) best = d, nominal_ = i;
  }
  nuisance_.friction = scene.robust.friction;
  nuisance_.sigma = scene.robust.sigma;
  kernel_ = noise_->scale() * scene.physics.dt;
  if (!(kernel_ > 0.0)) kernel_ = 1e-3 * scene.body_radius();  // noise-free: outcomes must match closely
  reset();
}

void LocalizingExecutor::reset() {
  inner_->reset();
  log_w_.assign(candidates_.size(), 0.0);
  current_ = nominal_;
  has_last_ = false;
  updates_ = 0;
}

void LocalizingExecutor::update(const Pose& measured) {
  const StateSpace& space = *scene_.space;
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
  ++updates_;
  const double inv2h2 = 1.0 / (2.0 * kernel_ * kernel_);
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    if (!std::isfinite(log_w_[i])) continue;  // dropped
    World world = candidates_[i].world;
    double mean = 0.0;
    const bool valid = [&] {  // a body overlapping this fixture rules it out
      const WorldScope in(*sim_, world);
      return sim_->is_valid(measured);
    }();
    for (int k = 0; valid && k < kOutcomes; ++k) {
      world.friction = friction[k];
      const WorldScope in(*sim_, world);
      const double d = space.distance(sim_->propagate(last_pose_, last_command_, draws[k], scene_.physics.dt), measured);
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
  // The most likely candidate nearest the current estimate (offsets compared as the body moves:
  // a turn by its radius), the lower index on a tie.
  const FixtureCandidate& at = candidates_[current_];
  const double r = scene_.body_radius();
  double best = std::numeric_limits<double>::infinity();
  std::size_t pick = current_;
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    if (log_w_[i] < 0.0) continue;
    const FixtureCandidate& c = candidates_[i];
    const double dx = c.dx - at.dx, dy = c.dy - at.dy, da = (c.angle - at.angle) * r;
    const double d = dx * dx + dy * dy + da * da;
    if (d < best) best = d, pick = i;
  }
  current_ = pick;
}

Twist LocalizingExecutor::act(const Pose& pose) {
  if (has_last_) update(pose);
  const World& world = candidates_[current_].world;
  const Twist u = from_fixture_frame(scene_, world, inner_->act(to_fixture_frame(scene_, world, pose)));
  last_pose_ = pose;
  last_command_ = u;
  has_last_ = true;
  return u;
}

}  // namespace cmdp
