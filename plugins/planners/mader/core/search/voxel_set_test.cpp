#include "search/voxel_set.hpp"

#include <gtest/gtest.h>

namespace foresight::mader::detail {
namespace {

VoxelKey key(int level, int x, int y, int z) { return {level, Eigen::Vector3i(x, y, z)}; }

TEST(VoxelSet, InsertsOnceAndFinds) {
  VoxelSet set;
  EXPECT_FALSE(set.contains(key(3, 0, 0, 0)));
  EXPECT_TRUE(set.insert(key(3, 0, 0, 0)));
  EXPECT_FALSE(set.insert(key(3, 0, 0, 0)));
  EXPECT_TRUE(set.contains(key(3, 0, 0, 0)));
  EXPECT_EQ(set.size(), 1u);
}

TEST(VoxelSet, LevelAndSignDistinguishCells) {
  VoxelSet set;
  ASSERT_TRUE(set.insert(key(3, 1, -2, 3)));
  EXPECT_FALSE(set.contains(key(4, 1, -2, 3)));
  EXPECT_FALSE(set.contains(key(3, -1, -2, 3)));
  EXPECT_FALSE(set.contains(key(3, 1, 2, 3)));
  EXPECT_FALSE(set.contains(key(3, 3, -2, 1)));
}

TEST(VoxelSet, GrowsAndKeepsEverything) {
  VoxelSet set;
  int inserted = 0;
  for (int x = -20; x < 20; ++x) {
    for (int y = -20; y < 20; ++y) {
      ASSERT_TRUE(set.insert(key(5, x, y, x * y)));
      ++inserted;
    }
  }
  EXPECT_EQ(set.size(), static_cast<std::size_t>(inserted));
  for (int x = -20; x < 20; ++x) {
    for (int y = -20; y < 20; ++y) {
      ASSERT_TRUE(set.contains(key(5, x, y, x * y))) << x << " " << y;
      ASSERT_FALSE(set.contains(key(5, x, y, x * y + 1))) << x << " " << y;
    }
  }
}

TEST(VoxelSet, ClearForgetsEverything) {
  VoxelSet set;
  for (int x = 0; x < 1000; ++x) set.insert(key(3, x, 0, 0));
  set.clear();
  EXPECT_EQ(set.size(), 0u);
  for (int x = 0; x < 1000; ++x) ASSERT_FALSE(set.contains(key(3, x, 0, 0))) << x;
  EXPECT_TRUE(set.insert(key(3, 7, 0, 0)));
  EXPECT_TRUE(set.contains(key(3, 7, 0, 0)));
  EXPECT_EQ(set.size(), 1u);
}

}  // namespace
}  // namespace foresight::mader::detail
