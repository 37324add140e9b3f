// rest_approach.hpp: the septic Hermite piece meets its end states, approach_at_rest() ends at the
// goal at rest within the limits in the shortest grid duration, stop_at_rest() stops where the
// integrated squared jerk is least, and impossible requests are refused.
#include "foresight/rest_approach.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace foresight {
namespace {

TrajectoryPoint moving_state() {
  TrajectoryPoint from;
  from.time = 3.0;
  from.position = Vec3(2.45, 0.02, 1.06);
  from.velocity = Vec3(0.35, -0.05, 0.1);
  from.acceleration = Vec3(-0.8, 0.1, -0.2);
  from.jerk = Vec3(1.0, 0.0, 0.5);
  from.yaw = 0.1;
  from.yaw_rate = 0.05;
  return from;
}

double derivative(const TrajectoryPiece& piece, int axis, double tau, int order) {
  return detail::polynomial_derivative(piece.position.row(axis), tau, order);
}

TEST(SepticHermitePiece, MeetsBothEndStatesInPositionAndThreeDerivatives) {
  const TrajectoryPoint from = moving_state();
  TrajectoryPoint to;
  to.position = Vec3(2.6, 0.0, 1.1);
  to.velocity = Vec3(0.1, 0.2, -0.3);
  to.acceleration = Vec3(0.5, -0.5, 0.25);
  to.jerk = Vec3(-2.0, 1.0, 0.0);
  to.yaw = 0.3;
  const TrajectoryPiece piece = septic_hermite_piece(from, to, 3.0, 0.7);
  EXPECT_EQ(piece.start_time, 3.0);
  EXPECT_EQ(piece.duration, 0.7);
  const Vec3* start[4] = {&from.position, &from.velocity, &from.acceleration, &from.jerk};
  const Vec3* end[4] = {&to.position, &to.velocity, &to.acceleration, &to.jerk};
  for (int order = 0; order < 4; ++order)
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(derivative(piece, axis, 0.0, order), (*start[order])(axis), 1e-10);
      EXPECT_NEAR(derivative(piece, axis, 0.7, order), (*end[order])(axis), 1e-8);
    }
  EXPECT_NEAR(detail::polynomial_derivative(piece.yaw, 0.0, 1), 0.05, 1e-12);
  EXPECT_NEAR(detail::polynomial_derivative(piece.yaw, 0.7, 0), 0.3, 1e-10);
}

TEST(SepticHermitePiece, RestToRestIsTheClosedFormSeptic) {
  // From rest at 0 to rest at 1 over 1 s: x(s) = 35 s^4 - 84 s^5 + 70 s^6 - 20 s^7.
  TrajectoryPoint from;
  TrajectoryPoint to;
  to.position = Vec3(1.0, 0.0, 0.0);
  const TrajectoryPiece piece = septic_hermite_piece(from, to, 0.0, 1.0);
  const double expected[8] = {0, 0, 0, 0, 35, -84, 70, -20};
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(piece.position(0, k), expected[k], 1e-9) << k;
}

TEST(ApproachAtRest, EndsAtTheGoalAtRestWithinTheLimitsInTheShortestGridDuration) {
  const TrajectoryPoint from = moving_state();
  const Vec3 goal(2.6, 0.0, 1.1);
  MotionLimits limits;
  limits.velocity = Vec3::Constant(1.0);
  limits.acceleration = Vec3::Constant(2.0);
  limits.jerk = Vec3::Constant(5.0);
  const std::optional<TrajectoryPiece> piece = approach_at_rest(from, goal, limits);
  ASSERT_TRUE(piece);
  EXPECT_EQ(piece->start_time, 3.0);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(derivative(*piece, axis, piece->duration, 0), goal(axis), 1e-9);
    for (int order = 1; order < 4; ++order)
      EXPECT_NEAR(derivative(*piece, axis, piece->duration, order), 0.0, 1e-8);
    EXPECT_NEAR(derivative(*piece, axis, 0.0, 3), from.jerk(axis), 1e-10) << "continues in jerk";
  }
  EXPECT_LE(limit_ratio(*piece, limits), 1.0);
  // One grid step shorter breaks a limit.
  const double yaw[4] = {from.yaw, from.yaw_rate, 0.0, 0.0};
  const double shorter = piece->duration - 0.01;
  const TrajectoryPiece faster = septic_hermite_piece(
      from, detail::rest_at(goal, detail::smoothest_rest(yaw, shorter)), 3.0, shorter);
  EXPECT_GT(limit_ratio(faster, limits), 1.0);
}

TEST(StopAtRest, StopsWhereTheIntegratedSquaredJerkIsLeast) {
  TrajectoryPoint from;
  from.velocity = Vec3(1.2, 0.0, 0.0);
  MotionLimits limits;
  limits.acceleration = Vec3::Constant(2.0);
  limits.jerk = Vec3::Constant(10.0);
  const std::optional<TrajectoryPiece> piece = stop_at_rest(from, limits);
  ASSERT_TRUE(piece);
  EXPECT_LE(limit_ratio(*piece, limits), 1.0);
  for (int order = 1; order < 4; ++order)
    EXPECT_NEAR(derivative(*piece, 0, piece->duration, order), 0.0, 1e-8);
  // Moving the rest point either way raises the jerk integral (Simpson's rule, 400 intervals).
  const double rest = derivative(*piece, 0, piece->duration, 0);
  auto jerk_integral = [&](double end) {
    TrajectoryPoint to;
    to.position = Vec3(end, 0.0, 0.0);
    const TrajectoryPiece p = septic_hermite_piece(from, to, 0.0, piece->duration);
    double sum = 0.0;
    const int n = 400;
    for (int i = 0; i <= n; ++i) {
      const double j = derivative(p, 0, piece->duration * i / n, 3);
      sum += (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * j * j;
    }
    return sum * piece->duration / (3.0 * n);
  };
  EXPECT_LT(jerk_integral(rest), jerk_integral(rest + 1e-3));
  EXPECT_LT(jerk_integral(rest), jerk_integral(rest - 1e-3));
  EXPECT_GT(rest, 0.0) << "it stops ahead, in the direction it was moving";
}

TEST(ApproachAtRest, RefusesWhatNoDurationCanMeet) {
  MotionLimits limits;
  limits.velocity = Vec3::Constant(1.0);
  limits.acceleration = Vec3::Constant(2.0);
  limits.jerk = Vec3::Constant(5.0);
  TrajectoryPoint fast;
  fast.velocity = Vec3(1.5, 0.0, 0.0);  // already beyond v_max
  EXPECT_FALSE(approach_at_rest(fast, Vec3(1, 0, 0), limits));
  MotionLimits broken = limits;
  broken.jerk.y() = 0.0;
  EXPECT_EQ(broken.problem(), "jerk limit on axis y is 0.000000; it must be > 0");
  EXPECT_FALSE(approach_at_rest(TrajectoryPoint{}, Vec3(1, 0, 0), broken));
  RestTiming short_timing;
  short_timing.max_duration = 0.2;
  EXPECT_FALSE(approach_at_rest(TrajectoryPoint{}, Vec3(3, 0, 0), limits, short_timing))
      << "3 m at 1 m/s takes longer than 0.2 s";
}

}  // namespace
}  // namespace foresight
