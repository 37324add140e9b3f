// FixedPlanes: the convex problem the fixed_planes backend solves, built from a collision-free
// guess.
//
// Each guess plane fixes a direction: the unit normal n of planes[o][j]. Along it the own vertices
// of segment j must stay behind the obstacle hull's supporting plane by a clearance,
//     n . q_v(x) <= min_a n . a - clearance_oj,   clearance_oj = min(kClearance, guess's gap),
// a linear row in x. This is the widest region a plane with that normal allows (MADER's Gurobi
// backend likewise moves the own side up to the obstacle's plane), where keeping the guess's
// (n, d) as they are would forbid the solution from getting any closer to the obstacle than the
// guess was. The guess itself satisfies every plane row (its gap is at least its clearance).
// After the solve, planes_along() turns each direction back into a plane with both margins of
// the problem (n . a + d >= 1, n . q + d <= -1) tight at the solution.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "optimization/convex_qcqp.hpp"
#include "optimization/spline_model.hpp"

namespace foresight::mader {

struct FixedPlanes {
  /// Clearance (m) the solution keeps from each obstacle hull along the fixed normal, unless the
  /// guess is closer: it keeps the returned planes' scale bounded (|n| = 2 / gap).
  static constexpr double kClearance = 1e-3;

  ConvexQcqp qcqp;  ///< cost, kinematic rows, bound rows, plane rows, sphere constraints, in x
  Eigen::VectorXd start;                   ///< the guess's free variables
  std::vector<std::vector<Vec3>> normals;  ///< unit normals [o][j]
};

/// The convex problem for `guess`, or nullopt with `reason` when the guess cannot fix planes (not
/// collision-free, planes missing or not separating its own vertices from the hulls).
std::optional<FixedPlanes> fix_planes(const SplineModel& model, const SplineSolution& guess,
                                      std::string& reason);

/// The planes along the fixed normals with both margins tight at x; nullopt with `reason` when
/// some segment is not strictly on its side.
std::optional<PlaneSet> planes_along(const SplineModel& model,
                                     const std::vector<std::vector<Vec3>>& normals,
                                     const Eigen::VectorXd& x, std::string& reason);

}  // namespace foresight::mader
