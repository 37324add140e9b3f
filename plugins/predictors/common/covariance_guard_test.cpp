#include "covariance_guard.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <random>

namespace foresight::predictors {
namespace {

constexpr std::uint64_t kGuardSeed = 5501;

/// V diag(eigenvalues) V' for a random rotation V.
Mat6 with_eigenvalues(const Vec6& eigenvalues, std::mt19937_64& rng, Mat6* rotation = nullptr) {
  std::normal_distribution<double> normal;
  Mat6 m;
  for (int i = 0; i < 36; ++i) m(i / 6, i % 6) = normal(rng);
  const Mat6 v = Eigen::HouseholderQR<Mat6>(m).householderQ();
  if (rotation != nullptr) *rotation = v;
  const Mat6 p = v * eigenvalues.asDiagonal() * v.transpose();
  return 0.5 * (p + p.transpose());
}

TEST(CovarianceGuard, BlockedTestAgreesWithTheDenseCholesky) {
  std::mt19937_64 rng(kGuardSeed);
  for (const double smallest : {1.0, 1e-6, 1e-12, -1e-9, -1e-3, -1.0}) {
    for (int trial = 0; trial < 20; ++trial) {
      Vec6 eigenvalues;
      eigenvalues << 4.0, 3.0, 2.0, 1.0, 0.5, smallest;
      const Mat6 p = with_eigenvalues(eigenvalues, rng);
      const bool dense = Eigen::LLT<Mat6>(p).info() == Eigen::Success;
      EXPECT_EQ(is_positive_definite(CvGaussian::from(Vec6::Zero(), p)), dense)
          << "smallest eigenvalue " << smallest << ", trial " << trial << ", seed " << kGuardSeed;
    }
  }
}

TEST(CovarianceGuard, LeavesAPositiveDefiniteCovarianceAlone) {
  Mat6 p = Mat6::Identity();
  p(0, 3) = p(3, 0) = 0.5;
  const Mat6 before = p;
  EXPECT_FALSE(ensure_positive_definite(p));
  EXPECT_EQ(p, before);
}

TEST(CovarianceGuard, ClipsNegativeEigenvaluesAndKeepsTheRest) {
  // P = V diag(4, 3, 2, 1, 1e-3, -1e-2) V' for a random rotation V: the repair is
  // V diag(4, 3, 2, 1, 1e-3, 4e-10) V' (the floor is kEigenvalueFloor times the largest).
  std::mt19937_64 rng(kGuardSeed);
  Vec6 eigenvalues;
  eigenvalues << 4.0, 3.0, 2.0, 1.0, 1e-3, -1e-2;
  Mat6 v;
  Mat6 p = with_eigenvalues(eigenvalues, rng, &v);

  ASSERT_TRUE(ensure_positive_definite(p));
  EXPECT_EQ(Eigen::LLT<Mat6>(p).info(), Eigen::Success);
  Vec6 expected = eigenvalues;
  expected(5) = kEigenvalueFloor * 4.0;
  const Mat6 nearest = v * expected.asDiagonal() * v.transpose();
  EXPECT_LT((p - nearest).norm(), 1e-12) << "seed " << kGuardSeed;
}

TEST(CovarianceGuard, RepairsABeliefThroughItsBlocks) {
  std::mt19937_64 rng(kGuardSeed);
  Vec6 eigenvalues;
  eigenvalues << 4.0, 3.0, 2.0, 1.0, 1e-3, -1e-2;
  CvGaussian belief = CvGaussian::from(Vec6::Constant(1.0), with_eigenvalues(eigenvalues, rng));
  ASSERT_TRUE(ensure_positive_definite(belief));
  EXPECT_TRUE(is_positive_definite(belief));
  EXPECT_EQ(belief.state(), Vec6::Constant(1.0));
  EXPECT_FALSE(ensure_positive_definite(belief));
}

}  // namespace
}  // namespace foresight::predictors
