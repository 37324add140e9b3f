#include "cv_gaussian.hpp"

#include <gtest/gtest.h>

#include <random>

#include "dense_reference_kf.hpp"

namespace foresight::predictors {
namespace {

constexpr std::uint64_t kGaussianSeed = 20240611;

/// A random symmetric positive definite 6x6 covariance with full cross-correlations.
Mat6 random_covariance(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Mat6 m;
  for (int i = 0; i < 36; ++i) m(i / 6, i % 6) = normal(rng);
  return m * m.transpose() + 0.1 * Mat6::Identity();
}

CvGaussian random_belief(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Vec6 x;
  for (int i = 0; i < 6; ++i) x(i) = normal(rng);
  return CvGaussian::from(x, random_covariance(rng));
}

TEST(CvGaussian, BlocksRoundTripThroughTheDenseLayout) {
  std::mt19937_64 rng(kGaussianSeed);
  const CvGaussian belief = random_belief(rng);
  const CvGaussian again = CvGaussian::from(belief.state(), belief.covariance());
  EXPECT_EQ(again.state(), belief.state());
  EXPECT_EQ(again.covariance(), belief.covariance());
  EXPECT_EQ(belief.state().head<3>(), belief.position);  // the paper's layout [q; q_dot]
}

TEST(CvGaussian, PredictEqualsTheDenseEquations10And11) {
  std::mt19937_64 rng(kGaussianSeed);
  for (const double dt : {0.0, 1e-3, 0.1, 0.73, 5.0}) {
    SCOPED_TRACE("dt = " + std::to_string(dt) + ", seed " + std::to_string(kGaussianSeed));
    CvGaussian belief = random_belief(rng);
    reference::DenseKf dense{belief.state(), belief.covariance()};
    predict(belief, dt, Vec3::Constant(0.7));
    dense.predict(dt, 0.7);
    EXPECT_TRUE(belief.state().isApprox(dense.x, 1e-13));
    EXPECT_TRUE(belief.covariance().isApprox(dense.p, 1e-13)) << belief.covariance() << "\n\n"
                                                              << dense.p;
  }
}

TEST(CvGaussian, PredictionsOverTwoIntervalsComposeToOneOverTheirSum) {
  // The continuous white-noise-acceleration Q composes exactly: non-uniform dt costs nothing.
  std::mt19937_64 rng(kGaussianSeed);
  const CvGaussian start = random_belief(rng);
  CvGaussian twice = start;
  predict(twice, 0.037, Vec3::Constant(2.5));
  predict(twice, 0.411, Vec3::Constant(2.5));
  CvGaussian once = start;
  predict(once, 0.448, Vec3::Constant(2.5));
  EXPECT_TRUE(twice.state().isApprox(once.state(), 1e-14));
  EXPECT_TRUE(twice.covariance().isApprox(once.covariance(), 1e-14));
}

TEST(CvGaussian, ClosedFormPositionCovarianceEqualsTheRecursionOfEquation18) {
  std::mt19937_64 rng(kGaussianSeed);
  const CvGaussian belief = random_belief(rng);
  const double q = 1.3;
  const double lead = 0.023;
  const double step = 0.1;
  // The naive recursion: predict to the first grid point, then P <- A P A' + Q per step.
  reference::DenseKf dense{belief.state(), belief.covariance()};
  dense.predict(lead, q);
  for (int k = 0; k <= 60; ++k) {
    const Mat3 closed = PositionCovarianceAhead(belief, Vec3::Constant(q)).at(lead + k * step);
    const Mat3 recursed = dense.p.topLeftCorner<3, 3>();
    EXPECT_TRUE(closed.isApprox(recursed, 1e-12))
        << "k = " << k << ", seed " << kGaussianSeed << "\n"
        << closed << "\n\n"
        << recursed;
    dense.predict(step, q);
  }
}

}  // namespace
}  // namespace foresight::predictors
