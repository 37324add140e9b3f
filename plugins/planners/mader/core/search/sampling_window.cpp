#include "search/sampling_window.hpp"

namespace foresight::mader::detail {
namespace {

void intersect(VelocityWindow& window, const Vec3& lo, const Vec3& hi) {
  window.lo = window.lo.cwiseMax(lo);
  window.hi = window.hi.cwiseMin(hi);
}

}  // namespace

VelocityWindow velocity_window(const ClampedKnots& knots, int i, const Vec3& v_previous,
                               const Vec3& a_previous, const KinematicLimits& limits,
                               double shrink) {
  const Vec3 jerk_step = limits.j_max * knots.delta_t;  // the most a_j may change per segment
  VelocityWindow window{-limits.v_max, limits.v_max};

  // a_{i-1} = 2 (v_i - v_{i-1}) / s: bound it by a_max and by the jerk of segment i - 2.
  const double s_previous = knots.velocity_span(i - 1);
  const Vec3 a_lo = (-limits.a_max).cwiseMax(a_previous - jerk_step);
  const Vec3 a_hi = limits.a_max.cwiseMin(a_previous + jerk_step);
  intersect(window, v_previous + 0.5 * s_previous * a_lo, v_previous + 0.5 * s_previous * a_hi);

  if (i + 1 == knots.last_free_index()) {
    // a_i = -2 v_i / s (v_{i+1} = 0) and a_i - a_{i-1} = e - c v_i.
    const double s = knots.velocity_span(i);
    const Vec3 a_stop = limits.a_max.cwiseMin(jerk_step);
    intersect(window, -0.5 * s * a_stop, 0.5 * s * a_stop);
    const double c = 2.0 * (1.0 / s_previous + 1.0 / s);
    const Vec3 e = 2.0 * v_previous / s_previous;
    intersect(window, (e - jerk_step) / c, (e + jerk_step) / c);
  }

  const Vec3 centre = 0.5 * (window.lo + window.hi);
  const Vec3 half = 0.5 * shrink * (window.hi - window.lo);
  return {centre - half, centre + half};
}

}  // namespace foresight::mader::detail
