#include "cmdp/noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cmdp/scene.hpp"
#include "test_support.hpp"

using namespace cmdp;

namespace {

struct Moments {
  double mean = 0, sd = 0, beyond3 = 0, max_abs = 0;  // beyond3: share of |w| > 3 sd
};

// Component 0 of n draws at `pose`, each from its own counter.
Moments moments(const NoiseModel& m, const Pose& pose, int n = 200000) {
  double s = 0, s2 = 0;
  std::vector<double> w(n);
  for (int i = 0; i < n; ++i) {
    CounterRng rng(7, Stream::Validation, static_cast<std::uint64_t>(i));
    w[i] = m.sample(pose, Twist{1, 0, 0}, rng)[0];
    s += w[i];
    s2 += w[i] * w[i];
  }
  Moments r;
  r.mean = s / n;
  r.sd = std::sqrt(s2 / n - r.mean * r.mean);
  for (double x : w) {
    r.beyond3 += std::abs(x) > 3 * r.sd ? 1.0 / n : 0.0;
    r.max_abs = std::max(r.max_abs, std::abs(x));
  }
  return r;
}

Scene with_noise(const std::string& noise_yaml) {
  Scene base = load_scene("peg_in_hole");
  std::string text = base.text;
  text = text.substr(0, text.find("noise:")) + "noise: " + noise_yaml + "\n" + text.substr(text.find("task:"));
  return parse_scene(text, "noise_test.yaml");
}

}  // namespace

// Every model's sigma is its standard deviation, so models compare at equal variance; they differ
// in the tails: uniform has none beyond sqrt(3) sigma, Student's t has more than the Gaussian.
TEST(Noise, ModelsHaveTheirSigmaAsStandardDeviationAndTheirOwnTails) {
  const Pose free_pose{0, 2.3, 0};
  const Moments g = moments(GaussianNoise({0.2, 0.2, 0.2}), free_pose);
  const Moments u = moments(UniformNoise({0.2, 0.2, 0.2}), free_pose);
  const Moments t = moments(StudentTNoise({0.2, 0.2, 0.2}, 4), free_pose);
  for (const Moments& m : {g, u, t}) {
    EXPECT_NEAR(m.mean, 0.0, 0.003);
    EXPECT_NEAR(m.sd, 0.2, 0.2 * 0.04);
  }
  EXPECT_NEAR(g.beyond3, 0.0027, 0.0006);
  EXPECT_EQ(u.beyond3, 0.0);
  EXPECT_LE(u.max_abs, std::sqrt(3.0) * 0.2);
  EXPECT_GT(u.max_abs, 0.99 * std::sqrt(3.0) * 0.2);
  EXPECT_GT(t.beyond3, 2 * g.beyond3) << "heavy tails";
}

TEST(Noise, DrawsAreAFunctionOfTheirCounter) {
  const StudentTNoise t({0.2, 0.2, 0.2}, 3);
  CounterRng a(1, Stream::Transitions, 5, 6, 7), b(1, Stream::Transitions, 5, 6, 7);
  const Twist x = t.sample({}, {}, a), y = t.sample({}, {}, b);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(x[i], y[i]);
}

// contact_gaussian: the contact sigma near an obstacle, the free one away from all.
TEST(Noise, ContactDependentNoiseIsLargerInContact) {
  const Scene scene = with_noise("{model: contact_gaussian, sigma: 0.05, contact_sigma: 0.3, contact_distance: 0.05}");
  const auto model = make_noise_model(scene);
  const auto& contact = dynamic_cast<const ContactGaussianNoise&>(*model);
  const Pose in_hole{0.0, 0.3, 0.0}, above{0.0, 2.3, 0.0};
  EXPECT_TRUE(contact.near_contact(in_hole));
  EXPECT_FALSE(contact.near_contact(above));
  EXPECT_NEAR(moments(*model, in_hole, 40000).sd, 0.3, 0.3 * 0.04);
  EXPECT_NEAR(moments(*model, above, 40000).sd, 0.05, 0.05 * 0.04);
  EXPECT_EQ(model->scale(), 0.3);
}

// The scene names the model; the waypoint controller runs under each end to end.
TEST(Noise, SceneModelsRunEndToEnd) {
  EXPECT_NE(dynamic_cast<const UniformNoise*>(make_noise_model(with_noise("{model: uniform, sigma: 0.2}")).get()), nullptr);
  const Scene t = with_noise("{model: student_t, sigma: 0.167, nu: 3}");
  EXPECT_EQ(t.noise.nu, 3);
  EXPECT_NE(dynamic_cast<const StudentTNoise*>(make_noise_model(t).get()), nullptr);
  for (const char* noise : {"{model: uniform, sigma: 0.167}", "{model: student_t, sigma: 0.167, nu: 3}",
                            "{model: contact_gaussian, sigma: 0.1, contact_sigma: 0.3}"}) {
    const Evaluation e = cmdp_test::waypoint_baseline(with_noise(noise), cmdp_test::trials(100, 0));
    EXPECT_EQ(e.trials, 100) << noise;
    EXPECT_GT(e.successes, 0) << noise;
  }
}

// biased_gaussian: a bias drawn once per episode, the same at every step of it; across episodes it
// has standard deviation `bias`. Models without a bias draw nothing for it.
TEST(Noise, BiasIsDrawnOncePerEpisode) {
  const BiasedGaussianNoise model({0.1, 0.1, 0.1}, {0.05, 0.05, 0.05});
  double s = 0, s2 = 0;
  const int episodes = 4000, steps = 200;
  for (int e = 0; e < episodes; ++e) {
    CounterRng bias_rng(3, Stream::Validation, static_cast<std::uint64_t>(e), 1);
    const EpisodeNoise noise(model, bias_rng);
    double mean = 0;
    for (int t = 0; t < steps; ++t) {
      CounterRng rng(3, Stream::Validation, static_cast<std::uint64_t>(e), 2, static_cast<std::uint64_t>(t));
      mean += noise.sample({}, {}, rng)[0] / steps;
    }
    s += mean;
    s2 += mean * mean;
  }
  const double m = s / episodes, sd = std::sqrt(s2 / episodes - m * m);
  // An episode's mean step noise is its bias plus 0.1 / sqrt(200) of averaged step noise.
  EXPECT_NEAR(m, 0.0, 0.004);
  EXPECT_NEAR(sd, std::sqrt(0.05 * 0.05 + 0.01 * 0.01 / 2), 0.003);
  const GaussianNoise plain({0.1, 0.1, 0.1});
  CounterRng a(9, Stream::Validation, 1), b(9, Stream::Validation, 1);
  const EpisodeNoise unbiased(plain, a);
  EXPECT_EQ(unbiased.sample({}, {}, a)[0], plain.sample({}, {}, b)[0]) << "no draws for a bias it does not have";
  const Scene scene = with_noise("{model: biased_gaussian, sigma: 0.1, bias: 0.05}");
  EXPECT_TRUE(make_noise_model(scene)->has_bias());
  EXPECT_GT(cmdp_test::waypoint_baseline(scene, cmdp_test::trials(50, 0)).successes, 0);
}
