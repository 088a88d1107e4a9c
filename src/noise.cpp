#include "cmdp/noise.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cmdp/scene.hpp"

namespace cmdp {

Twist GaussianNoise::sample(const Pose&, const Twist&, CounterRng& rng) const {
  Twist w;
  for (std::size_t i = 0; i < sigma_.size(); ++i) w[static_cast<int>(i)] = sigma_[i] * rng.normal();
  return w;
}

double IndependentNoise::scale() const { return *std::max_element(sigma_.begin(), sigma_.end()); }

Twist BiasedGaussianNoise::sample(const Pose&, const Twist&, CounterRng& rng) const {
  Twist w;
  for (std::size_t i = 0; i < sigma_.size(); ++i) w[static_cast<int>(i)] = sigma_[i] * rng.normal();
  return w;
}

Twist BiasedGaussianNoise::draw_bias(CounterRng& rng) const {
  Twist b;
  for (std::size_t i = 0; i < bias_.size(); ++i) b[static_cast<int>(i)] = bias_[i] * rng.normal();
  return b;
}

Twist UniformNoise::sample(const Pose&, const Twist&, CounterRng& rng) const {
  Twist w;
  for (std::size_t i = 0; i < sigma_.size(); ++i) {
    const double a = std::sqrt(3.0) * sigma_[i];
    w[static_cast<int>(i)] = rng.uniform(-a, a);
  }
  return w;
}

Twist StudentTNoise::sample(const Pose&, const Twist&, CounterRng& rng) const {
  // t has variance nu / (nu - 2): scaled by sqrt((nu - 2) / nu) to unit variance, then by sigma.
  const double unit = std::sqrt((nu_ - 2.0) / nu_);
  Twist w;
  for (std::size_t i = 0; i < sigma_.size(); ++i) {
    const double z = rng.normal();
    double v = 0.0;
    for (int k = 0; k < nu_; ++k) {
      const double n = rng.normal();
      v += n * n;
    }
    const double t = v > 0.0 ? z / std::sqrt(v / nu_) : 0.0;
    w[static_cast<int>(i)] = std::clamp(sigma_[i] * unit * t, -1000.0 * sigma_[i], 1000.0 * sigma_[i]);
  }
  return w;
}

ContactGaussianNoise::ContactGaussianNoise(const Scene& scene, std::vector<double> sigma,
                                           std::vector<double> contact_sigma, double distance)
    : sigma_(std::move(sigma)),
      contact_sigma_(std::move(contact_sigma)), distance_(distance) {
  // The polygons' separation measures nearness; a scene of solids has none yet (never near).
  if (const auto* g = std::get_if<PlanarParts>(&scene.parts)) body_ = g->body, obstacles_ = g->obstacles;
}

bool ContactGaussianNoise::near_contact(const Pose& state) const {
  for (const Polygon& local : body_) {
    const Polygon placed = place(local, state);
    for (const Polygon& o : obstacles_)
      if (sat_separation(placed, o) < distance_) return true;
  }
  return false;
}

Twist ContactGaussianNoise::sample(const Pose& state, const Twist&, CounterRng& rng) const {
  const std::vector<double>& sigma = near_contact(state) ? contact_sigma_ : sigma_;
  Twist w;
  for (std::size_t i = 0; i < sigma.size(); ++i) w[static_cast<int>(i)] = sigma[i] * rng.normal();
  return w;
}

double ContactGaussianNoise::scale() const {
  return std::max(*std::max_element(sigma_.begin(), sigma_.end()),
                  *std::max_element(contact_sigma_.begin(), contact_sigma_.end()));
}

namespace {
const char* const kModels[] = {"gaussian", "uniform", "student_t", "biased_gaussian", "contact_gaussian"};
}  // namespace

bool is_noise_model(const std::string& name) {
  return std::find(std::begin(kModels), std::end(kModels), name) != std::end(kModels);
}

const std::string& noise_model_names() {
  static const std::string text = [] {
    std::string t;
    for (const char* m : kModels) t += (t.empty() ? "" : ", ") + std::string(m);
    return t;
  }();
  return text;
}

std::unique_ptr<NoiseModel> make_noise_model(const Scene& scene) {
  // parse_scene() admits only the models constructed here, with one sigma per twist component.
  const NoiseSpec& n = scene.noise;
  if (static_cast<int>(n.sigma.size()) != scene.space->twist_dim())
    throw std::invalid_argument("noise: one sigma per twist component is needed");
  if (n.model == "gaussian") return std::make_unique<GaussianNoise>(n.sigma);
  if (n.model == "uniform") return std::make_unique<UniformNoise>(n.sigma);
  if (n.model == "biased_gaussian") {
    if (n.bias.size() != n.sigma.size())
      throw std::invalid_argument("noise: biased_gaussian needs one bias per twist component");
    return std::make_unique<BiasedGaussianNoise>(n.sigma, n.bias);
  }
  if (n.model == "student_t") {
    if (n.nu < 3) throw std::invalid_argument("noise: student_t needs nu >= 3");
    return std::make_unique<StudentTNoise>(n.sigma, n.nu);
  }
  if (n.model == "contact_gaussian") {
    if (n.contact_sigma.size() != n.sigma.size())
      throw std::invalid_argument("noise: contact_gaussian needs one contact_sigma per twist component");
    return std::make_unique<ContactGaussianNoise>(scene, n.sigma, n.contact_sigma, n.contact_distance);
  }
  throw std::invalid_argument("noise: unknown model '" + n.model + "'");
}

}  // namespace cmdp
