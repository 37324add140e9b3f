// Time-optimal double integrator to rest, in closed form.
//
// Mirror the axis so that the goal lies ahead (d = pf - p0 >= 0). A start faster than v_max first
// brakes to v_max at full deceleration. Then the optimal control is bang-bang: full acceleration
// from v0 to a peak speed, possibly a coast at v_max, full deceleration to rest at the goal. If the
// start is moving towards the goal too fast to stop in time (v0^2 / 2a > d), it brakes through rest
// to the far side and the same profile runs backwards from the overshoot point.
#include "spline/time_allocation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace foresight::planners {
namespace {

/// Accelerate from v0 (<= v_max, possibly negative: moving away) to a peak, coast if the peak
/// reaches v_max, brake to rest after covering d >= 0. Requires v0 <= 0 or v0^2 / 2a <= d.
double accelerate_then_brake(double d, double v0, double v_max, double a_max) {
  // Without the speed limit: (vp^2 - v0^2) / 2a + vp^2 / 2a = d.
  const double peak = std::sqrt(std::max(0.0, (2.0 * a_max * d + v0 * v0) / 2.0));
  if (peak <= v_max) return (2.0 * peak - v0) / a_max;
  const double ramps = (2.0 * v_max * v_max - v0 * v0) / (2.0 * a_max);
  return (2.0 * v_max - v0) / a_max + (d - ramps) / v_max;
}

/// From (0, v0) with |v0| <= v_max to (d, 0), d >= 0.
double within_limits(double d, double v0, double v_max, double a_max) {
  const double stopping = v0 * v0 / (2.0 * a_max);
  if (v0 <= 0.0 || stopping <= d) return accelerate_then_brake(d, v0, v_max, a_max);
  // Overshoot: brake to rest at stopping > d, then go back stopping - d from rest.
  return v0 / a_max + accelerate_then_brake(stopping - d, 0.0, v_max, a_max);
}

void check_inputs(double p0, double v0, double pf, double v_max, double a_max) {
  if (!(std::isfinite(p0) && std::isfinite(v0) && std::isfinite(pf)))
    throw std::invalid_argument("min_time_double_integrator: non-finite state (p0 " +
                                std::to_string(p0) + ", v0 " + std::to_string(v0) + ", pf " +
                                std::to_string(pf) + ")");
  if (!(v_max > 0.0 && a_max > 0.0 && std::isfinite(v_max) && std::isfinite(a_max)))
    throw std::invalid_argument(
        "min_time_double_integrator: v_max and a_max must be finite and > 0, got " +
        std::to_string(v_max) + " and " + std::to_string(a_max));
}

}  // namespace

double min_time_double_integrator(double p0, double v0, double pf, double v_max, double a_max) {
  check_inputs(p0, v0, pf, v_max, a_max);
  const double direction = pf >= p0 ? 1.0 : -1.0;
  double d = direction * (pf - p0);
  double v = direction * v0;
  double time = 0.0;
  if (std::abs(v) > v_max) {
    const double v_limit = std::copysign(v_max, v);
    time = (std::abs(v) - v_max) / a_max;
    d -= (v + v_limit) / 2.0 * time;
    v = v_limit;
    if (d < 0.0) {  // the braking carried the start past the goal: mirror again
      d = -d;
      v = -v;
    }
  }
  return time + within_limits(d, v, v_max, a_max);
}

double min_time_double_integrator(const Vec3& p0, const Vec3& v0, const Vec3& pf, const Vec3& v_max,
                                  const Vec3& a_max) {
  double time = 0.0;
  for (int axis = 0; axis < 3; ++axis)
    time = std::max(
        time, min_time_double_integrator(p0(axis), v0(axis), pf(axis), v_max(axis), a_max(axis)));
  return time;
}

}  // namespace foresight::planners
