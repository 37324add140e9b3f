#include "optimization/convex_qcqp.hpp"

#include <gtest/gtest.h>

#include <random>

namespace foresight::mader {
namespace {

/// min |x - target|^2 (as 0.5 x'Hx + g'x with the constant dropped).
ConvexQcqp distance_to(const Eigen::VectorXd& target) {
  ConvexQcqp problem;
  const auto n = target.size();
  problem.H = 2.0 * Eigen::MatrixXd::Identity(n, n);
  problem.g = -2.0 * target;
  problem.rows.G.resize(0, n);
  problem.rows.h.resize(0);
  return problem;
}

/// |x - centre|^2 <= radius^2.
QuadraticConstraint ball(const Eigen::VectorXd& centre, double radius) {
  QuadraticConstraint constraint;
  constraint.P = 2.0 * Eigen::MatrixXd::Identity(centre.size(), centre.size());
  constraint.q = -2.0 * centre;
  constraint.r = centre.squaredNorm() - radius * radius;
  return constraint;
}

TEST(ConvexQcqp, ProjectsOntoABallWithItsMultiplier) {
  // min |x - a|^2 s.t. |x|^2 <= 1: x = a / |a|, and 2 (x - a) + z 2x = 0 gives z = |a| - 1.
  const Eigen::Vector3d a(3.0, -1.0, 2.0);
  ConvexQcqp problem = distance_to(a);
  problem.quadratic.push_back(ball(Eigen::Vector3d::Zero(), 1.0));
  const QcqpSolution solution = solve_qcqp(problem, Eigen::Vector3d::Zero(), Deadline::never());
  ASSERT_TRUE(solution.converged) << solution.message;
  EXPECT_TRUE(solution.x.isApprox(a.normalized(), 1e-8)) << solution.x.transpose();
  EXPECT_NEAR(solution.quadratic_multipliers[0], a.norm() - 1.0, 1e-7);
  EXPECT_LE(solution.iterations, 30);
}

TEST(ConvexQcqp, ClipsToABoxFromAnInfeasibleStart) {
  // Separable: each coordinate is the target clipped to [-1, 1]; the multiplier of an active
  // bound is 2 |target - bound|.
  const Eigen::Vector4d target(2.0, -0.5, -3.0, 0.25);
  ConvexQcqp problem = distance_to(target);
  problem.rows.G.resize(8, 4);
  problem.rows.G << Eigen::Matrix4d::Identity(), -Eigen::Matrix4d::Identity();
  problem.rows.h = Eigen::VectorXd::Ones(8);
  const QcqpSolution solution =
      solve_qcqp(problem, Eigen::Vector4d::Constant(10.0), Deadline::never());
  ASSERT_TRUE(solution.converged) << solution.message;
  EXPECT_TRUE(solution.x.isApprox(Eigen::Vector4d(1.0, -0.5, -1.0, 0.25), 1e-8));
  EXPECT_NEAR(solution.row_multipliers[0], 2.0, 1e-7);
  EXPECT_NEAR(solution.row_multipliers[6], 4.0, 1e-7);
  EXPECT_NEAR(solution.row_multipliers[1], 0.0, 1e-7);
}

TEST(ConvexQcqp, ReportsAnInfeasibleProblem) {
  // x <= -1 and |x| <= 0.5 have nothing in common.
  ConvexQcqp problem = distance_to(Eigen::Vector2d(1.0, 0.0));
  problem.rows.G = Eigen::RowVector2d(1.0, 0.0);
  problem.rows.h = Eigen::VectorXd::Constant(1, -1.0);
  problem.quadratic.push_back(ball(Eigen::Vector2d::Zero(), 0.5));
  const QcqpSolution solution = solve_qcqp(problem, Eigen::Vector2d::Zero(), Deadline::never());
  EXPECT_FALSE(solution.converged);
  EXPECT_FALSE(solution.message.empty());
}

TEST(ConvexQcqp, StopsAtAnExpiredDeadline) {
  ConvexQcqp problem = distance_to(Eigen::Vector2d(3.0, 0.0));
  problem.quadratic.push_back(ball(Eigen::Vector2d::Zero(), 1.0));
  const QcqpSolution solution =
      solve_qcqp(problem, Eigen::Vector2d::Zero(), Deadline::in_seconds(0.0));
  EXPECT_FALSE(solution.converged);
  EXPECT_NE(solution.message.find("deadline"), std::string::npos) << solution.message;
}

TEST(ConvexQcqp, SolvesAnUnconstrainedProblemInOneStep) {
  const ConvexQcqp problem = distance_to(Eigen::Vector3d(1.0, 2.0, 3.0));
  const QcqpSolution solution = solve_qcqp(problem, Eigen::Vector3d::Zero(), Deadline::never());
  ASSERT_TRUE(solution.converged);
  EXPECT_TRUE(solution.x.isApprox(Eigen::Vector3d(1.0, 2.0, 3.0), 1e-12));
}

// Random feasible problems (the origin strictly inside every constraint): the interior-point
// solution satisfies the KKT conditions, and NLopt's SLSQP finds nothing cheaper.
TEST(ConvexQcqp, RandomProblemsAreSolvedToKktPointsThatSlsqpCannotImprove) {
  const std::uint64_t seed = 17;
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 2 + trial % 6;
    Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(random); });
    ConvexQcqp problem;
    problem.H = A.transpose() * A + 0.1 * Eigen::MatrixXd::Identity(n, n);
    problem.g = 20.0 * Eigen::VectorXd::NullaryExpr(n, [&] { return normal(random); });
    const int rows = 5 + 10 * (trial % 3);
    problem.rows.G = Eigen::MatrixXd::NullaryExpr(rows, n, [&] { return normal(random); });
    problem.rows.h =
        Eigen::VectorXd::NullaryExpr(rows, [&] { return 1.0 + std::abs(normal(random)); });
    for (int q = 0; q < 3; ++q) {
      problem.quadratic.push_back(
          ball(Eigen::VectorXd::NullaryExpr(n, [&] { return 0.3 * normal(random); }), 2.0));
    }
    const Eigen::VectorXd start =
        Eigen::VectorXd::NullaryExpr(n, [&] { return 3.0 * normal(random); });
    const QcqpSolution solution = solve_qcqp(problem, start, Deadline::never());
    ASSERT_TRUE(solution.converged)
        << "seed " << seed << ", trial " << trial << ": " << solution.message;

    // KKT with the solver's multipliers.
    Eigen::VectorXd lagrangian = problem.H * solution.x + problem.g;
    lagrangian += problem.rows.G.transpose() * solution.row_multipliers;
    for (std::size_t q = 0; q < problem.quadratic.size(); ++q) {
      lagrangian += solution.quadratic_multipliers[static_cast<Eigen::Index>(q)] *
                    problem.quadratic[q].gradient(solution.x);
    }
    EXPECT_LT(lagrangian.lpNorm<Eigen::Infinity>(), 1e-6) << "trial " << trial;
    const Eigen::VectorXd row_values = problem.rows.G * solution.x - problem.rows.h;
    EXPECT_LE(row_values.maxCoeff(), 1e-9);
    EXPECT_GE(solution.row_multipliers.minCoeff(), 0.0);
    EXPECT_LT(row_values.cwiseProduct(solution.row_multipliers).cwiseAbs().maxCoeff(), 1e-7);
    for (std::size_t q = 0; q < problem.quadratic.size(); ++q) {
      const double value = problem.quadratic[q].value(solution.x);
      EXPECT_LE(value, 1e-9);
      EXPECT_LT(std::abs(value * solution.quadratic_multipliers[static_cast<Eigen::Index>(q)]),
                1e-7);
    }

    const QcqpSolution reference = solve_qcqp_slsqp(problem, start, Deadline::never());
    if (reference.primal_residual <= 1e-9) {
      EXPECT_GE(problem.objective(reference.x),
                problem.objective(solution.x) -
                    1e-7 * std::max(1.0, std::abs(problem.objective(solution.x))))
          << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace foresight::mader
