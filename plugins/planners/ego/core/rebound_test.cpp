#include "rebound.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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
    for (Eigen::Index i = 0; i < q_.cols(); ++i)
      q_.col(i) = Vec3(0.5 * static_cast<double>(i), 0.0, 1.0);
    cost_.basis = &basis_;
    cost_.samples = clearance_samples(basis_, 3, 0.0, 0.2);
    for (ClearanceSample& sample : cost_.samples) {
      sample.first_target = cost_.targets.size();
      cost_.targets.push_back({Vec3(2.0, 0.1, 1.0), Vec3::Constant(0.15), 0.15, 0.5});
      cost_.targets.push_back({Vec3(2.0, 30.0, 1.0), Vec3::Constant(0.15), 0.15, 0.5});
      sample.end_target = cost_.targets.size();
    }
  }

  planners::SplineBasis basis_;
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

TEST(PlaneCrossing, IsTheNearestCrossingInterpolatedOnItsSegment) {
  // Up to y = 1 at x = 1, back to y = 0, out to y = 3 at x = 3: the plane x = 0.5 is crossed once,
  // at (0.5, 0.5); the plane y = 0.5 three times, nearest (1.5, 0.5) to (1.6, 0.5).
  const std::vector<Vec3> polyline{Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 0, 0), Vec3(3, 3, 0)};
  EXPECT_TRUE(
      plane_crossing(polyline, Vec3(0.5, 2, 0), Vec3::UnitX())->isApprox(Vec3(0.5, 0.5, 0)));
  EXPECT_TRUE(
      plane_crossing(polyline, Vec3(1.6, 0.5, 0), Vec3::UnitY())->isApprox(Vec3(1.5, 0.5, 0)));
  EXPECT_FALSE(plane_crossing(polyline, Vec3(4, 0, 0), Vec3::UnitX()).has_value());
}

TEST(RayExit, LeavesThroughTheFirstFaceAlongTheRay) {
  const AxisAlignedBox box{Vec3(0, 0, 0), Vec3(1, 2, 3)};
  EXPECT_TRUE(ray_exit(box, Vec3(0.5, 0, 0), Vec3::UnitX()).isApprox(Vec3(1, 0, 0)));
  // Along (1, 1) / sqrt 2 from the centre the x face (1 away) comes before the y face (2 away).
  EXPECT_TRUE(ray_exit(box, Vec3::Zero(), Vec3(1, 1, 0).normalized()).isApprox(Vec3(1, 1, 0)));
  EXPECT_TRUE(ray_exit(box, Vec3(0, 0, 1), -Vec3::UnitZ()).isApprox(Vec3(0, 0, -3)));
}

TEST_F(ReboundTest, AStaticBoxOnThePathGetsPairsTowardsTheShorterDetour) {
  // Body 0 as a static box: the line y = 0 runs through it grown by the radius (y in [-0.2, 0.4]);
  // round its -y side is the shortest way (0.24 m off the line, against 0.44 m for +y, 0.34 m for
  // z).
  const AxisAlignedBox box{Vec3(2.0, 0.1, 1.0), Vec3::Constant(0.15)};
  AstarRebound astar{{0}, {box}, {}};
  astar.search.resolution = 0.05;
  astar.search.margin = 1.0;
  astar.search.inflation = 0.15 + std::sqrt(3.0) / 2.0 * 0.05;
  Rebound rebound(2, astar);
  std::vector<bool> inside;
  for (const ClearanceSample& sample : cost_.samples)
    inside.push_back(euclidean_clearance(q_.middleCols<4>(sample.segment) * sample.weights,
                                         cost_.targets[sample.first_target], nullptr) < 0.0);
  const int paired = static_cast<int>(std::count(inside.begin(), inside.end(), true));
  ASSERT_GT(paired, 0);
  EXPECT_EQ(rebound.update(q_, cost_), paired);
  const AxisAlignedBox grown{box.center, box.half_extent + Vec3::Constant(0.15)};
  for (std::size_t s = 0; s < cost_.samples.size(); ++s) {
    const ClearanceTarget& pair = cost_.targets[cost_.samples[s].first_target];
    EXPECT_EQ(!pair.push.isZero(), inside[s]) << "sample " << s;
    if (!inside[s]) continue;
    EXPECT_LT(pair.push.y(), -0.5) << pair.push.transpose();
    // p is on the grown box's surface, beyond the sample along v.
    EXPECT_NEAR(((pair.center - grown.center).cwiseAbs() - grown.half_extent).maxCoeff(), 0.0,
                1e-9);
    const Vec3 p = q_.middleCols<4>(cost_.samples[s].segment) * cost_.samples[s].weights;
    EXPECT_LT(clearance_of(p, pair, nullptr), 0.0);
  }
  // Every run has its pairs: nothing new until the path meets another box.
  EXPECT_EQ(rebound.update(q_, cost_), 0);
}

}  // namespace
TEST(Rebound, ADirectionWithRoomIsKept) {
  const Eigen::AlignedBox3d room(Vec3(-10, -10, 0.5), Vec3(10, 10, 3));
  const Vec3 down_and_forward(0.6, 0.0, -0.8);
  EXPECT_EQ(with_room(down_and_forward, Vec3(0, 0, 2), 1.0, room, Vec3::UnitY()),
            down_and_forward);  // reaches z = 1.2
}

TEST(Rebound, ADirectionIntoTheFloorLosesItsDownwardPart) {
  const Eigen::AlignedBox3d room(Vec3(-10, -10, 0.5), Vec3(10, 10, 3));
  EXPECT_TRUE(with_room(Vec3(0.6, 0.0, -0.8), Vec3(0, 0, 1), 1.0, room, Vec3::UnitY())
                  .isApprox(Vec3::UnitX()));  // would reach z = 0.2
  EXPECT_EQ(with_room(Vec3(0, 0, -1), Vec3(0, 0, 1), 1.0, room, Vec3::UnitY()), Vec3::UnitY())
      << "straight down: the fallback";
}

}  // namespace foresight::ego
