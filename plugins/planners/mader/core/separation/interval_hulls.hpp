// Interval hulls: for each planning interval [t_start + j delta_t, t_start + (j + 1) delta_t],
// a set of vertices whose convex hull contains everything the own trajectory segment j must not
// touch: an obstacle's swept, inflated box, or another agent's swept, inflated sphere.
//
// The inflation makes the own trajectory a point: obstacle half-extent + own radius + the
// forecast's uncertainty, taken as the largest over the interval (for the CV filter that is the
// interval's end, where P is largest). The uncertainty is eps plus, by UncertaintyInflation,
// either sqrt(P_ii) on axis i (`axes`: the box around the 1-sigma ellipsoid) or sqrt(lambda_max(P))
// on every axis (`ball`: the POF+MADER rule's ball, boxed). The two agree for an isotropic P;
// for an obstacle whose forecast is uncertain along one axis (a vertical oscillation), `axes`
// leaves the other two free to pass through.
//
// Obstacles: a Forecast's mean is piecewise linear between its grid points (its contract), so the
// hull of inflated boxes at the interval's ends and at every grid point inside contains the swept
// inflated box exactly. When the means over the interval are collinear (a constant-velocity
// forecast), the two end boxes already suffice (one when they coincide); "collinear" allows 1e-9
// of max(1 m, the end coordinates), and the boxes grow by the deviation so containment stays
// exact. Beyond the forecast's horizon the obstacle is held at its last grid point, as
// Forecast::mean_at does.
//
// Agents: each trajectory piece overlapping the interval, restricted to the overlap, gives the
// vertices of an enclosing simplex of the piece's actual degree (trailing zero coefficients
// dropped): MINVO for quadratic and cubic pieces (the smallest known such simplices; 2.36x less
// volume than Bezier's for a cubic), Bezier (Bernstein) control points for the other degrees (<=
// 7). The polynomial lies in their hull. Each vertex is replaced by the corners of a cube of
// half-side (other radius + own radius), which contains the inflating sphere. Before its start
// and beyond its end a trajectory holds its end positions, which are curve points of its first
// and last pieces; an interval wholly outside the span gets the one held position.
//
// Static boxes (the world's known boxes: walls, a forest's trees, as MADER treats static
// obstacles): every interval gets the box's 8 corners grown by the own radius.
//
// The own candidate's hulls are its own enclosing simplices, without the cubes (trajectory_hulls).
//
// The functions throw std::invalid_argument, naming the obstacle or agent, for a grid with
// delta_t <= 0 or intervals < 0, a negative radius, an empty or non-finite forecast or an empty
// trajectory.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "foresight/forecast.hpp"
#include "foresight/geometry.hpp"
#include "foresight/planner.hpp"

namespace foresight::mader {

struct IntervalGrid {
  double t_start = 0.0;
  double delta_t = 0.0;
  int intervals = 0;
  double start(int j) const { return t_start + j * delta_t; }
  double end(int j) const { return t_start + (j + 1) * delta_t; }
};

/// hulls[j] holds the vertices (columns) for interval j.
using IntervalHulls = std::vector<Eigen::Matrix3Xd>;

enum class UncertaintyInflation { axes, ball };

/// eps + the forecast's uncertainty at t, per axis, by `rule` (see the file comment).
Vec3 uncertainty_half_widths(const Forecast& forecast, double t, UncertaintyInflation rule);

IntervalHulls obstacle_hulls(const Forecast& forecast, const IntervalGrid& grid, double own_radius,
                             UncertaintyInflation rule = UncertaintyInflation::axes);

IntervalHulls agent_hulls(const SharedTrajectory& other, const IntervalGrid& grid,
                          double own_radius);

IntervalHulls static_box_hulls(const AxisAlignedBox& box, const IntervalGrid& grid,
                               double own_radius);

/// The vertices of the enclosing simplices of `trajectory` per interval, not inflated: the own
/// candidate's hulls, as agent_hulls() takes another agent's before inflating them. Throws
/// std::invalid_argument for an empty trajectory or a grid agent_hulls() refuses.
IntervalHulls trajectory_hulls(const Trajectory& trajectory, const IntervalGrid& grid);

}  // namespace foresight::mader
