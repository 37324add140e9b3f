#include "rebound.hpp"

#include <gtest/gtest.h>

namespace foresight::ego {
namespace {

TEST(Sideways, IsTheOffsetsPartAcrossTheMotion) {
  EXPECT_TRUE(sideways(Vec3(2.0, 0.5, 0.0), Vec3(3.0, 0.0, 0.0)).isApprox(Vec3::UnitY()));
  EXPECT_TRUE(sideways(Vec3(-1.0, 0.0, -0.2), Vec3(1.0, 0.0, 0.0)).isApprox(-Vec3::UnitZ()));
}

TEST(Sideways, HeadOnIsHorizontalAcrossTheMotion) {
  // z x x = y: a path meeting the centre along +x is pushed to +y.
  EXPECT_TRUE(sideways(Vec3(-1.0, 0.0, 0.0), Vec3(2.0, 0.0, 0.0)).isApprox(Vec3::UnitY()));
  // A vertical motion has no horizontal perpendicular from z: x x z = -y.
  EXPECT_TRUE(sideways(Vec3(0.0, 0.0, 1.0), Vec3(0.0, 0.0, -1.0)).isApprox(Vec3::UnitY()));
}

class ReboundTest : public ::testing::Test {
 protected:
  // A straight polygon along +x through a body 0.1 m to its +y side at x = 2 (at every sample's
  // time: the body stands still), and a second body far away.
  ReboundTest() : basis_(6) {
    q_.resize(3, basis_.num_control_points());
    for (Eigen::Index i = 0; i < q_.cols(); ++i) q_.col(i) = Vec3(0.5 * static_cast<double>(i), 0.0, 1.0);
    cost_.basis = &basis_;
    cost_.samples = clearance_samples(basis_, 3, 0.0, 0.2);
    for (ClearanceSample& sample : cost_.samples) {
      sample.first_target = cost_.targets.size();
      cost_.targets.push_back({Vec3(2.0, 0.1, 1.0), Vec3::Constant(0.15), 0.15, 0.5});
      cost_.targets.push_back({Vec3(2.0, 30.0, 1.0), Vec3::Constant(0.15), 0.15, 0.5});
      sample.end_target = cost_.targets.size();
    }
  }

  mader::SplineBasis basis_;
  SplineCost cost_;
  ControlPoints q_;
};

TEST_F(ReboundTest, PushesTheSamplesNearABodyAwayFromItsSideAndLeavesTheRest) {
  Rebound rebound(2);
  EXPECT_EQ(rebound.update(q_, cost_), 1);
  int pushed = 0;
  for (const ClearanceSample& sample : cost_.samples) {
    const ClearanceTarget& near = cost_.targets[sample.first_target];
    const Vec3 p = q_.middleCols<4>(sample.segment) * sample.weights;
    const bool within = euclidean_clearance(p, near, nullptr) < near.clearance;
    EXPECT_EQ(!near.push.isZero(), within) << "sample at t = " << sample.time;
    if (within) {
      // The body is on the path's +y side: the path is pushed to -y.
      EXPECT_TRUE(near.push.isApprox(-Vec3::UnitY())) << near.push.transpose();
      ++pushed;
    }
    EXPECT_TRUE(cost_.targets[sample.first_target + 1].push.isZero());
  }
  EXPECT_GT(pushed, 0);
}

TEST_F(ReboundTest, ABodyKeepsItsDirectionOnLaterUpdates) {
  Rebound rebound(2);
  ASSERT_EQ(rebound.update(q_, cost_), 1);
  EXPECT_EQ(rebound.update(q_, cost_), 0);
}

}  // namespace
}  // namespace foresight::ego
