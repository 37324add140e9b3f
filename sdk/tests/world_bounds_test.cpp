#include "foresight/world_bounds.hpp"

#include <gtest/gtest.h>

namespace foresight {
namespace {

TEST(WorldBounds, NoSideBoundedGivesNoRegion) {
  const WorldBounds open;
  EXPECT_FALSE(open.bounded());
  EXPECT_FALSE(centre_region(open, 0.15).has_value());
  EXPECT_TRUE(sphere_inside(open, Vec3(1e5, -1e5, -1e5), 0.15));
}

TEST(WorldBounds, AFloorBoundsTheCentreByTheRadiusAndLeavesTheOtherSidesAtTheLargestCoordinate) {
  WorldBounds floor;
  floor.min.z() = 0.5;
  ASSERT_TRUE(floor.bounded());
  const std::optional<Eigen::AlignedBox3d> region = centre_region(floor, 0.15);
  ASSERT_TRUE(region.has_value());
  EXPECT_EQ(region->min(), Vec3(-kMaxCoordinate, -kMaxCoordinate, 0.65));
  EXPECT_EQ(region->max(), Vec3::Constant(kMaxCoordinate));
}

TEST(WorldBounds, ABoxShrinksByTheRadiusOnEverySide) {
  WorldBounds arena;
  arena.min = Vec3(-3, -2, 0);
  arena.max = Vec3(3, 2, 2.5);
  const std::optional<Eigen::AlignedBox3d> region = centre_region(arena, 0.25);
  ASSERT_TRUE(region.has_value());
  EXPECT_EQ(region->min(), Vec3(-2.75, -1.75, 0.25));
  EXPECT_EQ(region->max(), Vec3(2.75, 1.75, 2.25));
  EXPECT_FALSE(region->isEmpty());
}

TEST(WorldBounds, BoundsNarrowerThanTheDiameterLeaveAnEmptyRegion) {
  WorldBounds slot;
  slot.min.z() = 1.0;
  slot.max.z() = 1.2;  // 0.2 m against a 0.3 m sphere
  const std::optional<Eigen::AlignedBox3d> region = centre_region(slot, 0.15);
  ASSERT_TRUE(region.has_value());
  EXPECT_TRUE(region->isEmpty());
}

TEST(WorldBounds, ASphereTouchingASideIsOutside) {
  WorldBounds floor;
  floor.min.z() = 0.0;
  EXPECT_TRUE(sphere_inside(floor, Vec3(0, 0, 0.1501), 0.15));
  EXPECT_FALSE(sphere_inside(floor, Vec3(0, 0, 0.15), 0.15));
  EXPECT_FALSE(sphere_inside(floor, Vec3(0, 0, -1.0), 0.15));
}

}  // namespace
}  // namespace foresight
