// JointProblem: MADER's NLopt formulation, control points and separating planes together.
//
// Decision vector y = [x | n_p (3 each) | d_p], x the free control points (SplineModel), and one
// plane per pair p = o * num_intervals + c (obstacle o, collision interval c: a segment, or a piece
// of one with separation_pieces > 1). Constraints c(y) <= 0, in order:
//   the kinematic rows of the model          G x - h                      (m/s, m/s^2, m/s^3)
//   the sphere constraint of each own vertex (|q_v - p0|^2 - R^2) / (2R)  (~ m)
//   per pair, own side                       n_p . q_v(x) + d_p + 1       (bilinear in n and x)
//   per pair, obstacle side                  1 - n_p . a - d_p            (linear in the plane)
// The model's position bounds are bounds on the x part of y (the planes are unbounded), for NLopt's
// own bound handling. Cost: the model's, which depends on x only. Gradients are analytic; the
// Jacobian is written dense and row-major, the layout NLopt's vector constraints take.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "optimization/spline_model.hpp"

namespace foresight::mader {

class JointProblem {
 public:
  /// The model (and its problem) must outlive this.
  explicit JointProblem(const SplineModel& model);

  int num_variables() const { return num_x_ + 4 * num_pairs_; }
  int num_constraints() const { return num_constraints_; }
  int num_pairs() const { return num_pairs_; }
  const SplineModel& model() const { return model_; }

  /// y from free variables and planes (plane shape checked by the model).
  std::vector<double> pack(const Eigen::VectorXd& x, const PlaneSet& planes) const;
  Eigen::VectorXd free_variables(const double* y) const;
  PlaneSet planes(const double* y) const;
  /// Per entry of y: the model's bounds on x, -+infinity on the planes.
  std::vector<double> lower_bounds() const;
  std::vector<double> upper_bounds() const;

  /// The cost and, if gradient != nullptr, its gradient (num_variables() values).
  double cost(const double* y, double* gradient) const;
  /// All constraint values and, if jacobian != nullptr, the row-major num_constraints() x
  /// num_variables() Jacobian.
  void constraints(const double* y, double* values, double* jacobian) const;

 private:
  const SplineModel& model_;
  int num_x_;
  int num_pairs_;
  int num_constraints_;
};

}  // namespace foresight::mader
