#include "cmdp/noise.hpp"

#include <algorithm>

#include "cmdp/scene.hpp"

namespace cmdp {

Twist GaussianNoise::sample(const Pose&, const Twist&, CounterRng& rng) const {
  const double a = rng.normal(), b = rng.normal(), c = rng.normal();
  return {sigma_[0] * a, sigma_[1] * b, sigma_[2] * c};
}

double GaussianNoise::scale() const { return *std::max_element(sigma_.begin(), sigma_.end()); }

std::unique_ptr<NoiseModel> make_noise_model(const Scene& scene) {
  // parse_scene() admits only the models constructed here.
  return std::make_unique<GaussianNoise>(scene.noise.sigma);
}

}  // namespace cmdp
