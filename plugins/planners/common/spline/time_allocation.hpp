// Time allocation: how long a replan is given to get from its start state to the sub-goal (MADER's
// rule; any planner may use it).
//
// The time-optimal double integrator per axis (bang-bang acceleration with velocity saturation:
// "Constrained time-optimal control of double integrator system and its application in MPC",
// 2017): the least time to bring (p0, v0) to rest at pf with |v| <= v_max and |a| <= a_max. MADER
// takes the largest over the axes, times factor_alloc.
#pragma once

#include "foresight/types.hpp"

namespace foresight::planners {

/// Least time for x'' = u, |u| <= a_max, |x'| <= v_max, from (p0, v0) to (pf, 0). Requires
/// v_max > 0, a_max > 0; a start speed above v_max is first brought down at full deceleration.
double min_time_double_integrator(double p0, double v0, double pf, double v_max, double a_max);

/// The largest per-axis time, each axis with its own limits.
double min_time_double_integrator(const Vec3& p0, const Vec3& v0, const Vec3& pf, const Vec3& v_max,
                                  const Vec3& a_max);

}  // namespace foresight::planners
