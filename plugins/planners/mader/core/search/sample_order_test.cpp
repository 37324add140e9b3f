#include "search/sample_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

namespace foresight::mader::detail {
namespace {

TEST(DrawBelow, StaysBelowTheBound) {
  std::mt19937_64 engine(7);
  for (std::uint64_t bound : {1ULL, 2ULL, 3ULL, 125ULL, 1000003ULL}) {
    for (int k = 0; k < 1000; ++k) ASSERT_LT(draw_below(engine, bound), bound) << "bound " << bound;
  }
}

TEST(DrawBelow, RejectsTheBiasedLowValues) {
  // For bound = 2^63 + 1, 2^64 mod bound = 2^63 - 1: engine values below that are redrawn, the
  // first one at or above it is reduced mod bound.
  const std::uint64_t bound = (1ULL << 63) + 1;
  const std::uint64_t threshold = (1ULL << 63) - 1;
  std::mt19937_64 engine(11);
  std::mt19937_64 reference(11);
  for (int k = 0; k < 200; ++k) {
    std::uint64_t value = reference();
    while (value < threshold) value = reference();
    ASSERT_EQ(draw_below(engine, bound), value % bound) << "draw " << k;
  }
}

TEST(DrawBelow, IsRoughlyUniform) {
  // 60000 draws in 6 bins: each count is 10000 +- 4 sigma (sigma = sqrt(60000 * 1/6 * 5/6)).
  std::mt19937_64 engine(3);
  std::vector<int> counts(6, 0);
  for (int k = 0; k < 60000; ++k) ++counts[draw_below(engine, 6)];
  for (int bin = 0; bin < 6; ++bin) EXPECT_NEAR(counts[bin], 10000, 4 * 91.3) << "bin " << bin;
}

TEST(ShuffledOrder, IsAPermutation) {
  std::vector<std::uint32_t> order;
  for (std::uint32_t count : {0u, 1u, 2u, 125u, 1000u}) {
    shuffled_order(count, 42, order);
    std::vector<std::uint32_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::uint32_t> expected(count);
    std::iota(expected.begin(), expected.end(), 0u);
    EXPECT_EQ(sorted, expected) << "count " << count;
  }
}

TEST(ShuffledOrder, SameSeedSameOrderAndSeedsDiffer) {
  std::vector<std::uint32_t> first;
  std::vector<std::uint32_t> again;
  std::vector<std::uint32_t> other;
  shuffled_order(125, 1234, first);
  shuffled_order(125, 1234, again);
  shuffled_order(125, 1235, other);
  EXPECT_EQ(first, again);
  EXPECT_NE(first, other);
  std::vector<std::uint32_t> identity(125);
  std::iota(identity.begin(), identity.end(), 0u);
  EXPECT_NE(first, identity);
}

TEST(ShuffledOrder, ReusesItsStorage) {
  std::vector<std::uint32_t> order;
  shuffled_order(125, 1, order);
  const std::uint32_t* storage = order.data();
  shuffled_order(125, 2, order);
  EXPECT_EQ(order.data(), storage);
}

}  // namespace
}  // namespace foresight::mader::detail
