#include "foresight/geometry.hpp"

#include <gtest/gtest.h>

namespace foresight {
namespace {

TEST(Geometry, DistanceToBoxIsZeroInsideAndEuclideanOutside) {
  const AxisAlignedBox box{Vec3(1, 1, 1), Vec3::Constant(0.15)};
  EXPECT_DOUBLE_EQ(box.distance_to(Vec3(1.1, 0.9, 1.0)), 0.0);
  EXPECT_NEAR(box.distance_to(Vec3(1.0, 1.0, 2.0)), 0.85, 1e-12);               // face
  EXPECT_NEAR(box.distance_to(Vec3(2.15, 2.15, 1.0)), std::sqrt(2.0), 1e-12);   // edge
  EXPECT_NEAR(box.distance_to(Vec3(2.15, 2.15, 2.15)), std::sqrt(3.0), 1e-12);  // corner
}

TEST(Geometry, SphereTouchingACornerCollides) {
  const AxisAlignedBox box{Vec3::Zero(), Vec3::Constant(0.15)};
  const Vec3 diagonal = Vec3::Ones().normalized();
  const Vec3 corner = Vec3::Constant(0.15);
  EXPECT_TRUE(sphere_intersects_box(corner + diagonal * 0.15, 0.15, box));
  EXPECT_FALSE(sphere_intersects_box(corner + diagonal * 0.1501, 0.15, box));
  // Along a face normal the sphere reaches further than along the diagonal.
  EXPECT_TRUE(sphere_intersects_box(Vec3(0.2999, 0, 0), 0.15, box));
  EXPECT_FALSE(sphere_intersects_box(Vec3(0.3001, 0, 0), 0.15, box));
}

}  // namespace
}  // namespace foresight
