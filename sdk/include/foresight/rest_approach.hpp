// Motions that end at rest within kinematic limits: approach_at_rest() carries a motion on from any
// state (position, velocity, acceleration, jerk) and stops it exactly at a given point;
// stop_at_rest() stops it where it comes to rest most smoothly.
//
// A flight that is to be flown must end at rest, and where it was meant to: the host's final
// approach (`planning.final_approach`) ends each agent's flight at its goal with
// approach_at_rest(), and the crazyswarm output starts and stops its obstacle drones with
// stop_at_rest(). Each motion is one degree-7 piece, the septic Hermite interpolant of its two end
// states (position and three derivatives at each end), so it continues the given motion in jerk as
// well and is held exactly by a Trajectory and by the Crazyflie's firmware. Its duration is the
// shortest on a grid of RestTiming::duration_step for which every axis keeps within MotionLimits,
// checked at kLimitSamples evenly spaced instants and both ends.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "foresight/trajectory.hpp"
#include "foresight/types.hpp"

namespace foresight {

/// Per-axis bounds on |velocity|, |acceleration| and |jerk| (m/s, m/s^2, m/s^3).
struct MotionLimits {
  Vec3 velocity = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 acceleration = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 jerk = Vec3::Constant(std::numeric_limits<double>::infinity());

  /// Empty when every bound is > 0 (infinity allowed); otherwise which one is not.
  std::string problem() const {
    const char* names[3] = {"velocity", "acceleration", "jerk"};
    const Vec3* bounds[3] = {&velocity, &acceleration, &jerk};
    for (int order = 0; order < 3; ++order)
      for (int axis = 0; axis < 3; ++axis)
        if (!((*bounds[order])(axis) > 0.0))
          return std::string(names[order]) + " limit on axis " + "xyz"[axis] + " is " +
                 std::to_string((*bounds[order])(axis)) + "; it must be > 0";
    return {};
  }
};

/// How durations are searched: duration_step, 2 duration_step, ... up to max_duration.
struct RestTiming {
  double duration_step = 0.01;  ///< s, > 0
  double max_duration = 30.0;   ///< s
};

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

/// The rest position P (the value at s = 1, every derivative there 0) that minimises the
/// integral of the squared jerk of the septic with start conditions `start`: the quadratic
/// integral of (A''' + P G''')^2 over [0, 1] is smallest at P = -<A''', G'''> / <G''', G'''>.
inline double smoothest_rest(const double (&start)[4], double duration) {
  const SepticMatrix& inverse = septic_hermite_inverse();
  const double zero[4] = {0.0, 0.0, 0.0, 0.0};
  const Septic known = inverse * septic_conditions(start, zero, duration);
  const Septic unit = inverse.col(4);
  // Third derivatives, coefficients of s^0..s^4, then their inner product on [0, 1].
  auto third = [](const Septic& c) {
    Eigen::Matrix<double, 5, 1> d;
    for (int i = 0; i < 5; ++i) d(i) = c(i + 3) * (i + 3) * (i + 2) * (i + 1);
    return d;
  };
  auto inner = [](const Eigen::Matrix<double, 5, 1>& a, const Eigen::Matrix<double, 5, 1>& b) {
    double sum = 0.0;
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) sum += a(i) * b(j) / static_cast<double>(i + j + 1);
    return sum;
  };
  const auto g = third(unit);
  return -inner(third(known), g) / inner(g, g);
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

/// Instants checked against the limits, evenly spaced over a piece (both ends included).
constexpr int kLimitSamples = 200;

/// The largest |derivative| / limit over `piece` (velocity, acceleration and jerk, every axis) at
/// kLimitSamples + 1 evenly spaced instants: at most 1 when the piece keeps within `limits`.
inline double limit_ratio(const TrajectoryPiece& piece, const MotionLimits& limits) {
  const Vec3* bounds[3] = {&limits.velocity, &limits.acceleration, &limits.jerk};
  double ratio = 0.0;
  for (int sample = 0; sample <= kLimitSamples; ++sample) {
    const double tau = piece.duration * static_cast<double>(sample) / kLimitSamples;
    for (int order = 1; order <= 3; ++order)
      for (int axis = 0; axis < 3; ++axis) {
        const double value =
            std::abs(detail::polynomial_derivative(piece.position.row(axis), tau, order));
        ratio = std::max(ratio, value / (*bounds[order - 1])(axis));
      }
  }
  return ratio;
}

namespace detail {

/// Whether the state `from` itself keeps within `limits` (no piece starting there can otherwise).
inline bool within(const TrajectoryPoint& from, const MotionLimits& limits) {
  return (from.velocity.cwiseAbs().array() <= limits.velocity.array()).all() &&
         (from.acceleration.cwiseAbs().array() <= limits.acceleration.array()).all() &&
         (from.jerk.cwiseAbs().array() <= limits.jerk.array()).all();
}

/// The first duration on the timing's grid whose piece from `from` (made by `make`) keeps within
/// `limits`.
template <typename MakePiece>
std::optional<TrajectoryPiece> shortest_within(const TrajectoryPoint& from,
                                               const MotionLimits& limits, const RestTiming& timing,
                                               MakePiece make) {
  if (!limits.problem().empty() || !(timing.duration_step > 0.0) || !within(from, limits))
    return std::nullopt;
  const auto steps = static_cast<long>(std::floor(timing.max_duration / timing.duration_step));
  for (long k = 1; k <= steps; ++k) {
    TrajectoryPiece piece = make(static_cast<double>(k) * timing.duration_step);
    if (piece.position.allFinite() && limit_ratio(piece, limits) <= 1.0 + 1e-12) return piece;
  }
  return std::nullopt;
}

/// The point at rest at `position` with heading `yaw`.
inline TrajectoryPoint rest_at(const Vec3& position, double yaw) {
  TrajectoryPoint rest;
  rest.position = position;
  rest.yaw = yaw;
  return rest;
}

}  // namespace detail

/// The shortest (on the timing's grid) degree-7 piece from `from` at from.time to rest at `goal`
/// that keeps within `limits`; its heading comes to rest where its yaw rate takes it smoothly.
/// nullopt when no duration up to timing.max_duration keeps within the limits (e.g. `from`
/// itself breaks them, or is too fast to stop in time), or when the limits are not all > 0.
inline std::optional<TrajectoryPiece> approach_at_rest(const TrajectoryPoint& from,
                                                       const Vec3& goal, const MotionLimits& limits,
                                                       const RestTiming& timing = {}) {
  return detail::shortest_within(from, limits, timing, [&](double duration) {
    const double yaw[4] = {from.yaw, from.yaw_rate, 0.0, 0.0};
    return septic_hermite_piece(from, detail::rest_at(goal, detail::smoothest_rest(yaw, duration)),
                                from.time, duration);
  });
}

/// The shortest (on the timing's grid) degree-7 piece from `from` at from.time to rest, at the
/// point where stopping has the least integrated squared jerk, that keeps within `limits`.
/// nullopt as approach_at_rest().
inline std::optional<TrajectoryPiece> stop_at_rest(const TrajectoryPoint& from,
                                                   const MotionLimits& limits,
                                                   const RestTiming& timing = {}) {
  return detail::shortest_within(from, limits, timing, [&](double duration) {
    Vec3 rest;
    for (int axis = 0; axis < 3; ++axis) {
      const double start[4] = {from.position(axis), from.velocity(axis), from.acceleration(axis),
                               from.jerk(axis)};
      rest(axis) = detail::smoothest_rest(start, duration);
    }
    const double yaw[4] = {from.yaw, from.yaw_rate, 0.0, 0.0};
    return septic_hermite_piece(from, detail::rest_at(rest, detail::smoothest_rest(yaw, duration)),
                                from.time, duration);
  });
}

}  // namespace foresight
