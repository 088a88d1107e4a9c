#pragma once
// Action noise: the executed twist is command + noise. Models may depend on the state and command.
#include <memory>
#include <vector>

#include "cmdp/geometry.hpp"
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

// Noise drawn independently per twist component, component i with standard deviation sigma[i].
class IndependentNoise : public NoiseModel {
 public:
  explicit IndependentNoise(std::vector<double> sigma) : sigma_(std::move(sigma)) {}
  double scale() const override;

 protected:
  std::vector<double> sigma_;
};

// Zero-mean Gaussian per component (drawn in order), the paper's model (sigma = 0.167 of the unit
// command).
class GaussianNoise final : public IndependentNoise {
 public:
  using IndependentNoise::IndependentNoise;
  Twist sample(const Pose& state, const Twist& command, CounterRng& rng) const override;
};

// Uniform in [-a, a] per component with a = sqrt(3) sigma (standard deviation sigma).
class UniformNoise final : public IndependentNoise {
 public:
  using IndependentNoise::IndependentNoise;
  Twist sample(const Pose& state, const Twist& command, CounterRng& rng) const override;
};

// Heavy-tailed: Student's t with nu degrees of freedom per component, scaled to standard deviation
// sigma (nu >= 3). Drawn as Z / sqrt(V / nu), V the sum of nu squared normals; draws beyond 1000
// sigma (probability below 1e-9 at nu = 3) are cut to it, which a float engine can still step.
class StudentTNoise final : public IndependentNoise {
 public:
  StudentTNoise(std::vector<double> sigma, int nu) : IndependentNoise(std::move(sigma)), nu_(nu) {}
  Twist sample(const Pose& state, const Twist& command, CounterRng& rng) const override;

 private:
  int nu_;
};

// State-dependent: Gaussian with `contact_sigma` where the body is within `distance` of an obstacle
// (the separating-axis gap of the true shapes, a lower bound of the distance) and `sigma` elsewhere,
// as a gripper's compliance might make contact noisier than free flight.
class ContactGaussianNoise final : public NoiseModel {
 public:
  ContactGaussianNoise(const Scene& scene, std::vector<double> sigma, std::vector<double> contact_sigma,
                       double distance);
  Twist sample(const Pose& state, const Twist& command, CounterRng& rng) const override;
  double scale() const override;
  bool near_contact(const Pose& state) const;

 private:
  std::vector<Polygon> body_, obstacles_;
  std::vector<double> sigma_, contact_sigma_;
  double distance_;
};

// The model a scene names.
std::unique_ptr<NoiseModel> make_noise_model(const Scene& scene);

}  // namespace cmdp
