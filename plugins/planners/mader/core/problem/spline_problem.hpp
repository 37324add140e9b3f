// SplineProblem: one MADER replan as the initial-guess search and the optimisers see it: find the
// control points of a clamped uniform cubic B-spline that starts at (p0, v0, a0), stops at rest,
// ends near the sub-goal, stays within the kinematic limits and the planning sphere, and keeps
// every own segment separated from every obstacle's and agent's hull of the same interval.
//
// Collision intervals: each segment is cut into basis->pieces_per_segment() pieces of equal time,
// interval c = piece c of segment c / pieces_per_segment (collision_grid). With one piece per
// segment (MADER) the intervals are the segments; more pieces resolve time finer, so an obstacle
// that sweeps across the own route during a segment need not be avoided for the whole segment.
//
// Constraints (MADER's formulation; vertices in `hull_basis`):
//   planes        n_oc . v + d_oc >= 1 for the vertices v of obstacle o's hull of interval c, and
//                 n_oc . q + d_oc <= -1 for the own position vertices q of interval c
//                 (SplineBasis::piece_vertices)
//   sphere        |q - p0| <= sphere_radius for the own position vertices q (of every interval)
//   velocity      |v_axis| <= v_max_axis for the own velocity vertices (hull_basis, degree 2)
//   acceleration  |a_axis| <= a_max_axis at both ends of each segment (degree 1: exact)
//   jerk          |j_axis| <= j_max_axis for each segment's constant jerk
//   bounds        (optional) min <= q <= max for every free position control point q_3 .. q_{N-2}:
//                 a B-spline lies in the convex hull of its control points, so with q_0 .. q_2
//                 (fixed by the start state) inside too, the whole plan is inside the box
// Cost: sum_j |W_j * jerk(j)|^2 (the squared jerk without the 1/delta_t^3 factor, as MADER) +
// terminal_weight * |q_N - goal|^2.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "separation/interval_hulls.hpp"
#include "separation/separator.hpp"
#include "spline/spline_basis.hpp"

namespace foresight::mader {

struct KinematicLimits {
  Vec3 v_max = Vec3::Constant(10.0);
  Vec3 a_max = Vec3::Constant(20.0);
  Vec3 j_max = Vec3::Constant(30.0);
};

struct SplineProblem {
  const planners::SplineBasis* basis = nullptr;
  planners::Basis hull_basis = planners::Basis::minvo;
  IntervalGrid grid;  ///< t_start = the start point A's time, delta_t, intervals = num_pol
  Vec3 p0 = Vec3::Zero();
  Vec3 v0 = Vec3::Zero();
  Vec3 a0 = Vec3::Zero();
  Vec3 goal = Vec3::Zero();  ///< the sub-goal G on the planning sphere (or the goal itself)
  KinematicLimits limits;
  double sphere_radius = 4.0;  ///< R_a, centred at p0
  double terminal_weight = 1000.0;
  std::vector<IntervalHulls> obstacles;  ///< obstacles[o][c]: hull vertices of o in interval c
  /// The box the free position control points stay in (for the vehicle's centre: the workspace
  /// already shrunk by its radius); none: unbounded.
  std::optional<Eigen::AlignedBox3d> position_bounds;
};

/// The collision intervals of `grid` (a segment grid) cut into `pieces_per_segment` pieces each.
inline IntervalGrid collision_grid(const IntervalGrid& grid, int pieces_per_segment) {
  return {grid.t_start, grid.delta_t / pieces_per_segment, grid.intervals * pieces_per_segment};
}

/// Planes per obstacle and interval: planes[o][c] separates obstacles[o][c] from own interval c.
using PlaneSet = std::vector<std::vector<Plane>>;

/// A candidate solution: all num_pol + 3 control points and, when it is collision-free, the
/// planes that show it.
struct SplineSolution {
  planners::ControlPoints control_points;
  PlaneSet planes;
  bool collision_free = false;  ///< every (obstacle, interval) pair has a separating plane
  bool reached_goal = false;    ///< the last control point is within the search's goal tolerance
};

}  // namespace foresight::mader
