// The initial control points of a replan: the quintic from the start state (position, velocity,
// acceleration) to rest at the target over the allocated duration, read off at the Greville
// abscissae of the clamped knots (the standard control-polygon approximation of a curve), with
// the start points exact and the last three on the target.
//
// EGO starts its optimisation from a polynomial to the local target as well. A straight polygon
// at even spacing would stop dead in its last segment, an acceleration tens of times the limit
// that L-BFGS then spends most of its iterations undoing.
#pragma once

#include "foresight/trajectory.hpp"
#include "spline_cost.hpp"

namespace foresight::ego {

/// Coefficients (columns: ascending powers of tau) of the quintic with p(0) = p0, v(0) = v0,
/// a(0) = a0 and p(T) = target, v(T) = a(T) = 0; duration > 0.
Eigen::Matrix<double, 3, 6> quintic_to_rest(const TrajectoryPoint& start, const Vec3& target,
                                            double duration);

/// 3 x (segments + 3) control points as described above, for segments of delta_t.
ControlPoints initial_guess(const TrajectoryPoint& start, const Vec3& target, int segments,
                            double delta_t);

}  // namespace foresight::ego
