// SplineModel: a SplineProblem written out in the free control points, the one place both
// optimiser backends (and their tests) take the cost and the constraints from.
//
// The free variables x are the free control points q_3 .. q_{N-2} stacked (x[3b .. 3b+2] = q_{3+b},
// 3 (num_pol - 2) values). Every quantity the problem constrains or costs is a linear map of the
// control points (spline_basis.hpp), and the control points are an affine map of x (q_0 .. q_2 from
// the start state, q_{N-1} = q_N = q_{N-2}), so each is an AffinePoint: a constant plus a weighted
// sum of the free points, the same weights on every axis.
//
//   cost         0.5 x'Hx + g'x + c = sum_j |W_j jerk(j)|^2 + terminal_weight |q_N - goal|^2
//   kinematics   rows G x <= h in natural units (m/s, m/s^2, m/s^3): velocity vertex boxes,
//                acceleration-end boxes and jerk boxes. Rows that do not depend on x (the start
//                acceleration a0) are not rows: their violation is fixed_violation().
//   planes       for given planes, n . q_v(x) + d <= -1 for the own vertices q_v of each interval
//                (a piece of a segment, SplineBasis::piece_vertices; the segment itself with one
//                piece per segment), as rows divided by |n| (metres); the obstacle side
//                n . a + d >= 1 does not involve x
//   sphere       |q_v(x) - p0|^2 <= R^2 for every own position vertex, written as
//                (|q_v(x) - p0|^2 - R^2) / (2R) <= 0, which is |q_v - p0| - R to first order
//   bounds       lower <= x <= upper, the problem's position_bounds on every free point (metres;
//                +-infinity when the problem has none), also as rows for solvers without bounds
//
// Violations are measured in the units above (plane rows in the plane's own value, as the
// problem states them) so one tolerance means the same on every constraint.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "optimization/convex_qcqp.hpp"
#include "problem/spline_problem.hpp"

namespace foresight::mader {

/// constant + sum_b weights[b] * (free point b): a point that is affine in the free variables.
struct AffinePoint {
  Vec3 constant = Vec3::Zero();
  Eigen::VectorXd weights;

  Vec3 at(const Eigen::VectorXd& x) const;
  /// d(e . point)/dx for a direction e: weights[b] * e in the entries of free point b.
  void add_gradient(const Vec3& direction, double scale,
                    Eigen::Ref<Eigen::VectorXd> gradient) const;
};

/// How far a candidate is from feasible, per kind of constraint (0 when satisfied).
struct Violation {
  double planes = 0.0;      ///< plane value beyond -1 (own side) or 1 (obstacle side)
  double sphere = 0.0;      ///< metres outside the planning sphere
  double bounds = 0.0;      ///< metres of a free point outside the position bounds
  double kinematics = 0.0;  ///< velocity, acceleration or jerk beyond its limit
  double fixed = 0.0;       ///< the start state's own violation (no x can change it)
  double max() const;
};

class SplineModel {
 public:
  /// Checks the problem's shape; throws std::invalid_argument naming what is wrong. The problem
  /// (and its basis) must outlive the model.
  explicit SplineModel(const SplineProblem& problem);

  const SplineProblem& problem() const { return *problem_; }
  int num_segments() const { return num_segments_; }
  /// Collision intervals: pieces_per_segment pieces of each segment, one plane per obstacle each.
  int num_intervals() const { return num_intervals_; }
  int num_free_points() const { return num_free_points_; }
  int num_variables() const { return 3 * num_free_points_; }

  /// x from all control points (throws std::invalid_argument if their count is wrong).
  Eigen::VectorXd free_variables(const planners::ControlPoints& control_points) const;
  /// All num_pol + 3 control points for x.
  planners::ControlPoints control_points(const Eigen::VectorXd& x) const;

  const Eigen::MatrixXd& cost_hessian() const { return hessian_; }
  const Eigen::VectorXd& cost_linear() const { return linear_; }
  double cost_constant() const { return constant_; }
  double cost(const Eigen::VectorXd& x) const;
  Eigen::VectorXd cost_gradient(const Eigen::VectorXd& x) const;

  /// Own position vertex k (0..3) of interval c in the problem's hull basis.
  const AffinePoint& vertex(int interval, int k) const { return vertices_[4 * interval + k]; }
  const std::vector<AffinePoint>& vertices() const { return vertices_; }

  const LinearRows& kinematic_rows() const { return kinematic_rows_; }
  double fixed_violation() const { return fixed_violation_; }

  /// The own-side rows of `planes` (planes[o][c] on interval c's vertices), each divided by |n|.
  LinearRows plane_rows(const PlaneSet& planes) const;

  /// Per variable (x's layout): the position bounds' min and max, or -+infinity without them.
  const Eigen::VectorXd& lower_bounds() const { return lower_; }
  const Eigen::VectorXd& upper_bounds() const { return upper_; }
  /// The same bounds as rows x <= upper, -x <= -lower (none without position bounds).
  const LinearRows& bound_rows() const { return bound_rows_; }

  /// The sphere constraint of every own vertex (same order as vertices()).
  const std::vector<QuadraticConstraint>& sphere_constraints() const { return sphere_; }

  /// Every constraint of the problem at x with these planes (plane shape checked; throws
  /// std::invalid_argument when it does not match the obstacles).
  Violation violation(const Eigen::VectorXd& x, const PlaneSet& planes) const;
  /// Everything but the planes.
  Violation violation_without_planes(const Eigen::VectorXd& x) const;

  /// The plane along `direction` (any length) that puts the obstacle hull of (o, c) at n . a + d
  /// >= 1 and the own vertices of interval c at n . q + d <= -1, both tight; nullopt when along
  /// that direction the own vertices are not strictly on their side (gap <= 0).
  std::optional<Plane> plane_along(const Vec3& direction, int obstacle, int interval,
                                   const Eigen::VectorXd& x) const;

  /// min over the vertices a of obstacle o's hull of interval c of unit_normal . a.
  double support(const Vec3& unit_normal, int obstacle, int interval) const;

  /// The gap along the unit normal between the obstacle hull (o, c) and the own vertices of
  /// interval c (negative when they overlap along that direction).
  double gap_along(const Vec3& unit_normal, int obstacle, int interval,
                   const Eigen::VectorXd& x) const;

  void check_planes_shape(const PlaneSet& planes) const;

 private:
  AffinePoint combine(int segment, const Eigen::Vector4d& window_weights) const;
  QuadraticConstraint sphere_constraint(const AffinePoint& vertex) const;
  void add_cost_term(const AffinePoint& term, double weight);
  void add_box_rows(const AffinePoint& point, const Vec3& limit, std::vector<Eigen::VectorXd>& rows,
                    std::vector<double>& bounds);
  void set_position_bounds();

  const SplineProblem* problem_;
  int num_segments_;
  int num_intervals_;
  int num_free_points_;
  std::vector<Vec3> fixed_points_;  ///< q_0, q_1, q_2
  Eigen::MatrixXd hessian_;
  Eigen::VectorXd linear_;
  double constant_ = 0.0;
  std::vector<AffinePoint> vertices_;
  LinearRows kinematic_rows_;
  std::vector<QuadraticConstraint> sphere_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  LinearRows bound_rows_;
  double fixed_violation_ = 0.0;
};

/// "(obstacle o, interval c)": how messages of both backends name a plane or a hull pair.
std::string pair_name(std::size_t obstacle, std::size_t interval);

}  // namespace foresight::mader
