#include "minimum_jerk.hpp"

#include <algorithm>
#include <cmath>

#include "peak_norm.hpp"

namespace foresight {
namespace {

using detail::VectorPolynomial;

/// Halvings or doublings of the first guess before the search gives up: 2^64 spans any duration
/// a flight can have, from far below a microsecond to far beyond a day.
constexpr int kMaxBracketSteps = 64;

using Quintic = Eigen::Matrix<double, 3, 6>;

/// The quintic's coefficients in normalised time s = tau / T, in [0, 1]: column k multiplies s^k.
/// In normalised time the coefficients are of one magnitude, which keeps the peak search well
/// conditioned for any T.
Quintic normalised_quintic(const FlightStart& start, const Vec3& goal, double duration) {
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

/// d/ds and d^2/ds^2 of the normalised quintic.
struct NormalisedDerivatives {
  VectorPolynomial velocity;
  VectorPolynomial acceleration;
};

NormalisedDerivatives derivatives(const Quintic& b) {
  NormalisedDerivatives d{VectorPolynomial(3, 5), VectorPolynomial(3, 4)};
  for (int k = 1; k < 6; ++k) d.velocity.col(k - 1) = static_cast<double>(k) * b.col(k);
  for (int k = 1; k < 5; ++k)
    d.acceleration.col(k - 1) = static_cast<double>(k) * d.velocity.col(k);
  return d;
}

/// A duration of the order of the answer, from distance, speed and the start's velocity.
double first_guess(const FlightStart& start, const Vec3& goal, const KinematicLimits& limits) {
  const double distance = (goal - start.position).norm();
  const double guess =
      std::max({distance / limits.max_speed, std::sqrt(distance / limits.max_acceleration),
                start.velocity.norm() / limits.max_acceleration});
  return guess > 0.0 ? guess : 1e-3;
}

/// The search's state: its problem, its deadline and how many durations it has tried.
class Search {
 public:
  Search(const FlightStart& start, const Vec3& goal, const KinematicLimits& limits,
         const Deadline& deadline)
      : start_(start), goal_(goal), limits_(limits), deadline_(deadline) {}

  /// Whether the flight of this duration respects the limits: |V(s)| / T <= v_max and
  /// |A(s)| / T^2 <= a_max in normalised time, with rounding slack kLimitTolerance.
  bool feasible(double duration) {
    ++result_.evaluations;
    const NormalisedDerivatives d = derivatives(normalised_quintic(start_, goal_, duration));
    const double slack = 1.0 + kLimitTolerance;
    return detail::norm_within_on_unit_interval(d.velocity, slack * limits_.max_speed * duration) &&
           detail::norm_within_on_unit_interval(
               d.acceleration, slack * limits_.max_acceleration * duration * duration);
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
  const Vec3& goal_;
  const KinematicLimits& limits_;
  const Deadline& deadline_;
  DurationSearch result_;
};

}  // namespace

TrajectoryPiece minimum_jerk_piece(double start_time, const FlightStart& start, const Vec3& goal,
                                   double duration) {
  const Quintic b = normalised_quintic(start, goal, duration);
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

PeakKinematics peak_kinematics(const FlightStart& start, const Vec3& goal, double duration) {
  const NormalisedDerivatives d = derivatives(normalised_quintic(start, goal, duration));
  return {detail::peak_norm_on_unit_interval(d.velocity) / duration,
          detail::peak_norm_on_unit_interval(d.acceleration) / (duration * duration)};
}

DurationSearch shortest_feasible_duration(const FlightStart& start, const Vec3& goal,
                                          const KinematicLimits& limits, const Deadline& deadline,
                                          double hint) {
  Search search(start, goal, limits, deadline);
  if (hint > 0.0 && std::isfinite(hint) && search.feasible(hint)) return search.down_from(hint);
  const double guess = first_guess(start, goal, limits);
  return search.feasible(guess) ? search.down_from(guess) : search.up_from(guess);
}

}  // namespace foresight
