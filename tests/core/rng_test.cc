#include "core/rng.h"

#include <gtest/gtest.h>

namespace garcia {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.uniform(), b.uniform());
}

TEST(Rng, DifferentSeedsDiffer) {
  Rng a(1), b(2);
  int same = 0;
  for (int i = 0; i < 100; ++i) same += a.uniform() == b.uniform();
  EXPECT_LT(same, 3);
}

TEST(Rng, ForkIsIndependentOfParentDraws) {
  Rng parent(7);
  Rng c1 = parent.fork(3);
  parent.uniform();
  Rng c2 = parent.fork(3);
  EXPECT_EQ(c1.uniform(), c2.uniform());
  EXPECT_NE(parent.fork(3).uniform(), parent.fork(4).uniform());
}

TEST(HashDraw, DeterministicAndUniform) {
  EXPECT_EQ(hash_draw({1, 2, 3}), hash_draw({1, 2, 3}));
  EXPECT_NE(hash_draw({1, 2, 3}), hash_draw({1, 3, 2}));
  int below = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    double d = hash_draw({99, static_cast<std::uint64_t>(i)});
    ASSERT_GE(d, 0.0);
    ASSERT_LT(d, 1.0);
    below += d < 0.3;
  }
  EXPECT_NEAR(static_cast<double>(below) / n, 0.3, 0.01);
}

}  // namespace
}  // namespace garcia
