// Kinematic limits and the exact check of a trajectory against them.
//
// A planner promises limits on the motions it plans: on norms (|v| <= max_speed, as the direct
// planner and EGO bound them) or per axis (|v_x| <= v_max_x, as MADER's box constraints do), for
// velocity, acceleration and jerk. peaks() finds the largest value of each over a whole
// trajectory exactly (detail/peak_norm.hpp: the end points and every critical point of each
// piece), so limit_violation() neither misses a peak between samples nor flags rounding: it allows
// a relative `tolerance`; limit_ratio() says how close to its limits a trajectory comes. The
// planner conformance suite checks every candidate with limit_violation(), and a planner can check
// its own before returning them.
#pragma once

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>

#include "foresight/detail/peak_norm.hpp"
#include "foresight/trajectory.hpp"
#include "foresight/types.hpp"

namespace foresight {

/// What a planner may not exceed; infinity (the default) leaves a quantity unbounded.
struct KinematicLimits {
  double max_speed = std::numeric_limits<double>::infinity();                        ///< m/s, |v|
  double max_acceleration = std::numeric_limits<double>::infinity();                 ///< m/s^2, |a|
  double max_jerk = std::numeric_limits<double>::infinity();                         ///< m/s^3, |j|
  Vec3 max_axis_velocity = Vec3::Constant(std::numeric_limits<double>::infinity());  ///< |v_i|
  Vec3 max_axis_acceleration = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max_axis_jerk = Vec3::Constant(std::numeric_limits<double>::infinity());
};

/// The largest norm and the largest absolute value per axis of one derivative.
struct DerivativePeak {
  double norm = 0.0;
  Vec3 axis = Vec3::Zero();
};

/// The peaks of velocity, acceleration and jerk over a trajectory's time span.
struct TrajectoryPeaks {
  DerivativePeak velocity;
  DerivativePeak acceleration;
  DerivativePeak jerk;
};

namespace detail {

/// The order-th derivative of `piece` in normalised time s = tau / duration, scaled back to
/// physical units: d^order x / dt^order = V(s), s in [0, 1].
inline VectorPolynomial piece_derivative(const TrajectoryPiece& piece, int order) {
  int degree = TrajectoryPiece::kMaxDegree;
  while (degree > 0 && (piece.position.col(degree).array() == 0.0).all()) --degree;
  const int columns = std::max(1, degree - order + 1);
  VectorPolynomial v = VectorPolynomial::Zero(3, columns);
  for (int k = order; k <= degree; ++k) {
    double falling = 1.0;
    for (int j = 0; j < order; ++j) falling *= static_cast<double>(k - j);
    double power = 1.0;  // duration^(k - order)
    for (int j = 0; j < k - order; ++j) power *= piece.duration;
    v.col(k - order) = falling * power * piece.position.col(k);
  }
  return v;
}

inline DerivativePeak peak_of(const VectorPolynomial& v) {
  DerivativePeak peak;
  peak.norm = peak_norm_on_unit_interval(v);
  for (int axis = 0; axis < 3; ++axis) peak.axis(axis) = peak_component_on_unit_interval(v, axis);
  return peak;
}

inline void raise(DerivativePeak& peak, const DerivativePeak& other) {
  peak.norm = std::max(peak.norm, other.norm);
  peak.axis = peak.axis.cwiseMax(other.axis);
}

inline std::string excess(const char* what, double value, double limit, const char* unit,
                          double tolerance) {
  if (value <= limit * (1.0 + tolerance)) return {};
  char text[160];
  std::snprintf(text, sizeof text, "%s peaks at %.6g %s, above its limit %.6g %s", what, value,
                unit, limit, unit);
  return text;
}

}  // namespace detail

/// The peaks of `trajectory` over its span (outside it the trajectory is at rest).
inline TrajectoryPeaks peaks(const Trajectory& trajectory) {
  TrajectoryPeaks result;
  for (const TrajectoryPiece& piece : trajectory.pieces()) {
    detail::raise(result.velocity, detail::peak_of(detail::piece_derivative(piece, 1)));
    detail::raise(result.acceleration, detail::peak_of(detail::piece_derivative(piece, 2)));
    detail::raise(result.jerk, detail::peak_of(detail::piece_derivative(piece, 3)));
  }
  return result;
}

/// Which limit `trajectory` exceeds by more than the relative `tolerance`, and by how much, or an
/// empty string when it keeps every one.
inline std::string limit_violation(const Trajectory& trajectory, const KinematicLimits& limits,
                                   double tolerance = 1e-6) {
  const TrajectoryPeaks p = peaks(trajectory);
  static constexpr const char* kAxes[3] = {"x", "y", "z"};
  std::string problem =
      detail::excess("the speed", p.velocity.norm, limits.max_speed, "m/s", tolerance);
  if (problem.empty())
    problem = detail::excess("the acceleration", p.acceleration.norm, limits.max_acceleration,
                             "m/s^2", tolerance);
  if (problem.empty())
    problem = detail::excess("the jerk", p.jerk.norm, limits.max_jerk, "m/s^3", tolerance);
  for (int axis = 0; axis < 3 && problem.empty(); ++axis) {
    const std::string v = std::string("the velocity along ") + kAxes[axis];
    const std::string a = std::string("the acceleration along ") + kAxes[axis];
    const std::string j = std::string("the jerk along ") + kAxes[axis];
    problem = detail::excess(v.c_str(), p.velocity.axis(axis), limits.max_axis_velocity(axis),
                             "m/s", tolerance);
    if (problem.empty())
      problem = detail::excess(a.c_str(), p.acceleration.axis(axis),
                               limits.max_axis_acceleration(axis), "m/s^2", tolerance);
    if (problem.empty())
      problem = detail::excess(j.c_str(), p.jerk.axis(axis), limits.max_axis_jerk(axis), "m/s^3",
                               tolerance);
  }
  return problem;
}

/// The largest ratio of a peak of `trajectory` to its limit (the norms and every axis of velocity,
/// acceleration and jerk; unbounded quantities do not count): at most 1 when it keeps every limit.
inline double limit_ratio(const Trajectory& trajectory, const KinematicLimits& limits) {
  const TrajectoryPeaks p = peaks(trajectory);
  const DerivativePeak* peak[3] = {&p.velocity, &p.acceleration, &p.jerk};
  const double norm_limit[3] = {limits.max_speed, limits.max_acceleration, limits.max_jerk};
  const Vec3* axis_limit[3] = {&limits.max_axis_velocity, &limits.max_axis_acceleration,
                               &limits.max_axis_jerk};
  double ratio = 0.0;
  for (int order = 0; order < 3; ++order) {
    ratio = std::max(ratio, peak[order]->norm / norm_limit[order]);
    for (int axis = 0; axis < 3; ++axis)
      ratio = std::max(ratio, peak[order]->axis(axis) / (*axis_limit[order])(axis));
  }
  return ratio;
}

}  // namespace foresight
