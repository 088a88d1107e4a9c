#pragma once
// Action noise: the executed twist is command + noise. Models may depend on the state and command.
#include <memory>
#include <vector>

#include "cmdp/pose.hpp"
#include "cmdp/rng.hpp"

namespace cmdp {

struct Scene;

class NoiseModel {
 public:
  virtual ~NoiseModel() = default;
  // One noise twist for applying `command` at `state` for one step.
  virtual Twist sample(const Pose& state, const Twist& command, CounterRng& rng) const = 0;
  // Largest per-axis standard deviation (used to size safety margins, e.g. the contact cloud depth).
  virtual double scale() const = 0;
};

// Independent zero-mean Gaussian per twist component (sigma[i] for component i, drawn in order),
// the paper's model (sigma = 0.167 of the unit command).
class GaussianNoise final : public NoiseModel {
 public:
  explicit GaussianNoise(std::vector<double> sigma) : sigma_(std::move(sigma)) {}
  Twist sample(const Pose& state, const Twist& command, CounterRng& rng) const override;
  double scale() const override;

 private:
  std::vector<double> sigma_;
};

// The model a scene names.
std::unique_ptr<NoiseModel> make_noise_model(const Scene& scene);

}  // namespace cmdp
