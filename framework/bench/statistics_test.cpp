#include "bench/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace foresight {
namespace {

TEST(WilsonInterval, NoSuccessesStartsAtZeroAndEndsAtZSquaredOverNPlusZSquared) {
  // p = 0: centre = half = (z^2 / 2n) / (1 + z^2 / n), so high = z^2 / (n + z^2).
  const Interval interval = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(interval.low, 0.0);
  EXPECT_NEAR(interval.high, kZ95 * kZ95 / (10.0 + kZ95 * kZ95), 1e-15);
}

TEST(WilsonInterval, AllSuccessesMirrorNoSuccesses) {
  const Interval interval = wilson_interval(10, 10);
  EXPECT_NEAR(interval.low, 10.0 / (10.0 + kZ95 * kZ95), 1e-15);
  EXPECT_DOUBLE_EQ(interval.high, 1.0);
}

TEST(WilsonInterval, HalfIsSymmetricAboutOneHalf) {
  // p = 1/2, n = 10: centre 1/2, half = z / (1 + z^2/10) * sqrt(1/40 + z^2/400).
  const double half = kZ95 / (1.0 + kZ95 * kZ95 / 10.0) * std::sqrt(0.025 + kZ95 * kZ95 / 400.0);
  const Interval interval = wilson_interval(5, 10);
  EXPECT_NEAR(interval.low, 0.5 - half, 1e-15);
  EXPECT_NEAR(interval.high, 0.5 + half, 1e-15);
}

TEST(WilsonInterval, NoRunsIsUnknownAndMoreSuccessesThanRunsIsRefused) {
  EXPECT_TRUE(std::isnan(wilson_interval(0, 0).low));
  EXPECT_TRUE(std::isnan(wilson_interval(0, 0).high));
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
}

TEST(McNemarExact, IsTwiceTheBinomialTail) {
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 5), 2.0 / 32.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(5, 0), 2.0 / 32.0);
  EXPECT_NEAR(mcnemar_exact_p(1, 5), 2.0 * (1.0 + 6.0) / 64.0, 1e-15);
  EXPECT_NEAR(mcnemar_exact_p(2, 8), 2.0 * (1.0 + 10.0 + 45.0) / 1024.0, 1e-14);
}

TEST(McNemarExact, IsOneWithoutEvidence) {
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(4, 4), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(1000, 1000), 1.0);  // 2^-2000 would underflow without logs
}

TEST(McNemarExact, StaysFiniteForManyDiscordantSeeds) {
  const double p = mcnemar_exact_p(600, 700);
  EXPECT_TRUE(std::isfinite(p));
  EXPECT_GT(p, 0.0);
  EXPECT_LT(p, 0.01);
}

}  // namespace
}  // namespace foresight
