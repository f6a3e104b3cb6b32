#include "common/rng.h"

#include <gtest/gtest.h>

namespace kittwin {
namespace {

TEST(RngTest, SameSeedSameStream) {
  Rng a = Rng::ForIteration(7, 3), b = Rng::ForIteration(7, 3);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Next(), b.Next());
}

TEST(RngTest, IterationsAndNamesGiveDifferentStreams) {
  EXPECT_NE(Rng::ForIteration(7, 3).Next(), Rng::ForIteration(7, 4).Next());
  Rng base(42);
  EXPECT_NE(base.Derive("layout").Next(), base.Derive("sensor").Next());
  EXPECT_EQ(base.Derive("layout").Next(), base.Derive("layout").Next());
}

TEST(RngTest, DistributionsHaveTheirMoments) {
  Rng r(1);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal(1.0, 2.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(var, 4.0, 0.05);
  for (int i = 0; i < 1000; ++i) {
    const double u = r.Uniform(-2.0, 3.0);
    EXPECT_GE(u, -2.0);
    EXPECT_LT(u, 3.0);
    const auto k = r.UniformInt(3, 5);
    EXPECT_GE(k, 3);
    EXPECT_LE(k, 5);
  }
}

}  // namespace
}  // namespace kittwin
