#include "foresight/minimum_jerk.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace foresight {
namespace {

const double kPeakSpeedFactor = 1.875;                         // peak |v| = 1.875 D / T
const double kPeakAccelerationFactor = 10.0 / std::sqrt(3.0);  // peak |a| = 5.7735 D / T^2

FlightStart at_rest(const Vec3& position) { return {position, Vec3::Zero(), Vec3::Zero()}; }

struct SampledPeaks {
  double speed = 0.0;
  double acceleration = 0.0;
};

SampledPeaks sample_peaks(const Trajectory& trajectory, int samples) {
  SampledPeaks peaks;
  const double t0 = trajectory.start_time();
  const double duration = trajectory.end_time() - t0;
  for (int i = 0; i <= samples; ++i) {
    const TrajectoryPoint p = trajectory.at(t0 + duration * i / samples);
    peaks.speed = std::max(peaks.speed, p.velocity.norm());
    peaks.acceleration = std::max(peaks.acceleration, p.acceleration.norm());
  }
  return peaks;
}

TEST(MinimumJerk, RestToRestIsTheClassicQuintic) {
  const Vec3 from(1.0, 2.0, 3.0);
  const Vec3 goal(4.0, -2.0, 3.0);
  const Vec3 distance = goal - from;
  const double T = 2.0;
  const TrajectoryPiece piece = minimum_jerk_piece(5.0, at_rest(from), goal, T);
  EXPECT_DOUBLE_EQ(piece.start_time, 5.0);
  EXPECT_DOUBLE_EQ(piece.duration, T);
  for (int axis = 0; axis < 3; ++axis) {
    const double d = distance(axis);
    EXPECT_DOUBLE_EQ(piece.position(axis, 0), from(axis));
    EXPECT_DOUBLE_EQ(piece.position(axis, 1), 0.0);
    EXPECT_DOUBLE_EQ(piece.position(axis, 2), 0.0);
    EXPECT_NEAR(piece.position(axis, 3), 10.0 * d / std::pow(T, 3), 1e-14);
    EXPECT_NEAR(piece.position(axis, 4), -15.0 * d / std::pow(T, 4), 1e-14);
    EXPECT_NEAR(piece.position(axis, 5), 6.0 * d / std::pow(T, 5), 1e-14);
    EXPECT_DOUBLE_EQ(piece.position(axis, 6), 0.0);
    EXPECT_DOUBLE_EQ(piece.position(axis, 7), 0.0);
  }
}

TEST(MinimumJerk, RestToRestPeaksInClosedForm) {
  const Vec3 goal(3.0, 4.0, 0.0);  // D = 5
  const double T = 2.5;
  const PeakKinematics peaks = peak_kinematics(at_rest(Vec3::Zero()), goal, T);
  EXPECT_NEAR(peaks.speed, kPeakSpeedFactor * 5.0 / T, 1e-12);
  EXPECT_NEAR(peaks.acceleration, kPeakAccelerationFactor * 5.0 / (T * T), 1e-12);
}

// Speed binds when D / v_max dominates: T = 1.875 D / v_max.
TEST(MinimumJerk, LongFlightIsSpeedLimited) {
  const KinematicLimits limits{10.0, 20.0};
  const Vec3 goal(90.0, 0.0, 0.0);
  const DurationSearch search =
      shortest_feasible_duration(at_rest(Vec3::Zero()), goal, limits, Deadline::never());
  ASSERT_TRUE(search.duration);
  const double expected = kPeakSpeedFactor * 90.0 / 10.0;  // 16.875 s
  ASSERT_GT(expected, std::sqrt(kPeakAccelerationFactor * 90.0 / 20.0));
  EXPECT_NEAR(*search.duration, expected, 2.0 * kDurationTolerance * expected);
  EXPECT_GE(*search.duration, expected * (1.0 - 1e-12));
}

// Acceleration binds on a short hop: T = sqrt(5.7735 D / a_max), on a diagonal so that the norm
// (not an axis) is what is limited.
TEST(MinimumJerk, ShortHopIsAccelerationLimited) {
  const KinematicLimits limits{10.0, 20.0};
  const Vec3 goal = Vec3(1.0, 1.0, 1.0).normalized();  // D = 1
  const DurationSearch search =
      shortest_feasible_duration(at_rest(Vec3::Zero()), goal, limits, Deadline::never());
  ASSERT_TRUE(search.duration);
  const double expected = std::sqrt(kPeakAccelerationFactor * 1.0 / 20.0);
  ASSERT_GT(expected, kPeakSpeedFactor * 1.0 / 10.0);
  EXPECT_NEAR(*search.duration, expected, 2.0 * kDurationTolerance * expected);
}

class MovingStart : public ::testing::Test {
 protected:
  const KinematicLimits limits_{10.0, 20.0};
  const FlightStart start_{Vec3(0.0, 0.0, 1.0), Vec3(4.0, -3.0, 1.0), Vec3(-2.0, 5.0, 0.5)};
  const Vec3 goal_{20.0, 5.0, 2.0};
};

TEST_F(MovingStart, StartsOnTheStateAndEndsAtRestAtTheGoal) {
  const DurationSearch search =
      shortest_feasible_duration(start_, goal_, limits_, Deadline::never());
  ASSERT_TRUE(search.duration);
  const Trajectory flight({minimum_jerk_piece(3.0, start_, goal_, *search.duration)});
  const TrajectoryPoint begin = flight.at(3.0);
  EXPECT_TRUE(begin.position.isApprox(start_.position, 1e-14));
  EXPECT_TRUE(begin.velocity.isApprox(start_.velocity, 1e-14));
  EXPECT_TRUE(begin.acceleration.isApprox(start_.acceleration, 1e-14));
  const TrajectoryPoint end = flight.at(flight.end_time());
  EXPECT_LT((end.position - goal_).norm(), 1e-9);
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_LT(end.acceleration.norm(), 1e-9);
}

TEST_F(MovingStart, RespectsTheLimitsOnADenseSample) {
  const DurationSearch search =
      shortest_feasible_duration(start_, goal_, limits_, Deadline::never());
  ASSERT_TRUE(search.duration);
  const Trajectory flight({minimum_jerk_piece(0.0, start_, goal_, *search.duration)});
  const SampledPeaks peaks = sample_peaks(flight, 10000);
  EXPECT_LE(peaks.speed, limits_.max_speed * (1.0 + kLimitTolerance));
  EXPECT_LE(peaks.acceleration, limits_.max_acceleration * (1.0 + kLimitTolerance));
  // One of them is at its limit: the duration is not padded.
  EXPECT_GT(
      std::max(peaks.speed / limits_.max_speed, peaks.acceleration / limits_.max_acceleration),
      1.0 - 1e-4);
}

TEST_F(MovingStart, ShorterDurationViolatesALimit) {
  const DurationSearch search =
      shortest_feasible_duration(start_, goal_, limits_, Deadline::never());
  ASSERT_TRUE(search.duration);
  const double shorter = *search.duration * (1.0 - 1e-3);
  const Trajectory flight({minimum_jerk_piece(0.0, start_, goal_, shorter)});
  const SampledPeaks peaks = sample_peaks(flight, 10000);
  EXPECT_TRUE(peaks.speed > limits_.max_speed || peaks.acceleration > limits_.max_acceleration)
      << "speed " << peaks.speed << ", acceleration " << peaks.acceleration;
}

TEST(MinimumJerk, RestToRestDurationIsMinimal) {
  const KinematicLimits limits{10.0, 20.0};
  for (const Vec3& goal : {Vec3(90.0, 0.0, 0.0), Vec3(0.5, 0.0, 0.0)}) {
    const DurationSearch search =
        shortest_feasible_duration(at_rest(Vec3::Zero()), goal, limits, Deadline::never());
    ASSERT_TRUE(search.duration);
    const PeakKinematics peaks =
        peak_kinematics(at_rest(Vec3::Zero()), goal, *search.duration * (1.0 - 1e-3));
    EXPECT_TRUE(peaks.speed > limits.max_speed || peaks.acceleration > limits.max_acceleration);
  }
}

// A feasible hint longer than the answer still leads to the shortest duration.
TEST(MinimumJerk, HintDoesNotPadTheDuration) {
  const KinematicLimits limits{10.0, 20.0};
  const Vec3 goal(90.0, 0.0, 0.0);
  const double expected = kPeakSpeedFactor * 90.0 / 10.0;
  const DurationSearch search = shortest_feasible_duration(at_rest(Vec3::Zero()), goal, limits,
                                                           Deadline::never(), 5.0 * expected);
  ASSERT_TRUE(search.duration);
  EXPECT_NEAR(*search.duration, expected, 2.0 * kDurationTolerance * expected);
}

TEST(MinimumJerk, StartFasterThanTheLimitHasNoFeasibleDuration) {
  const KinematicLimits limits{10.0, 20.0};
  const FlightStart start{Vec3::Zero(), Vec3(20.0, 0.0, 0.0), Vec3::Zero()};
  const DurationSearch search =
      shortest_feasible_duration(start, Vec3(100.0, 0.0, 0.0), limits, Deadline::never());
  EXPECT_FALSE(search.duration);
  EXPECT_FALSE(search.deadline_expired);
}

TEST(MinimumJerk, ExpiredDeadlineBeforeABracketFindsNothing) {
  const KinematicLimits limits{10.0, 20.0};
  // The first guess (D / v_max) is too short for the acceleration limit, so the search grows.
  const FlightStart start{Vec3::Zero(), Vec3(-9.0, 0.0, 0.0), Vec3::Zero()};
  const DurationSearch search =
      shortest_feasible_duration(start, Vec3(100.0, 0.0, 0.0), limits, Deadline::in_seconds(0.0));
  EXPECT_FALSE(search.duration);
  EXPECT_TRUE(search.deadline_expired);
}

// From v0 with no acceleration the stop is v0 (1 - 3 s^2 + 2 s^3): peak acceleration 1.5 v0 / T at
// s = 1/2, so the acceleration limit gives T = 1.5 v0 / a_max, and it rests at p0 + v0 T / 2.
TEST(MinimumJerkStop, StopsFromCruiseInClosedForm) {
  KinematicLimits limits;
  limits.max_speed = 10.0;
  limits.max_acceleration = 3.0;
  TrajectoryPoint from;
  from.time = 4.0;
  from.position = Vec3(1.0, 2.0, 1.0);
  from.velocity = Vec3(6.0, 0.0, 0.0);
  from.yaw = 0.5;
  const std::optional<Trajectory> stop = stop_at_rest(from, limits);
  ASSERT_TRUE(stop);
  const double T = 1.5 * 6.0 / 3.0;
  EXPECT_NEAR(stop->end_time() - 4.0, T, 2.0 * kDurationTolerance * T);
  const TrajectoryPoint end = stop->at(stop->end_time());
  EXPECT_TRUE(end.position.isApprox(Vec3(1.0 + 6.0 * T / 2.0, 2.0, 1.0), 1e-6));
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_LT(end.acceleration.norm(), 1e-9);
  const TrajectoryPoint start = stop->at(4.0);
  EXPECT_TRUE(start.velocity.isApprox(from.velocity, 1e-12));
  EXPECT_EQ(start.yaw, 0.5);
  EXPECT_EQ(limit_violation(*stop, limits, 1e-6), "");
}

// With an acceleration at the start the stop point moves by a T^2 / 12 (the free-end optimum).
TEST(MinimumJerkStop, TheStopPointIsTheFreeEndOptimum) {
  const FlightStart start{Vec3::Zero(), Vec3(2.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0)};
  const double T = 3.0;
  const Vec3 rest = minimum_jerk_stop_point(start, T);
  EXPECT_TRUE(rest.isApprox(Vec3(3.0, 0.75, 0.0), 1e-15));
  // The quintic to that point has no s^5 term: the optimal jerk is linear in time.
  const TrajectoryPiece piece = minimum_jerk_piece(0.0, start, rest, T);
  EXPECT_LT(piece.position.col(5).norm(), 1e-12);
}

TEST(MinimumJerkStop, AtRestItHoldsAndFasterThanTheLimitItCannotStop) {
  KinematicLimits limits;
  limits.max_speed = 1.0;
  limits.max_acceleration = 1.0;
  TrajectoryPoint from;
  from.time = 2.0;
  from.position = Vec3(1.0, 1.0, 1.0);
  const std::optional<Trajectory> hold = stop_at_rest(from, limits);
  ASSERT_TRUE(hold);
  EXPECT_EQ(hold->start_time(), 2.0);
  EXPECT_EQ(hold->end_time(), 2.0);
  from.velocity = Vec3(2.0, 0.0, 0.0);  // already above max_speed at the start
  EXPECT_FALSE(stop_at_rest(from, limits));
}

TEST(MinimumJerkFlight, FliesToRestWithinEveryKindOfLimit) {
  KinematicLimits limits;
  limits.max_speed = 5.0;
  limits.max_acceleration = 4.0;
  limits.max_jerk = 6.0;
  limits.max_axis_velocity = Vec3(3.0, 5.0, 5.0);
  TrajectoryPoint from;
  from.time = 1.0;
  from.position = Vec3(0.0, 0.0, 1.0);
  from.velocity = Vec3(1.0, 0.5, 0.0);
  const Vec3 goal(12.0, 4.0, 2.0);
  const std::optional<Trajectory> flight = flight_to_rest(from, goal, limits);
  ASSERT_TRUE(flight);
  EXPECT_EQ(limit_violation(*flight, limits, 1e-6), "");
  EXPECT_LT((flight->position(flight->end_time()) - goal).norm(), 1e-9);
  // One limit binds: 1% faster breaks one.
  const double T = flight->end_time() - 1.0;
  const Trajectory faster({minimum_jerk_piece(1.0, FlightStart::of(from), goal, 0.99 * T)});
  EXPECT_NE(limit_violation(faster, limits, 1e-6), "");
}

TEST(MinimumJerkFlight, NothingFromOrToAPointThatIsNotFinite) {
  KinematicLimits limits;
  limits.max_speed = 5.0;
  limits.max_acceleration = 4.0;
  TrajectoryPoint from;
  EXPECT_FALSE(flight_to_rest(from, Vec3(std::nan(""), 0.0, 0.0), limits));
  from.velocity.y() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(flight_to_rest(from, Vec3::Ones(), limits));
  EXPECT_FALSE(stop_at_rest(from, limits));
}

}  // namespace
}  // namespace foresight
