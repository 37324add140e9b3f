// The septic Hermite piece: the degree-7 polynomial over a given duration whose position and first
// three derivatives equal given states at both ends.
//
// It joins two states of a smooth motion continuously in position, velocity, acceleration and
// jerk, which a quintic cannot (minimum_jerk.hpp's flights match three derivatives at the start
// and end at rest); the crazyswarm output fits the obstacles' true paths with it, piece by piece,
// for the obstacle drones to fly. Degree 7 is what a Trajectory and the Crazyflie's firmware hold.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include "foresight/trajectory.hpp"
#include "foresight/types.hpp"

namespace foresight {

namespace detail {

using Septic = Eigen::Matrix<double, TrajectoryPiece::kCoefficients, 1>;
using SepticMatrix =
    Eigen::Matrix<double, TrajectoryPiece::kCoefficients, TrajectoryPiece::kCoefficients>;

/// Maps the end conditions (d^k/ds^k at s = 0 for k = 0..3, then at s = 1) to the coefficients
/// of the degree-7 polynomial in s in [0, 1] that meets them.
inline const SepticMatrix& septic_hermite_inverse() {
  static const SepticMatrix inverse = [] {
    SepticMatrix conditions = SepticMatrix::Zero();
    for (int order = 0; order < 4; ++order)
      for (int k = order; k < TrajectoryPiece::kCoefficients; ++k) {
        double falling = 1.0;
        for (int j = 0; j < order; ++j) falling *= static_cast<double>(k - j);
        if (k == order) conditions(order, k) = falling;  // at s = 0 only s^order survives
        conditions(4 + order, k) = falling;              // at s = 1 every power is 1
      }
    return SepticMatrix(conditions.fullPivLu().inverse());
  }();
  return inverse;
}

/// Coefficients in tau = s * duration of the polynomial in s with coefficients `in_s`.
inline Septic in_local_time(const Septic& in_s, double duration) {
  Septic out = in_s;
  double scale = 1.0;
  for (int k = 0; k < TrajectoryPiece::kCoefficients; ++k) {
    out(k) /= scale;
    scale *= duration;
  }
  return out;
}

/// The end conditions in s of one axis: derivative k of the motion times duration^k.
inline Septic septic_conditions(const double (&start)[4], const double (&end)[4], double duration) {
  Septic b;
  double scale = 1.0;
  for (int k = 0; k < 4; ++k) {
    b(k) = start[k] * scale;
    b(4 + k) = end[k] * scale;
    scale *= duration;
  }
  return b;
}

}  // namespace detail

/// The degree-7 piece over [start_time, start_time + duration] whose position and first three
/// derivatives equal `from`'s at its start and `to`'s at its end (the points' times are ignored).
/// Yaw goes from from.yaw (with from.yaw_rate) to to.yaw (with to.yaw_rate), higher yaw
/// derivatives 0 at both ends. `duration` must be > 0.
inline TrajectoryPiece septic_hermite_piece(const TrajectoryPoint& from, const TrajectoryPoint& to,
                                            double start_time, double duration) {
  const detail::SepticMatrix& inverse = detail::septic_hermite_inverse();
  TrajectoryPiece piece;
  piece.start_time = start_time;
  piece.duration = duration;
  for (int axis = 0; axis < 3; ++axis) {
    const double start[4] = {from.position(axis), from.velocity(axis), from.acceleration(axis),
                             from.jerk(axis)};
    const double end[4] = {to.position(axis), to.velocity(axis), to.acceleration(axis),
                           to.jerk(axis)};
    piece.position.row(axis) =
        detail::in_local_time(inverse * detail::septic_conditions(start, end, duration), duration)
            .transpose();
  }
  const double yaw_start[4] = {from.yaw, from.yaw_rate, 0.0, 0.0};
  const double yaw_end[4] = {to.yaw, to.yaw_rate, 0.0, 0.0};
  piece.yaw = detail::in_local_time(
                  inverse * detail::septic_conditions(yaw_start, yaw_end, duration), duration)
                  .transpose();
  return piece;
}

}  // namespace foresight
