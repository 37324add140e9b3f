#include "cv_update.hpp"

#include <gtest/gtest.h>

#include <random>

#include "dense_reference_kf.hpp"

namespace foresight::kf_cv {
namespace {

constexpr std::uint64_t kUpdateSeed = 7781;

// One predict + update step derived by hand (GTSAM style). Per axis the prior is
// x = [1; 2], P = [[1, 0], [0, 4]]; dt = 0.5, q = 2, R = 1. Prediction (eqs. 10-11):
//   x = [2; 2], Ppp = 1 + dt^2 4 + q dt^3/3 = 25/12, Ppv = dt 4 + q dt^2/2 = 9/4, Pvv = 4 + q dt
//   = 5.
// Update (eqs. 12-16): S = 25/12 + 1 = 37/12, K = [25/37; 27/37],
//   Ppp+ = Ppp R/S = 25/37, Ppv+ = Ppv R/S = 27/37, Pvv+ = 5 - (9/4)^2/S = 497/148.
// Residuals y = (1, -2, 0.5) per axis, so NIS = (1 + 4 + 0.25) / S = 63/37.
TEST(CvUpdate, OnePredictUpdateStepMatchesTheHandDerivation) {
  predictors::CvGaussian belief;
  belief.position = Vec3::Constant(1.0);
  belief.velocity = Vec3::Constant(2.0);
  belief.pp = Mat3::Identity();
  belief.vv = 4.0 * Mat3::Identity();
  predictors::predict(belief, 0.5, Vec3::Constant(2.0));
  EXPECT_TRUE(belief.pp.isApprox(25.0 / 12.0 * Mat3::Identity(), 1e-15));
  EXPECT_TRUE(belief.pv.isApprox(9.0 / 4.0 * Mat3::Identity(), 1e-15));
  EXPECT_TRUE(belief.vv.isApprox(5.0 * Mat3::Identity(), 1e-15));

  const Vec3 y(1.0, -2.0, 0.5);
  const Vec3 z = Vec3::Constant(2.0) + y;
  const Mat3 r = Mat3::Identity();
  const Innovation innovation = compute_innovation(belief, z, r);
  ASSERT_TRUE(innovation.valid());
  EXPECT_NEAR(innovation.nis, 63.0 / 37.0, 1e-14);
  EXPECT_TRUE(innovation.residual.isApprox(y, 1e-15));

  joseph_update(belief, innovation, r);
  EXPECT_TRUE(belief.position.isApprox(Vec3::Constant(2.0) + 25.0 / 37.0 * y, 1e-15));
  EXPECT_TRUE(belief.velocity.isApprox(Vec3::Constant(2.0) + 27.0 / 37.0 * y, 1e-15));
  EXPECT_TRUE(belief.pp.isApprox(25.0 / 37.0 * Mat3::Identity(), 1e-14)) << belief.pp;
  EXPECT_TRUE(belief.pv.isApprox(27.0 / 37.0 * Mat3::Identity(), 1e-14)) << belief.pv;
  EXPECT_TRUE(belief.vv.isApprox(497.0 / 148.0 * Mat3::Identity(), 1e-14)) << belief.vv;
}

TEST(CvUpdate, BlockJosephUpdateEqualsTheDenseTextbookUpdate) {
  std::mt19937_64 rng(kUpdateSeed);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial) + ", seed " + std::to_string(kUpdateSeed));
    Mat6 m;
    Vec6 x;
    Mat3 a;
    Vec3 z;
    for (int i = 0; i < 36; ++i) m(i / 6, i % 6) = normal(rng);
    for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = normal(rng);
    for (int i = 0; i < 6; ++i) x(i) = normal(rng);
    for (int i = 0; i < 3; ++i) z(i) = normal(rng);
    const Mat6 p = m * m.transpose() + 0.05 * Mat6::Identity();
    const Mat3 r = a * a.transpose() + 0.01 * Mat3::Identity();

    predictors::CvGaussian belief = predictors::CvGaussian::from(x, p);
    const Innovation innovation = compute_innovation(belief, z, r);
    ASSERT_TRUE(innovation.valid());
    joseph_update(belief, innovation, r);
    predictors::reference::DenseKf dense{x, p};
    const double nis = dense.update(z, r);

    EXPECT_NEAR(innovation.nis, nis, 1e-9 * (1.0 + nis));
    EXPECT_TRUE(belief.state().isApprox(dense.x, 1e-9));
    EXPECT_TRUE(belief.covariance().isApprox(dense.p, 1e-9)) << belief.covariance() << "\n\n"
                                                             << dense.p;
    EXPECT_EQ(belief.pp, belief.pp.transpose());
    EXPECT_EQ(belief.vv, belief.vv.transpose());
  }
}

TEST(CvUpdate, InnovationReportsANonPositiveDefiniteS) {
  predictors::CvGaussian belief;  // Ppp = 0
  EXPECT_FALSE(compute_innovation(belief, Vec3::Zero(), Mat3::Zero()).valid());
}

}  // namespace
}  // namespace foresight::kf_cv
