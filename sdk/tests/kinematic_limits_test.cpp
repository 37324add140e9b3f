// Kinematic limits: the peaks of trajectories whose maxima are known in closed form, and the
// message limit_violation() gives for each limit a trajectory breaks.
#include "foresight/kinematic_limits.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace foresight {
namespace {

using ::testing::HasSubstr;

// D (10 s^3 - 15 s^4 + 6 s^5), s = t / T, along `direction`: peak speed 1.875 D / T, peak
// acceleration 10 / sqrt(3) D / T^2, peak jerk 60 D / T^3 (at both ends).
Trajectory rest_to_rest(const Vec3& displacement, double duration, double start = 2.0) {
  TrajectoryPiece piece;
  piece.start_time = start;
  piece.duration = duration;
  piece.position.col(3) = 10.0 * displacement / std::pow(duration, 3);
  piece.position.col(4) = -15.0 * displacement / std::pow(duration, 4);
  piece.position.col(5) = 6.0 * displacement / std::pow(duration, 5);
  return Trajectory({piece});
}

TEST(KinematicLimits, PeaksOfTheMinimumJerkQuinticInClosedForm) {
  const Vec3 d(3.0, 4.0, 0.0);  // |d| = 5
  const double T = 2.0;
  const TrajectoryPeaks p = peaks(rest_to_rest(d, T));
  EXPECT_NEAR(p.velocity.norm, 1.875 * 5.0 / T, 1e-12);
  EXPECT_NEAR(p.acceleration.norm, 10.0 / std::sqrt(3.0) * 5.0 / (T * T), 1e-12);
  EXPECT_NEAR(p.jerk.norm, 60.0 * 5.0 / (T * T * T), 1e-12);
  EXPECT_NEAR(p.velocity.axis.x(), 1.875 * 3.0 / T, 1e-12);
  EXPECT_NEAR(p.velocity.axis.y(), 1.875 * 4.0 / T, 1e-12);
  EXPECT_EQ(p.velocity.axis.z(), 0.0);
}

TEST(KinematicLimits, PeaksCoverEveryPieceAndAHoldHasNone) {
  const Trajectory slow = rest_to_rest(Vec3(1.0, 0.0, 0.0), 2.0);
  const Trajectory both =
      slow.spliced(slow.end_time(), rest_to_rest(Vec3(0.0, 2.0, 0.0), 1.0, slow.end_time()));
  EXPECT_NEAR(peaks(both).velocity.norm, 1.875 * 2.0, 1e-12);
  const TrajectoryPeaks hold = peaks(Trajectory::hold(1.0, Vec3(1.0, 2.0, 3.0)));
  EXPECT_EQ(hold.velocity.norm, 0.0);
  EXPECT_EQ(hold.acceleration.norm, 0.0);
}

TEST(KinematicLimits, TheLimitRatioIsTheLargestPeakOverItsLimit) {
  const Trajectory flight = rest_to_rest(Vec3(3.0, 4.0, 0.0), 2.0);
  KinematicLimits limits;
  EXPECT_EQ(limit_ratio(flight, limits), 0.0) << "no limit, nothing counts";
  limits.max_speed = 9.375;  // peak speed 4.6875 m/s: ratio 0.5
  EXPECT_NEAR(limit_ratio(flight, limits), 0.5, 1e-12);
  limits.max_axis_acceleration.x() = 1.0;  // peak along x 10 / sqrt(3) 3 / 4 m/s^2
  EXPECT_NEAR(limit_ratio(flight, limits), 10.0 / std::sqrt(3.0) * 0.75, 1e-12);
  limits.max_jerk = 60.0 * 5.0 / 8.0;  // the jerk norm's peak, exactly: ratio 1
  limits.max_axis_acceleration.x() = 100.0;
  EXPECT_NEAR(limit_ratio(flight, limits), 1.0, 1e-12);
}

TEST(KinematicLimits, NamesTheFirstLimitBrokenAndHowFar) {
  const Trajectory flight = rest_to_rest(Vec3(3.0, 4.0, 0.0), 2.0);  // peak speed 4.6875 m/s
  KinematicLimits limits;
  EXPECT_EQ(limit_violation(flight, limits), "") << "no limit, nothing broken";
  limits.max_speed = 4.0;
  EXPECT_THAT(limit_violation(flight, limits),
              HasSubstr("the speed peaks at 4.6875 m/s, above its limit 4 m/s"));
  limits.max_speed = 4.6875;
  EXPECT_EQ(limit_violation(flight, limits), "") << "a peak at the limit keeps it";
  limits.max_axis_velocity.y() = 3.5;  // peak along y: 3.75 m/s
  EXPECT_THAT(limit_violation(flight, limits), HasSubstr("the velocity along y peaks at 3.75"));
  limits = KinematicLimits();
  limits.max_jerk = 10.0;  // peak 37.5 m/s^3
  EXPECT_THAT(limit_violation(flight, limits), HasSubstr("the jerk peaks at 37.5 m/s^3"));
  limits = KinematicLimits();
  limits.max_axis_acceleration.x() = 1.0;
  EXPECT_THAT(limit_violation(flight, limits), HasSubstr("the acceleration along x"));
}

}  // namespace
}  // namespace foresight
