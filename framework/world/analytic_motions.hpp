// The paper's four analytic obstacle motions (section IV-A, eqs. 4-7), each in closed form and
// scaled so that ObstacleSpec::speed is the mean speed along the path over one period.
//
// Internal to framework/world: make_motion() dispatches here, and the layout generator uses the
// trefoil curve to phase a knot so that it passes through a chosen point.
#pragma once

#include <memory>

#include "foresight/types.hpp"
#include "world/motion.hpp"
#include "world/obstacle_spec.hpp"

namespace foresight::detail {

/// Throws std::invalid_argument naming the field (speed, anchor, anchor_time, phase, heading,
/// shape.*) and its allowed range when `spec` cannot describe an analytic motion of its kind.
/// Only the fields the kind uses are checked.
void check_analytic_spec(const ObstacleSpec& spec);

/// Builds a straight, sinusoid, vertical_wave or trefoil motion; checks the spec first.
std::unique_ptr<Motion> make_analytic_motion(const ObstacleSpec& spec);

/// Arc length of one wavelength of the curve amplitude * sin(2 pi x / wavelength).
double sine_arc_length(double amplitude, double wavelength);

/// The unit trefoil knot of eq. 6, c(u) = [sin u + 2 sin 2u, cos u - 2 cos 2u, -sin 3u], and c'(u).
Vec3 trefoil_curve(double u);
Vec3 trefoil_tangent(double u);

/// Mean of |c'(u)| over one period, so that a knot of scale s travelled at mean speed v has
/// angular rate v / (s * trefoil_mean_unit_speed()).
double trefoil_mean_unit_speed();

}  // namespace foresight::detail
