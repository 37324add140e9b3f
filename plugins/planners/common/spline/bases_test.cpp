#include "spline/bases.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace foresight::planners {
namespace {

using ::testing::HasSubstr;

Eigen::VectorXd powers(int degree, double u) {
  Eigen::VectorXd p(degree + 1);
  p(0) = 1.0;
  for (int k = 1; k <= degree; ++k) p(k) = p(k - 1) * u;
  return p;
}

void expect_partition_of_unity(const Eigen::MatrixXd& a, const char* name) {
  const Eigen::VectorXd sums = a.colwise().sum().transpose();
  Eigen::VectorXd e0 = Eigen::VectorXd::Zero(a.cols());
  e0(0) = 1.0;
  EXPECT_LT((sums - e0).cwiseAbs().maxCoeff(), 1e-13)
      << name << " column sums " << sums.transpose();
}

/// The smallest value of any basis polynomial on a dense grid of [0, 1].
double smallest_value_on_unit_interval(const Eigen::MatrixXd& a) {
  const int degree = static_cast<int>(a.cols()) - 1;
  double smallest = INFINITY;
  for (int s = 0; s <= 20000; ++s)
    smallest = std::min(smallest, (a * powers(degree, s / 20000.0)).minCoeff());
  return smallest;
}

TEST(Bases, EveryBasisIsAPartitionOfUnity) {
  expect_partition_of_unity(minvo_cubic(), "minvo_cubic");
  expect_partition_of_unity(minvo_quadratic(), "minvo_quadratic");
  for (int degree = 0; degree <= 7; ++degree)
    expect_partition_of_unity(bernstein(degree), "bernstein");
}

TEST(Bases, EveryBasisIsNonNegativeOnTheUnitInterval) {
  EXPECT_GE(smallest_value_on_unit_interval(minvo_cubic()), -1e-12);
  EXPECT_GE(smallest_value_on_unit_interval(minvo_quadratic()), -1e-12);
  for (int degree = 0; degree <= 7; ++degree)
    EXPECT_GE(smallest_value_on_unit_interval(bernstein(degree)), -1e-12) << "degree " << degree;
}

TEST(Bases, MinvoPolynomialsTouchZeroWhereTheOptimumSaysTheyDo) {
  // MINVO's optimality structure: lambda_1 and lambda_3 of the cubic vanish at u = 0, and
  // lambda_0 of the quadratic has a double root at (3 + sqrt 3) / 6. Without the zeros the simplex
  // could shrink further, so they are the property that makes it minimal.
  EXPECT_EQ(minvo_cubic()(1, 0), 0.0);
  EXPECT_EQ(minvo_cubic()(3, 0), 0.0);
  const double root = (3.0 + std::sqrt(3.0)) / 6.0;
  EXPECT_NEAR((minvo_quadratic() * powers(2, root))(0), 0.0, 1e-15);
  EXPECT_NEAR((minvo_quadratic() * powers(2, 1.0 - root))(2), 0.0, 1e-15);
  EXPECT_NEAR((minvo_quadratic() * powers(2, 0.0))(1), 0.0, 1e-15);
  EXPECT_NEAR((minvo_quadratic() * powers(2, 1.0))(1), 0.0, 1e-15);
}

TEST(Bases, MinvoCubicInverseMatchesTheTabulatedOne) {
  // The notes tabulate inv(A) for descending powers; in ascending powers its rows come reversed.
  // Rows u^3, u^2, u, 1; columns the MINVO vertices.
  Eigen::Matrix4d descending;
  descending << -0.0320327667, -0.0927309342, 0.3420572456, 1.1023313949,  //
      -0.0511149425, -0.0462726130, 0.5458234872, 1.0979806946,            //
      -0.0745478185, 0.2039519499, 0.7960480501, 1.0745478185,             //
      1, 1, 1, 1;
  const Eigen::Matrix4d tabulated = descending.colwise().reverse();
  EXPECT_LT((minvo_cubic().inverse() - tabulated).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Bases, MinvoQuadraticMatchesTheTabulatedValues) {
  Eigen::Matrix3d tabulated;                      // rows lambda_i, columns 1, u, u^2
  tabulated << 0.9330127019, -2.3660254038, 1.5,  //
      0, 3, -3,                                   //
      0.0669872981, -0.6339745962, 1.5;
  EXPECT_LT((minvo_quadratic() - tabulated).cwiseAbs().maxCoeff(), 1e-10);
  Eigen::Matrix3d inverse_descending;
  inverse_descending << -0.0773502692, 0.1666666667, 1.0773502692,  //
      -0.0773502692, 0.5, 1.0773502692,                             //
      1, 1, 1;
  const Eigen::Matrix3d inverse = inverse_descending.colwise().reverse();
  EXPECT_LT((minvo_quadratic().inverse() - inverse).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Bases, BernsteinCubicIsTheTextbookMatrix) {
  Eigen::Matrix4d expected;
  expected << 1, -3, 3, -1,  //
      0, 3, -6, 3,           //
      0, 0, 3, -3,           //
      0, 0, 0, 1;
  EXPECT_EQ(bernstein_cubic(), expected);
  Eigen::Matrix3d quadratic;
  quadratic << 1, -2, 1,  //
      0, 2, -2,           //
      0, 0, 1;
  EXPECT_EQ(bernstein_quadratic(), quadratic);
}

TEST(Bases, BernsteinOfAnyDegreeEvaluatesTheBinomialTerms) {
  for (int n = 0; n <= 7; ++n) {
    const Eigen::MatrixXd a = bernstein(n);
    for (double u : {0.0, 0.137, 0.5, 0.81, 1.0}) {
      const Eigen::VectorXd values = a * powers(n, u);
      for (int i = 0; i <= n; ++i) {
        const double binomial =
            std::tgamma(n + 1.0) / (std::tgamma(i + 1.0) * std::tgamma(n - i + 1.0));
        EXPECT_NEAR(values(i), binomial * std::pow(u, i) * std::pow(1.0 - u, n - i), 1e-13)
            << "degree " << n << " i " << i << " u " << u;
      }
    }
  }
  EXPECT_THROW(bernstein(-1), std::invalid_argument);
}

TEST(Bases, NamesRoundTripInAnyCase) {
  for (Basis basis : {Basis::minvo, Basis::bezier, Basis::b_spline})
    EXPECT_EQ(basis_from_string(to_string(basis)), basis);
  EXPECT_EQ(basis_from_string("minvo"), Basis::minvo);
  EXPECT_EQ(basis_from_string("Bezier"), Basis::bezier);
  EXPECT_EQ(basis_from_string("b_spline"), Basis::b_spline);
  EXPECT_STREQ(to_string(Basis::b_spline), "B_SPLINE");
}

TEST(Bases, AnUnknownNameListsTheChoices) {
  EXPECT_THAT([] { basis_from_string("bspline"); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("'bspline'"), HasSubstr("MINVO, BEZIER, B_SPLINE"))));
}

}  // namespace
}  // namespace foresight::planners
