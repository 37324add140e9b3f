// Draws and the seeded stream: the same numbers for one seed on every platform, each kind within
// its range, and what a draw takes from its stream.
#include "world/draw.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "world/seeded_stream.hpp"

namespace foresight {
namespace {

using ::testing::HasSubstr;

constexpr std::uint64_t kDrawSeed = 4242;

TEST(SeededStream, UniformsAreTheTop53BitsOfMt19937) {
  std::mt19937_64 engine(kDrawSeed);
  SeededStream stream(kDrawSeed);
  for (int k = 0; k < 100; ++k)
    EXPECT_EQ(stream.uniform(), static_cast<double>(engine() >> 11) * 0x1.0p-53);
}

TEST(SeededStream, NormalsHaveUnitMomentsAndUseBothHalvesOfEachPair) {
  SeededStream stream(kDrawSeed);
  constexpr int kCount = 200000;
  double sum = 0.0, squares = 0.0;
  for (int k = 0; k < kCount; ++k) {
    const double x = stream.normal();
    sum += x;
    squares += x * x;
  }
  // Standard errors: 1/sqrt(n) = 0.0022 for the mean, sqrt(2/n) = 0.0032 for the variance.
  EXPECT_NEAR(sum / kCount, 0.0, 0.01);
  EXPECT_NEAR(squares / kCount, 1.0, 0.015);
  // A pair of normals takes two engine outputs, the second normal none of its own.
  SeededStream pair(kDrawSeed);
  pair.normal();
  pair.normal();
  std::mt19937_64 engine(kDrawSeed);
  engine();
  engine();
  EXPECT_EQ(pair.uniform(), static_cast<double>(engine() >> 11) * 0x1.0p-53);
}

TEST(SeededStream, IndicesCoverTheirRange) {
  SeededStream stream(kDrawSeed);
  std::set<std::size_t> seen;
  for (int k = 0; k < 1000; ++k) {
    const std::size_t i = stream.index(7);
    EXPECT_LT(i, 7u);
    seen.insert(i);
  }
  EXPECT_EQ(seen.size(), 7u);
}

TEST(Draw, FixedDrawsNothing) {
  SeededStream stream(kDrawSeed);
  SeededStream untouched(kDrawSeed);
  EXPECT_EQ(Draw::fixed(2.5).sample(stream), 2.5);
  EXPECT_EQ(stream.uniform(), untouched.uniform());
}

TEST(Draw, EachKindStaysInItsRangeAndIsReproducible) {
  const Draw uniform{Draw::Kind::uniform, {1.0, 3.0}};
  const Draw normal{Draw::Kind::normal, {10.0, 0.5}};
  const Draw choice{Draw::Kind::choice, {-1.0, 1.0}};
  SeededStream stream(kDrawSeed);
  SeededStream again(kDrawSeed);
  std::set<double> choices;
  double normal_sum = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double u = uniform.sample(stream);
    EXPECT_GE(u, 1.0);
    EXPECT_LT(u, 3.0);
    EXPECT_EQ(u, uniform.sample(again));
    const double n = normal.sample(stream);
    EXPECT_EQ(n, normal.sample(again));
    normal_sum += n;
    const double c = choice.sample(stream);
    EXPECT_EQ(c, choice.sample(again));
    choices.insert(c);
  }
  EXPECT_NEAR(normal_sum / 2000, 10.0, 0.05);  // 4 standard errors of 0.011
  EXPECT_EQ(choices, (std::set<double>{-1.0, 1.0}));
}

TEST(Draw, ProblemsAndDescriptionsSayWhatIsWrong) {
  EXPECT_EQ(Draw::fixed(1.0).problem(), "");
  EXPECT_THAT((Draw{Draw::Kind::uniform, {3.0, 1.0}}.problem()),
              HasSubstr("uniform [3, 1]: low must not exceed high"));
  EXPECT_THAT((Draw{Draw::Kind::normal, {0.0, -1.0}}.problem()),
              HasSubstr("the standard deviation must be >= 0"));
  EXPECT_THAT((Draw{Draw::Kind::choice, {}}.problem()), HasSubstr("non-empty"));
  EXPECT_THAT((Draw{Draw::Kind::uniform, {1.0}}.problem()), HasSubstr("[low, high]"));
  EXPECT_THAT((Draw{Draw::Kind::uniform, {0.0, NAN}}.problem()), HasSubstr("finite"));
  EXPECT_EQ((Draw{Draw::Kind::normal, {0.0, 0.5}}.describe()), "normal (0, 0.5)");
  EXPECT_EQ((Draw{Draw::Kind::choice, {-1.0, 1.0}}.describe()), "choice [-1, 1]");
  EXPECT_THROW((Draw{Draw::Kind::uniform, {0.0, 1.0}}.value()), std::logic_error);
}

}  // namespace
}  // namespace foresight
