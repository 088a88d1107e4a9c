#include "cmdp/engines/mixed.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace cmdp {

std::vector<std::string> mixed_engine_parts(const std::string& name) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (;;) {
    const std::size_t plus = name.find('+', from);
    out.push_back(name.substr(from, plus == std::string::npos ? std::string::npos : plus - from));
    if (plus == std::string::npos) return out;
    from = plus + 1;
  }
}

namespace {

std::uint64_t mix(std::uint64_t h, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  h ^= bits + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  // splitmix64's finaliser: every input bit moves every output bit.
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  h ^= h >> 31;
  return h;
}

class MixedSimulator final : public Simulator {
 public:
  explicit MixedSimulator(std::vector<std::unique_ptr<Simulator>> sims) : sims_(std::move(sims)) {}

  Pose propagate(const Pose& pose, const Twist& command, const Twist& noise, double dt) override {
    Simulator& sim = *sims_[mixed_engine_choice(pose, command, noise, dt, int(sims_.size()))];
    const SimStats before = sim.stats();
    const Pose out = sim.propagate(pose, command, noise, dt);
    count(before, sim.stats());
    return out;
  }
  // The states are the first engine's: coercion, validity and clearance by its geometry.
  CoerceResult coerce(const Pose& pose, int max_iterations) override {
    Simulator& sim = *sims_.front();
    const SimStats before = sim.stats();
    CoerceResult out = sim.coerce(pose, max_iterations);
    count(before, sim.stats());
    return out;
  }
  bool is_valid(const Pose& pose) const override { return sims_.front()->is_valid(pose); }
  double clearance(const Pose& pose) const override { return sims_.front()->clearance(pose); }
  void set_world(const World& world) override {
    for (auto& sim : sims_) sim->set_world(world);
  }

 private:
  void count(const SimStats& before, const SimStats& after) {
    stats_.calls += after.calls - before.calls;
    stats_.engine_calls += after.engine_calls - before.engine_calls;
  }
  std::vector<std::unique_ptr<Simulator>> sims_;
};

class MixedEngine final : public Engine {
 public:
  explicit MixedEngine(std::vector<std::unique_ptr<Engine>> engines) : engines_(std::move(engines)) {
    for (const auto& e : engines_) {
      const EngineInfo part = e->info();
      info_.name += (info_.name.empty() ? "" : "+") + part.name;
      for (const auto& [key, value] : part.parameters) info_.parameters.emplace_back(part.name + "." + key, value);
    }
  }
  std::unique_ptr<Simulator> make_simulator() const override {
    std::vector<std::unique_ptr<Simulator>> sims;
    for (const auto& e : engines_) sims.push_back(e->make_simulator());
    return std::make_unique<MixedSimulator>(std::move(sims));
  }
  std::unique_ptr<GeometryChecker> make_checker() const override { return engines_.front()->make_checker(); }
  EngineInfo info() const override { return info_; }
  // Closed-form free space only if every engine takes it (else the engines would part there too).
  bool analytic_free_space() const override {
    for (const auto& e : engines_)
      if (!e->analytic_free_space()) return false;
    return true;
  }

 private:
  std::vector<std::unique_ptr<Engine>> engines_;
  EngineInfo info_;
};

}  // namespace

int mixed_engine_choice(const Pose& pose, const Twist& command, const Twist& noise, double dt, int n) {
  std::uint64_t h = mix(0x6d69786564ULL, dt);  // "mixed"
  for (double v : pose.q) h = mix(h, v);
  for (double v : command.v) h = mix(h, v);
  for (double v : noise.v) h = mix(h, v);
  return static_cast<int>(h % static_cast<std::uint64_t>(n));
}

std::unique_ptr<Engine> make_mixed_engine(std::vector<std::unique_ptr<Engine>> engines) {
  if (engines.size() < 2) throw std::invalid_argument("make_mixed_engine: needs two or more engines");
  return std::make_unique<MixedEngine>(std::move(engines));
}

}  // namespace cmdp
