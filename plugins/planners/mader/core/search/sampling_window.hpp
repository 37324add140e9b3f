// Sampling window: the per-axis box of velocities the octopus samples when it grows a path.
//
// With B-spline velocity control points v_i = 3 (q_{i+1} - q_i) / (t_{i+4} - t_{i+1}),
// acceleration control points a_i = 2 (v_{i+1} - v_i) / (t_{i+4} - t_{i+2}) and the constant
// jerk of segment j, (a_{j+1} - a_j) / delta_t, every limit on the newest segment is an interval
// on the new v_i, per axis: |v_i| <= v_max, |a_{i-1}| <= a_max and |a_{i-1} - a_{i-2}| <= j_max
// delta_t. When q_{i+1} is the last free point the stop (q_{N-2} = q_{N-1} = q_N, so v_{N-2} = 0
// and a_{N-2} = 0) adds |a_i| <= a_max, |a_i| <= j_max delta_t (the last segment's jerk) and
// |a_i - a_{i-1}| <= j_max delta_t (the one before), all linear in v_i. The window is their
// intersection, shrunk about its centre by `shrink`: the MINVO velocity vertices overshoot the
// B-spline ones, so samples at the very edge would often be pruned anyway.
//
// The knots are the clamped uniform ones of spline_basis.hpp, measured from t_start, so the spans
// near the ends are shorter than 3 delta_t.
#pragma once

#include <algorithm>

#include "foresight/types.hpp"
#include "problem/spline_problem.hpp"

namespace foresight::mader::detail {

struct ClampedKnots {
  int num_pol = 0;
  double delta_t = 0.0;

  /// Knot t_m - t_start: t_start four times, then uniform, then t_end four times.
  double at(int m) const { return std::clamp(m - 3, 0, num_pol) * delta_t; }
  /// q_{i+1} = q_i + position_span(i) * v_i / 3.
  double position_span(int i) const { return at(i + 4) - at(i + 1); }
  /// a_i = 2 (v_{i+1} - v_i) / velocity_span(i).
  double velocity_span(int i) const { return at(i + 4) - at(i + 2); }
  /// The index of the last free control point, N - 2 = num_pol.
  int last_free_index() const { return num_pol; }
};

struct VelocityWindow {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  bool empty() const { return !(lo.array() <= hi.array()).all(); }
};

/// The window for v_i (which makes q_{i+1}), given v_{i-1} and a_{i-2} of the path so far;
/// 2 <= i <= num_pol - 1, all values finite. Empty when the limits cannot all be met.
VelocityWindow velocity_window(const ClampedKnots& knots, int i, const Vec3& v_previous,
                               const Vec3& a_previous, const KinematicLimits& limits,
                               double shrink);

}  // namespace foresight::mader::detail
