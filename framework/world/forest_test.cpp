// Forests: trees in their area, standing on the ground, clear of the agents, one stand per seed.
#include "world/forest.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "world/rejection_message.hpp"

namespace foresight {
namespace {

using ::testing::HasSubstr;

ForestSpec route_forest() {
  ForestSpec forest;
  forest.count = 40;
  forest.x = {10.0, 80.0};
  forest.y = {-5.0, 5.0};
  forest.width = Draw{Draw::Kind::uniform, {0.3, 0.6}};
  forest.height = Draw::fixed(4.0);
  forest.keep_clear = 1.5;
  return forest;
}

const std::vector<Vec3> kEnds = {Vec3(0.0, 0.0, 1.0), Vec3(90.0, 0.0, 1.0), Vec3(40.0, 0.0, 1.0)};

TEST(Forest, TreesStandInTheirAreaOnTheGroundClearOfThePointsKeptFree) {
  const auto trees = forest_trees(route_forest(), kEnds, 11);
  ASSERT_EQ(trees.size(), 40u);
  for (const AxisAlignedBox& tree : trees) {
    EXPECT_GE(tree.center.x(), 10.0);
    EXPECT_LE(tree.center.x(), 80.0);
    EXPECT_GE(tree.center.y(), -5.0);
    EXPECT_LE(tree.center.y(), 5.0);
    EXPECT_DOUBLE_EQ(tree.min_corner().z(), 0.0);
    EXPECT_DOUBLE_EQ(2.0 * tree.half_extent.z(), 4.0);
    EXPECT_EQ(tree.half_extent.x(), tree.half_extent.y());
    EXPECT_GE(2.0 * tree.half_extent.x(), 0.3);
    EXPECT_LT(2.0 * tree.half_extent.x(), 0.6);
    for (const Vec3& point : kEnds) EXPECT_GT(tree.distance_to(point), 1.5);
  }
}

TEST(Forest, OneStandPerSeed) {
  const auto first = forest_trees(route_forest(), kEnds, 11);
  const auto again = forest_trees(route_forest(), kEnds, 11);
  const auto other = forest_trees(route_forest(), kEnds, 12);
  for (std::size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(first[k].center, again[k].center);
    EXPECT_EQ(first[k].half_extent, again[k].half_extent);
    EXPECT_NE(first[k].center, other[k].center);
  }
}

TEST(Forest, RefusesAForestItCannotDraw) {
  ForestSpec forest = route_forest();
  forest.x = {0.0, 1.0};
  forest.y = {0.0, 1.0};
  EXPECT_THAT(testing::rejection_message([&] { forest_trees(forest, {Vec3(0.5, 0.5, 1.0)}, 1); }),
              HasSubstr("only 0 of 40 trees could be kept 1.5 m clear"));
  forest = route_forest();
  forest.width = Draw{Draw::Kind::normal, {0.4, 0.1}};
  EXPECT_THAT(testing::rejection_message([&] { forest_trees(forest, {}, 1); }),
              HasSubstr("width must be > 0, which a normal draw cannot promise"));
  forest = route_forest();
  forest.height = Draw{Draw::Kind::choice, {2.0, 0.0}};
  EXPECT_THAT(testing::rejection_message([&] { forest_trees(forest, {}, 1); }),
              HasSubstr("height must be > 0"));
  forest = route_forest();
  forest.count = -1;
  EXPECT_THAT(testing::rejection_message([&] { forest_trees(forest, {}, 1); }),
              HasSubstr("count must be >= 0"));
}

}  // namespace
}  // namespace foresight
