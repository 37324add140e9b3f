#include "lbfgs_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace foresight::ego {
namespace {

// Jerk and terminal terms only (no bodies, limits far away): the cost is quadratic in the free
// points, so its minimiser solves a linear system, built here from the cost's own gradient
// (affine in the free points: column i of the matrix is g(e_i) - g(0)).
class QuadraticSolve : public ::testing::TestWithParam<EndCondition> {
 protected:
  QuadraticSolve() : basis_(8) {
    cost_.basis = &basis_;
    cost_.delta_t = 0.3;
    cost_.max_vel = 1e3;
    cost_.max_acc = 1e3;
    cost_.local_target = Vec3(3.0, 1.0, 0.5);
    q_ = ControlPoints::Zero(3, basis_.num_control_points());
    for (Eigen::Index i = 3; i < q_.cols(); ++i)
      q_.col(i) = Vec3(0.4 * static_cast<double>(i), 0.0, 0.0);
    const Eigen::Index last = q_.cols() - 1;
    q_.col(last - 1) = q_.col(last - 2);
    q_.col(last) = q_.col(last - 2);
  }

  Eigen::Index free_count() const {
    return q_.cols() - 3 - (GetParam() == EndCondition::free ? 2 : 3);
  }

  /// The free points' gradient (a free end carries its two copies').
  Eigen::VectorXd free_gradient(const Eigen::VectorXd& x) const {
    ControlPoints q = q_;
    q.middleCols(3, free_count()) = Eigen::Map<const Eigen::Matrix3Xd>(x.data(), 3, free_count());
    const Eigen::Index last = q.cols() - 1;
    if (GetParam() == EndCondition::free) q.col(last - 1) = q.col(last) = q.col(last - 2);
    ControlPoints g = ControlPoints::Zero(3, q.cols());
    cost_.weighted(weights_, q, &g);
    Eigen::Matrix3Xd free = g.middleCols(3, free_count());
    if (GetParam() == EndCondition::free)
      free.col(free_count() - 1) += g.col(last - 1) + g.col(last);
    return Eigen::Map<const Eigen::VectorXd>(free.data(), free.size());
  }

  planners::SplineBasis basis_;
  SplineCost cost_;
  CostWeights weights_;
  ControlPoints q_;
};

TEST_P(QuadraticSolve, ReachesTheLinearSystemsMinimiserInAFewIterations) {
  const auto n = 3 * free_count();
  const Eigen::VectorXd at_zero = free_gradient(Eigen::VectorXd::Zero(n));
  Eigen::MatrixXd curvature(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    curvature.col(i) = free_gradient(Eigen::VectorXd::Unit(n, i)) - at_zero;
  const Eigen::VectorXd expected = curvature.ldlt().solve(-at_zero);

  SolverSettings settings;
  settings.gradient_tolerance = 1e-9;
  ControlPoints q = q_;
  const SolveSummary summary = minimise_free_points(cost_, weights_, GetParam(), q, settings);
  ASSERT_TRUE(summary.usable);
  const Eigen::Matrix3Xd found = q.middleCols(3, free_count());
  EXPECT_LT((Eigen::Map<const Eigen::VectorXd>(found.data(), n) - expected).cwiseAbs().maxCoeff(),
            1e-6);
  // In the preconditioned variables this cost is |y - y*|^2 plus a constant: one line search
  // lands on it.
  EXPECT_LE(summary.iterations, 4);
}

INSTANTIATE_TEST_SUITE_P(BothEnds, QuadraticSolve,
                         ::testing::Values(EndCondition::free, EndCondition::fixed));

}  // namespace
}  // namespace foresight::ego
