// Minimum-jerk flights to rest: the ending the host's commit check asks of every candidate
// (commit_check.hpp), within a planner's kinematic limits.
//
// For a fixed duration T, the quintic that matches position, velocity and acceleration at both
// ends minimises the integral of squared jerk (Flash and Hogan's minimum-jerk model). From rest to
// rest over a distance D it is D (10 s^3 - 15 s^4 + 6 s^5), s = tau / T, whose peak speed is
// 1.875 D / T and peak acceleration 10 / sqrt(3) D / T^2.
//
//   flight_to_rest(from, goal, limits)  the shortest such flight from a state to rest at a point;
//   stop_at_rest(from, limits)          the shortest stop, to rest wherever minimum jerk leaves
//                                       the vehicle: with the end position free, the optimum is
//                                       the quartic that stops at p + T (v / 2 + a T / 12).
// Both start on `from` exactly (position, velocity, acceleration), so a candidate that begins
// with one continues the committed trajectory it was taken from, and both end at rest.
//
// Limits (kinematic_limits.hpp) are checked exactly over the whole piece (detail/peak_norm.hpp),
// with a relative slack of kLimitTolerance for rounding; the search needs at least one finite
// speed or acceleration limit. It starts from a hint (the remaining time of the flight in
// progress) when that is feasible, else from a first guess of the order of the answer; it halves
// or doubles until it brackets the boundary between violating and feasible durations, then
// bisects to a relative width of kDurationTolerance and returns the feasible end. From rest the
// peaks fall monotonically with T, so this is the smallest feasible duration. From a moving start
// the feasible set need not be one interval (a start accelerating outwards can be feasible only
// near one duration), and the search returns the first boundary it brackets; the hint matters
// there: the tail of a minimum-jerk flight is the minimum-jerk flight of the remaining time, so a
// replan toward an unchanged goal finds the flight it is already on.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "foresight/deadline.hpp"
#include "foresight/detail/peak_norm.hpp"
#include "foresight/kinematic_limits.hpp"
#include "foresight/trajectory.hpp"
#include "foresight/types.hpp"

namespace foresight {

/// Position, velocity and acceleration at the start of the flight.
struct FlightStart {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();

  static FlightStart of(const TrajectoryPoint& point) {
    return {point.position, point.velocity, point.acceleration};
  }
};

struct PeakKinematics {
  double speed = 0.0;
  double acceleration = 0.0;
};

struct DurationSearch {
  std::optional<double> duration;  ///< the feasible duration found, if any
  int evaluations = 0;             ///< durations whose peaks were computed
  bool deadline_expired = false;   ///< the search stopped at the deadline
};

/// Relative width of the final bracket of the bisection.
inline constexpr double kDurationTolerance = 1e-7;

/// Relative slack on the limits, for rounding: a flight whose exact peak equals a limit passes.
inline constexpr double kLimitTolerance = 1e-9;

namespace detail::minimum_jerk {

/// Halvings or doublings of the first guess before the search gives up: 2^64 spans any duration
/// a flight can have, from far below a microsecond to far beyond a day.
inline constexpr int kMaxBracketSteps = 64;

using Quintic = Eigen::Matrix<double, 3, 6>;

/// The quintic's coefficients in normalised time s = tau / T, in [0, 1]: column k multiplies s^k.
/// In normalised time the coefficients are of one magnitude, which keeps the peak search well
/// conditioned for any T.
inline Quintic normalised_quintic(const FlightStart& start, const Vec3& goal, double duration) {
  const Vec3 distance = goal - start.position;
  const Vec3 v = start.velocity * duration;
  const Vec3 a = start.acceleration * duration * duration;
  Quintic b;
  b.col(0) = start.position;
  b.col(1) = v;
  b.col(2) = 0.5 * a;
  b.col(3) = 0.5 * (20.0 * distance - 12.0 * v - 3.0 * a);
  b.col(4) = 0.5 * (-30.0 * distance + 16.0 * v + 3.0 * a);
  b.col(5) = 0.5 * (12.0 * distance - 6.0 * v - a);
  return b;
}

/// d/ds, d^2/ds^2 and d^3/ds^3 of the normalised quintic.
struct NormalisedDerivatives {
  VectorPolynomial velocity;
  VectorPolynomial acceleration;
  VectorPolynomial jerk;
};

inline NormalisedDerivatives derivatives(const Quintic& b) {
  NormalisedDerivatives d{VectorPolynomial(3, 5), VectorPolynomial(3, 4), VectorPolynomial(3, 3)};
  for (int k = 1; k < 6; ++k) d.velocity.col(k - 1) = static_cast<double>(k) * b.col(k);
  for (int k = 1; k < 5; ++k)
    d.acceleration.col(k - 1) = static_cast<double>(k) * d.velocity.col(k);
  for (int k = 1; k < 4; ++k) d.jerk.col(k - 1) = static_cast<double>(k) * d.acceleration.col(k);
  return d;
}

/// A duration of the order of the answer, from distance, speed and the start's velocity.
inline double first_guess(const FlightStart& start, const Vec3& goal,
                          const KinematicLimits& limits) {
  const double distance = (goal - start.position).norm();
  const double guess =
      std::max({distance / limits.max_speed, std::sqrt(distance / limits.max_acceleration),
                start.velocity.norm() / limits.max_acceleration});
  return guess > 0.0 ? guess : 1e-3;
}

/// Whether every component of v with a finite limit stays within it (limit scaled by `scale`).
inline bool axes_within(const VectorPolynomial& v, const Vec3& limit, double scale) {
  for (int axis = 0; axis < 3; ++axis) {
    if (!std::isfinite(limit(axis))) continue;
    if (!component_within_on_unit_interval(v, axis, scale * limit(axis))) return false;
  }
  return true;
}

/// The search's state: its problem, its deadline and how many durations it has tried. GoalOf
/// gives the end point for a duration (fixed for a flight, moving with T for a stop).
template <typename GoalOf>
class Search {
 public:
  Search(const FlightStart& start, GoalOf goal_of, const KinematicLimits& limits,
         const Deadline& deadline)
      : start_(start), goal_of_(goal_of), limits_(limits), deadline_(deadline) {}

  /// Whether the flight of this duration respects the limits: |V(s)| / T <= v_max,
  /// |A(s)| / T^2 <= a_max and |J(s)| / T^3 <= j_max in normalised time (and the same per
  /// axis), with rounding slack kLimitTolerance. Infinite limits are not checked.
  bool feasible(double duration) {
    ++result_.evaluations;
    const NormalisedDerivatives d =
        derivatives(normalised_quintic(start_, goal_of_(duration), duration));
    const double slack = 1.0 + kLimitTolerance;
    const double t2 = duration * duration;
    const double t3 = t2 * duration;
    return norm_within_on_unit_interval(d.velocity, slack * limits_.max_speed * duration) &&
           norm_within_on_unit_interval(d.acceleration,
                                        slack * limits_.max_acceleration * duration * duration) &&
           (!std::isfinite(limits_.max_jerk) ||
            norm_within_on_unit_interval(d.jerk, slack * limits_.max_jerk * t3)) &&
           axes_within(d.velocity, limits_.max_axis_velocity, slack * duration) &&
           axes_within(d.acceleration, limits_.max_axis_acceleration, slack * t2) &&
           axes_within(d.jerk, limits_.max_axis_jerk, slack * t3);
  }

  /// From a feasible duration, halve until one violates, then bisect.
  DurationSearch down_from(double high) {
    for (int steps = 0;; ++steps) {
      if (steps == kMaxBracketSteps) return found(high);  // feasible however short
      if (expired()) return found(high);
      if (!feasible(0.5 * high)) return bisect(0.5 * high, high);
      high *= 0.5;
    }
  }

  /// From a violating duration, double until one is feasible, then bisect.
  DurationSearch up_from(double low) {
    for (int steps = 0;; ++steps) {
      if (steps == kMaxBracketSteps || expired()) return result_;
      if (feasible(2.0 * low)) return bisect(low, 2.0 * low);
      low *= 2.0;
    }
  }

  /// The search from a hint (when > 0 and feasible) or else from a first guess.
  DurationSearch run(double guess, double hint) {
    if (hint > 0.0 && std::isfinite(hint) && feasible(hint)) return down_from(hint);
    return feasible(guess) ? down_from(guess) : up_from(guess);
  }

 private:
  DurationSearch bisect(double low, double high) {
    while (high - low > kDurationTolerance * high && !expired()) {
      const double middle = 0.5 * (low + high);
      (feasible(middle) ? high : low) = middle;
    }
    return found(high);
  }

  bool expired() {
    result_.deadline_expired = deadline_.expired();
    return result_.deadline_expired;
  }

  DurationSearch found(double duration) {
    result_.duration = duration;
    return result_;
  }

  const FlightStart& start_;
  GoalOf goal_of_;
  const KinematicLimits& limits_;
  const Deadline& deadline_;
  DurationSearch result_;
};

inline bool finite(const TrajectoryPoint& p) {
  return std::isfinite(p.time) && std::isfinite(p.yaw) && p.position.allFinite() &&
         p.velocity.allFinite() && p.acceleration.allFinite();
}

/// `piece` as a trajectory that keeps `from`'s yaw.
inline Trajectory with_yaw(TrajectoryPiece piece, double yaw) {
  piece.yaw(0) = yaw;
  return Trajectory({piece});
}

}  // namespace detail::minimum_jerk

/// The quintic from `start` at `start_time` to rest at `goal` after `duration` (> 0), as one
/// trajectory piece (coefficients in ascending powers of the time since start_time).
inline TrajectoryPiece minimum_jerk_piece(double start_time, const FlightStart& start,
                                          const Vec3& goal, double duration) {
  const detail::minimum_jerk::Quintic b =
      detail::minimum_jerk::normalised_quintic(start, goal, duration);
  TrajectoryPiece piece;
  piece.start_time = start_time;
  piece.duration = duration;
  double time_power = 1.0;
  for (int k = 0; k < 6; ++k) {
    piece.position.col(k) = b.col(k) / time_power;
    time_power *= duration;
  }
  return piece;
}

/// The largest |v| and |a| that the quintic of minimum_jerk_piece() reaches over its duration.
inline PeakKinematics peak_kinematics(const FlightStart& start, const Vec3& goal, double duration) {
  using namespace detail::minimum_jerk;
  const NormalisedDerivatives d = derivatives(normalised_quintic(start, goal, duration));
  return {detail::peak_norm_on_unit_interval(d.velocity) / duration,
          detail::peak_norm_on_unit_interval(d.acceleration) / (duration * duration)};
}

/// The shortest duration for which the quintic from `start` to `goal` respects `limits` (see the
/// header comment); `hint` (> 0, or 0 for none) is a duration to try first. No duration is found
/// when the start already moves or accelerates so hard that no quintic can respect the limits, or
/// when the deadline expires before one is bracketed; an expiry once a feasible duration is known
/// returns the shortest feasible one reached so far.
inline DurationSearch shortest_feasible_duration(const FlightStart& start, const Vec3& goal,
                                                 const KinematicLimits& limits,
                                                 const Deadline& deadline, double hint = 0.0) {
  using namespace detail::minimum_jerk;
  const auto fixed_goal = [&goal](double) -> const Vec3& { return goal; };
  Search<decltype(fixed_goal)> search(start, fixed_goal, limits, deadline);
  return search.run(first_guess(start, goal, limits), hint);
}

/// Where the minimum-jerk stop of `duration` from `start` comes to rest: with the end position
/// free, the optimal jerk is linear in time and the stop covers T (v / 2 + a T / 12).
inline Vec3 minimum_jerk_stop_point(const FlightStart& start, double duration) {
  return start.position +
         duration * (0.5 * start.velocity + (duration / 12.0) * start.acceleration);
}

/// The shortest duration of the minimum-jerk stop from `start` that respects `limits`; as
/// shortest_feasible_duration().
inline DurationSearch shortest_stop_duration(const FlightStart& start,
                                             const KinematicLimits& limits,
                                             const Deadline& deadline) {
  using namespace detail::minimum_jerk;
  const auto stop_point = [&start](double duration) {
    return minimum_jerk_stop_point(start, duration);
  };
  Search<decltype(stop_point)> search(start, stop_point, limits, deadline);
  return search.run(first_guess(start, start.position, limits), 0.0);
}

/// The shortest minimum-jerk flight from `from` (its time, state and yaw) to rest at `goal` within
/// `limits`, or nullopt when there is none (see shortest_feasible_duration()) or when `from` or
/// `goal` is not finite. Already at rest at the goal: a hold there.
inline std::optional<Trajectory> flight_to_rest(const TrajectoryPoint& from, const Vec3& goal,
                                                const KinematicLimits& limits,
                                                const Deadline& deadline = Deadline::never()) {
  if (!detail::minimum_jerk::finite(from) || !goal.allFinite()) return std::nullopt;
  const FlightStart start = FlightStart::of(from);
  if (start.position == goal && start.velocity.isZero(0.0) && start.acceleration.isZero(0.0))
    return Trajectory::hold(from.time, goal, from.yaw);
  const DurationSearch search = shortest_feasible_duration(start, goal, limits, deadline);
  if (!search.duration) return std::nullopt;
  return detail::minimum_jerk::with_yaw(
      minimum_jerk_piece(from.time, start, goal, *search.duration), from.yaw);
}

/// The shortest minimum-jerk stop from `from` within `limits`, or nullopt when there is none or
/// `from` is not finite. Already at rest: a hold where it is.
inline std::optional<Trajectory> stop_at_rest(const TrajectoryPoint& from,
                                              const KinematicLimits& limits,
                                              const Deadline& deadline = Deadline::never()) {
  if (!detail::minimum_jerk::finite(from)) return std::nullopt;
  const FlightStart start = FlightStart::of(from);
  if (start.velocity.isZero(0.0) && start.acceleration.isZero(0.0))
    return Trajectory::hold(from.time, start.position, from.yaw);
  const DurationSearch search = shortest_stop_duration(start, limits, deadline);
  if (!search.duration) return std::nullopt;
  const Vec3 rest = minimum_jerk_stop_point(start, *search.duration);
  return detail::minimum_jerk::with_yaw(
      minimum_jerk_piece(from.time, start, rest, *search.duration), from.yaw);
}

}  // namespace foresight
