#include "cmdp/noise.hpp"

#include <algorithm>
#include <stdexcept>

#include "cmdp/scene.hpp"

namespace cmdp {

Twist GaussianNoise::sample(const Pose&, const Twist&, CounterRng& rng) const {
  Twist w;
  for (std::size_t i = 0; i < sigma_.size(); ++i) w[static_cast<int>(i)] = sigma_[i] * rng.normal();
  return w;
}

double GaussianNoise::scale() const { return *std::max_element(sigma_.begin(), sigma_.end()); }

std::unique_ptr<NoiseModel> make_noise_model(const Scene& scene) {
  // parse_scene() admits only the models constructed here, with one sigma per twist component.
  if (static_cast<int>(scene.noise.sigma.size()) != scene.space->twist_dim())
    throw std::invalid_argument("noise: one sigma per twist component is needed");
  return std::make_unique<GaussianNoise>(scene.noise.sigma);
}

}  // namespace cmdp
