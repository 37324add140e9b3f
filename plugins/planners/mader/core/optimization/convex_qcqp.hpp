// ConvexQcqp: a small dense convex quadratically constrained quadratic programme,
//   minimise 0.5 x'Hx + g'x   subject to   G x <= h   and   0.5 x'P_i x + q_i'x + r_i <= 0,
// with H and every P_i positive semidefinite, and a primal-dual interior-point solver for it.
//
// Why a hand-written solver: the fixed-planes problem (a handful of variables, a few hundred rows,
// a dozen sphere constraints) is solved on every replan within a budget of well under a
// millisecond, to optimality. NLopt's LD_SLSQP on the same problem (solve_fixed_planes_slsqp,
// kept as the library reference) is slower and stops on its own tolerances instead of at a
// verified KKT point; the measurements are in optimization_benchmark.cpp and optimizer.hpp.
//
// The method: slacks s (c(x) + s = 0, s > 0) and multipliers z > 0; Newton steps on the perturbed
// KKT conditions, reduced to the n x n system (W + J' Z S^-1 J) dx = ..., with W the Hessian of
// the Lagrangian; Mehrotra's predictor-corrector centring; steps kept inside s, z > 0 by the
// fraction-to-boundary rule. It starts anywhere (an infeasible start only enlarges the slacks)
// and stops when the primal and dual residuals and the duality measure are all below tolerance,
// which makes the returned z the KKT multipliers of the returned x.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "foresight/deadline.hpp"

namespace foresight::mader {

/// Rows G x <= h.
struct LinearRows {
  Eigen::MatrixXd G;
  Eigen::VectorXd h;
  Eigen::Index size() const { return h.size(); }
};

/// 0.5 x'Px + q'x + r <= 0.
struct QuadraticConstraint {
  Eigen::MatrixXd P;
  Eigen::VectorXd q;
  double r = 0.0;
  double value(const Eigen::VectorXd& x) const { return 0.5 * x.dot(P * x) + q.dot(x) + r; }
  Eigen::VectorXd gradient(const Eigen::VectorXd& x) const { return P * x + q; }
};

struct ConvexQcqp {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  LinearRows rows;
  std::vector<QuadraticConstraint> quadratic;
  double objective(const Eigen::VectorXd& x) const { return 0.5 * x.dot(H * x) + g.dot(x); }
};

struct QcqpOptions {
  double tolerance = 1e-9;  ///< on the primal and dual residuals and the mean complementarity
  int max_iterations = 60;
};

struct QcqpSolution {
  bool converged = false;
  Eigen::VectorXd x;
  Eigen::VectorXd row_multipliers;        ///< z for G x <= h
  Eigen::VectorXd quadratic_multipliers;  ///< z for the quadratic constraints
  int iterations = 0;
  double primal_residual = 0.0;  ///< max violation of a constraint at x
  double dual_residual = 0.0;    ///< |gradient of the Lagrangian|_inf at (x, z)
  std::string message;
};

/// Solves from `start` (any point). converged = false when it runs out of iterations or time
/// (the problem is then most likely infeasible); x is then the last iterate.
QcqpSolution solve_qcqp(const ConvexQcqp& problem, const Eigen::VectorXd& start,
                        const Deadline& deadline, const QcqpOptions& options = {});

/// The same problem with NLopt's LD_SLSQP and analytic gradients: the library reference of the
/// benchmark and an independent solve for the tests. It reports no multipliers; converged means
/// NLopt stopped on a tolerance at a point within options.tolerance of feasible.
QcqpSolution solve_qcqp_slsqp(const ConvexQcqp& problem, const Eigen::VectorXd& start,
                              const Deadline& deadline, const QcqpOptions& options = {});

}  // namespace foresight::mader
