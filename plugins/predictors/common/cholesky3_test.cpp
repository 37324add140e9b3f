#include "cholesky3.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

namespace foresight::predictors {
namespace {

constexpr std::uint64_t kCholeskySeed = 8080;

TEST(Cholesky3, MatchesEigensFactorAndSolves) {
  std::mt19937_64 rng(kCholeskySeed);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial) + ", seed " + std::to_string(kCholeskySeed));
    Mat3 m;
    Eigen::Matrix<double, 3, 6> b;
    for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = normal(rng);
    for (int i = 0; i < 18; ++i) b(i / 6, i % 6) = normal(rng);
    const Mat3 a = m * m.transpose() + 1e-3 * Mat3::Identity();
    const Cholesky3 mine(a);
    const Eigen::LLT<Mat3> eigen(a);
    ASSERT_TRUE(mine.ok());
    const Mat3 l = eigen.matrixL();
    EXPECT_TRUE(mine.matrix_l().isApprox(l, 1e-12));
    EXPECT_TRUE(mine.solve(b).isApprox(eigen.solve(b), 1e-9));
    const Eigen::Matrix<double, 3, 6> lower = eigen.matrixL().solve(b);
    EXPECT_TRUE(mine.solve_lower(b).isApprox(lower, 1e-9));
  }
}

TEST(Cholesky3, RefusesMatricesThatAreNotPositiveDefinite) {
  Mat3 indefinite = Mat3::Identity();
  indefinite(0, 1) = indefinite(1, 0) = 2.0;
  EXPECT_FALSE(Cholesky3(indefinite).ok());
  EXPECT_FALSE(Cholesky3(Mat3::Zero()).ok());
  EXPECT_FALSE(Cholesky3(Vec3(1.0, 1.0, -1e-12).asDiagonal()).ok());
  EXPECT_FALSE(Cholesky3(Mat3::Constant(std::numeric_limits<double>::quiet_NaN())).ok());
  EXPECT_FALSE(
      Cholesky3(Vec3(1.0, std::numeric_limits<double>::infinity(), 1.0).asDiagonal()).ok());
  EXPECT_FALSE(Cholesky3().ok());
  EXPECT_TRUE(Cholesky3(Vec3(1e-12, 1.0, 1e6).asDiagonal()).ok());
}

}  // namespace
}  // namespace foresight::predictors
