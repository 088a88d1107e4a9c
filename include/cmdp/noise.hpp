#pragma once
// Action noise: the executed twist is command + noise. Models may depend on the state and command.
#include <memory>
#include <string>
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
  // A constant offset drawn once per episode and added to every step's noise (a miscalibrated
  // robot): none for most models, which then draw nothing.
  virtual bool has_bias() const { return false; }
  virtual Twist draw_bias(CounterRng&) const { return {}; }
};

// One episode's noise (an evaluation trial, a SARSA episode, an option's flight, one Monte Carlo
// outcome of a transition): the model's per-step draws plus the episode's bias, drawn from
// `bias_rng` when the episode starts. A robust world (engine/world.hpp) scales the per-step draws.
class EpisodeNoise {
 public:
  EpisodeNoise(const NoiseModel& model, CounterRng& bias_rng, double scale = 1.0)
      : model_(model), biased_(model.has_bias()), bias_(biased_ ? model.draw_bias(bias_rng) : Twist{}), scale_(scale) {}
  Twist sample(const Pose& state, const Twist& command, CounterRng& rng) const {
    Twist w = model_.sample(state, command, rng);
    if (scale_ != 1.0)
      for (int i = 0; i < kMaxCoords; ++i) w[i] *= scale_;
    if (biased_)
      for (int i = 0; i < kMaxCoords; ++i) w[i] += bias_[i];
    return w;
  }

 private:
  const NoiseModel& model_;
  bool biased_;
  Twist bias_;
  double scale_;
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

// Gaussian per step plus a bias: per component an offset N(0, bias^2) drawn once per episode
// (the robot's calibration error in that trial).
class BiasedGaussianNoise final : public IndependentNoise {
 public:
  BiasedGaussianNoise(std::vector<double> sigma, std::vector<double> bias)
      : IndependentNoise(std::move(sigma)), bias_(std::move(bias)) {}
  Twist sample(const Pose& state, const Twist& command, CounterRng& rng) const override;
  bool has_bias() const override { return true; }
  Twist draw_bias(CounterRng& rng) const override;

 private:
  std::vector<double> bias_;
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

// The models make_noise_model knows, by the name a scene's noise.model gives, and that list as text
// for messages ("gaussian, uniform, ...").
bool is_noise_model(const std::string& name);
const std::string& noise_model_names();

// The model a scene names.
std::unique_ptr<NoiseModel> make_noise_model(const Scene& scene);

}  // namespace cmdp
