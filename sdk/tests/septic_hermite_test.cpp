// septic_hermite.hpp: the septic Hermite piece meets both end states in position and three
// derivatives, and from rest to rest it is the closed-form septic.
#include "foresight/septic_hermite.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace foresight
