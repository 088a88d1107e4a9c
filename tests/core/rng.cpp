#include "cmdp/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cmdp;

TEST(CounterRng, SameKeyGivesSameSequence) {
  CounterRng a(42, Stream::Transitions, 7, 3, 1), b(42, Stream::Transitions, 7, 3, 1);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
}

TEST(CounterRng, StreamsAndIdsAreIndependent) {
  CounterRng base(42, Stream::Transitions, 7, 3, 1);
  CounterRng other_stream(42, Stream::Evaluation, 7, 3, 1);
  CounterRng other_id(42, Stream::Transitions, 7, 3, 2);
  CounterRng other_seed(43, Stream::Transitions, 7, 3, 1);
  const auto x = base.next_u64();
  EXPECT_NE(x, other_stream.next_u64());
  EXPECT_NE(x, other_id.next_u64());
  EXPECT_NE(x, other_seed.next_u64());
}

TEST(CounterRng, UniformAndNormalHaveTheRightMoments) {
  CounterRng r(1, Stream::Validation);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.01);
}
