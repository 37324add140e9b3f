#include "runtime/seeds.hpp"

#include <gtest/gtest.h>

#include <set>

namespace foresight {
namespace {

TEST(Seeds, DependOnlyOnRunSeedAndRole) {
  EXPECT_EQ(derive_seed(7, "sensing"), derive_seed(7, "sensing"));
  EXPECT_NE(derive_seed(7, "sensing"), derive_seed(8, "sensing"));
  EXPECT_NE(derive_seed(7, "sensing"), derive_seed(7, "world"));
}

TEST(Seeds, NeighbouringRunSeedsGiveUnrelatedStreams) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t run = 0; run < 1000; ++run) seen.insert(derive_seed(run, "world"));
  EXPECT_EQ(seen.size(), 1000u);
}

}  // namespace
}  // namespace foresight
