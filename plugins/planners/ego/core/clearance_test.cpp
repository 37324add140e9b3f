#include "clearance.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace foresight::ego {
namespace {

const Vec3 kCenter(1.0, 2.0, 3.0);
const Vec3 kHalf(0.5, 1.0, 2.0);

TEST(SignedBoxDistance, OutsideAFaceIsTheGapToIt) {
  Vec3 g;
  EXPECT_DOUBLE_EQ(signed_box_distance(kCenter + Vec3(0.8, 0.0, 0.0), kCenter, kHalf, &g), 0.3);
  EXPECT_TRUE(g.isApprox(Vec3::UnitX()));
}

TEST(SignedBoxDistance, OutsideACornerIsTheEuclideanDistanceToIt) {
  Vec3 g;
  const Vec3 p = kCenter + kHalf + Vec3(0.3, 0.4, 0.0);  // beyond the corner by (0.3, 0.4, 0)
  EXPECT_NEAR(signed_box_distance(p, kCenter, kHalf, &g), 0.5, 1e-12);
  EXPECT_TRUE(g.isApprox(Vec3(0.6, 0.8, 0.0)));
}

TEST(SignedBoxDistance, InsideIsMinusTheDepthBelowTheNearestFace) {
  Vec3 g;
  const Vec3 p = kCenter + Vec3(0.0, -0.9, 0.5);  // 0.1 below the -y face, deeper from the others
  EXPECT_NEAR(signed_box_distance(p, kCenter, kHalf, &g), -0.1, 1e-12);
  EXPECT_TRUE(g.isApprox(-Vec3::UnitY()));
}

TEST(ClearanceOf, SubtractsTheRadius) {
  ClearanceTarget sphere{kCenter, Vec3::Zero(), 0.25, 0.5};
  EXPECT_NEAR(clearance_of(kCenter + Vec3(0.0, 0.0, 1.0), sphere, nullptr), 0.75, 1e-12);
}

TEST(ClearancePenalty, IsZeroWithEnoughClearanceThenCubicThenQuadratic) {
  const double c = 0.5;
  double d = 1.0;
  EXPECT_EQ(clearance_penalty(-0.1, c, &d), 0.0);
  EXPECT_EQ(d, 0.0);
  EXPECT_DOUBLE_EQ(clearance_penalty(0.2, c, &d), 0.008);
  EXPECT_DOUBLE_EQ(d, 3.0 * 0.04);
  // Beyond c: 3 c e^2 - 3 c^2 e + c^3 at e = 1: 1.5 - 0.75 + 0.125.
  EXPECT_DOUBLE_EQ(clearance_penalty(1.0, c, &d), 0.875);
  EXPECT_DOUBLE_EQ(d, 6.0 * c - 3.0 * c * c);
}

TEST(ClearancePenalty, ValueAndSlopeAreContinuousWhereTheBranchesMeet) {
  const double c = 0.5;
  double below = 0.0;
  double above = 0.0;
  const double h = 1e-9;
  EXPECT_NEAR(clearance_penalty(c - h, c, &below), clearance_penalty(c + h, c, &above), 1e-8);
  EXPECT_NEAR(below, above, 1e-7);
}

}  // namespace
}  // namespace foresight::ego
