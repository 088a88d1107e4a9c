#include "cmdp/mdp/actions.hpp"

#include <gtest/gtest.h>

using namespace cmdp;

namespace {
bool has(const std::vector<Twist>& a, Twist t) {
  const double n = t.norm();
  for (const auto& u : a)
    if (std::abs(u.vx - t.vx / n) < 1e-12 && std::abs(u.vy - t.vy / n) < 1e-12 && std::abs(u.omega - t.omega / n) < 1e-12)
      return true;
  return false;
}
}  // namespace

TEST(ActionSet, DefaultHasTranslationsRotationsAndCombinations) {
  const auto a = make_action_set();
  ASSERT_EQ(a.size(), 26u);
  for (const auto& u : a) EXPECT_NEAR(u.norm(), 1.0, 1e-12);
  for (Twist t : {Twist{1, 0, 0}, Twist{-1, 0, 0}, Twist{0, 1, 0}, Twist{0, -1, 0}}) EXPECT_TRUE(has(a, t));
  EXPECT_TRUE(has(a, {0, 0, 1}));
  EXPECT_TRUE(has(a, {0, 0, -1}));
  EXPECT_TRUE(has(a, {1, -1, 0}));
  EXPECT_TRUE(has(a, {0, -1, 1}));
  EXPECT_TRUE(has(a, {-1, -1, 1}));
  for (const auto& u : a) EXPECT_TRUE(has(a, {-u.vx, -u.vy, -u.omega})) << "symmetric";
}

TEST(ActionSet, ResolutionSetsTheCount) {
  EXPECT_EQ(make_action_set(2).size(), 98u);
  EXPECT_EQ(make_action_set(3).size(), 218u);
  EXPECT_THROW(make_action_set(0), std::invalid_argument);
}
