#include "seeded_random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

namespace foresight::detail {
namespace {

constexpr std::uint64_t kSeed = 42;
constexpr int kSamples = 200000;

// The uniform is the engine's top 53 bits scaled by 2^-53: the first value follows from the
// engine's first output.
TEST(SeededRandom, UniformIsTheTop53BitsOfTheEngine) {
  SeededRandom random(kSeed);
  std::mt19937_64 engine(kSeed);
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(random.uniform(), std::ldexp(static_cast<double>(engine() >> 11), -53));
}

TEST(SeededRandom, UniformMomentsMatchTheUnitInterval) {
  SeededRandom random(kSeed);
  double sum = 0.0;
  double sum_of_squares = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double u = random.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_of_squares += u * u;
  }
  // Mean 1/2 with standard error sqrt(1/12 / n); E[u^2] = 1/3 with standard error sqrt(4/45 / n).
  EXPECT_NEAR(sum / kSamples, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / kSamples)) << "seed " << kSeed;
  EXPECT_NEAR(sum_of_squares / kSamples, 1.0 / 3.0, 5.0 * std::sqrt(4.0 / 45.0 / kSamples))
      << "seed " << kSeed;
}

// Mean 0, variance 1 (chi-square band), and the Gaussian's mass within 1 and 2 standard
// deviations (0.6827 and 0.9545, binomial bands): a uniform or triangular sampler with the right
// variance fails the latter.
TEST(SeededRandom, NormalHasGaussianMoments) {
  SeededRandom random(kSeed);
  double sum = 0.0;
  double sum_of_squares = 0.0;
  int within_one = 0;
  int within_two = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double z = random.normal();
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum_of_squares += z * z;
    within_one += std::abs(z) < 1.0;
    within_two += std::abs(z) < 2.0;
  }
  const double n = kSamples;
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n)) << "seed " << kSeed;
  EXPECT_NEAR(sum_of_squares, n, 5.0 * std::sqrt(2.0 * n)) << "seed " << kSeed;
  const double p1 = std::erf(1.0 / std::sqrt(2.0));
  const double p2 = std::erf(2.0 / std::sqrt(2.0));
  EXPECT_NEAR(within_one / n, p1, 5.0 * std::sqrt(p1 * (1 - p1) / n)) << "seed " << kSeed;
  EXPECT_NEAR(within_two / n, p2, 5.0 * std::sqrt(p2 * (1 - p2) / n)) << "seed " << kSeed;
}

TEST(SeededRandom, SameSeedSameNumbers) {
  SeededRandom a(7);
  SeededRandom b(7);
  SeededRandom c(8);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    differs |= x != c.normal();
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace foresight::detail
