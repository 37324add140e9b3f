// Minimum-jerk flight to a point: the per-axis quintic from a given state to rest at the goal,
// and the shortest duration for which it stays within speed and acceleration limits.
//
// For a fixed duration T, the quintic that matches position, velocity and acceleration at both
// ends minimises the integral of squared jerk (Flash and Hogan's minimum-jerk model). From rest to
// rest over a distance D it is D (10 s^3 - 15 s^4 + 6 s^5), s = tau / T, whose peak speed is
// 1.875 D / T and peak acceleration 10 / sqrt(3) D / T^2.
//
// Limits are on norms, |v(t)| <= v_max and |a(t)| <= a_max, checked exactly over the whole piece
// (peak_norm.hpp: end points and every critical point of |v|^2 or |a|^2), with a relative slack of
// kLimitTolerance for rounding. The duration search starts from a hint (the remaining time of the
// flight in progress) when that is feasible, else from a first guess of the order of the answer;
// it halves or doubles until it brackets the boundary between violating and feasible durations,
// then bisects to a relative width of kDurationTolerance and returns the feasible end.
// From rest the peaks fall monotonically with T, so this is the smallest feasible duration. From a
// moving start the feasible set need not be one interval (a start accelerating outwards can be
// feasible only near one duration), and the search returns the first boundary it brackets; the
// hint matters there: the tail of a minimum-jerk flight is the minimum-jerk flight of the
// remaining time, so a replan toward an unchanged goal finds the flight it is already on.
#pragma once

#include <optional>

#include "foresight/deadline.hpp"
#include "foresight/trajectory.hpp"
#include "foresight/types.hpp"

namespace foresight {

struct KinematicLimits {
  double max_speed = 10.0;         ///< m/s, norm of the velocity
  double max_acceleration = 20.0;  ///< m/s^2, norm of the acceleration
};

/// Position, velocity and acceleration at the start of the flight.
struct FlightStart {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
};

/// The quintic from `start` at `start_time` to rest at `goal` after `duration` (> 0), as one
/// trajectory piece (coefficients in ascending powers of the time since start_time).
TrajectoryPiece minimum_jerk_piece(double start_time, const FlightStart& start, const Vec3& goal,
                                   double duration);

struct PeakKinematics {
  double speed = 0.0;
  double acceleration = 0.0;
};

/// The largest |v| and |a| that the quintic of minimum_jerk_piece() reaches over its duration.
PeakKinematics peak_kinematics(const FlightStart& start, const Vec3& goal, double duration);

struct DurationSearch {
  std::optional<double> duration;  ///< the feasible duration found, if any
  int evaluations = 0;             ///< durations whose peaks were computed
  bool deadline_expired = false;   ///< the search stopped at the deadline
};

/// Relative width of the final bracket of the bisection.
inline constexpr double kDurationTolerance = 1e-7;

/// Relative slack on the limits, for rounding: a flight whose exact peak equals a limit passes.
inline constexpr double kLimitTolerance = 1e-9;

/// The shortest duration for which the quintic from `start` to `goal` respects `limits` (see the
/// header comment); `hint` (> 0, or 0 for none) is a duration to try first. No duration is found
/// when the start already moves or accelerates so hard that no quintic can respect the limits, or
/// when the deadline expires before one is bracketed; an expiry once a feasible duration is known
/// returns the shortest feasible one reached so far.
DurationSearch shortest_feasible_duration(const FlightStart& start, const Vec3& goal,
                                          const KinematicLimits& limits, const Deadline& deadline,
                                          double hint = 0.0);

}  // namespace foresight
