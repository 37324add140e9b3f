// The motion models against independent derivations: Jacobians by central differences, cv and ca
// against the closed-form CV prediction (cv_gaussian.hpp, kf_cv's) and against each other, the
// coordinated turn's flow against its geometry (a full circle) and its process noise against
// numerical integration of the continuous model, and the omega -> 0 limit.
#include "motion_models.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "cv_gaussian.hpp"
#include "imm_test_support.hpp"

namespace foresight::imm {
namespace {

StateVector sample_state(MotionModel model, double omega) {
  StateVector x;
  x << 1.0, -2.0, 1.5, 3.0, 1.2, -0.4, 0.8, -1.1, 0.3, omega;
  return x.cwiseProduct(owned_components(model));
}

using test::densities;

void expect_jacobian_matches_differences(MotionModel model, double omega, double tau) {
  const StateVector x = sample_state(model, omega);
  const StateVector owned = owned_components(model);
  const Transition t = propagate(model, x, tau, densities());
  constexpr double h = 1e-6;
  for (int c = 0; c < kStateSize; ++c) {
    if (owned(c) == 0.0) continue;
    StateVector plus = x, minus = x;
    plus(c) += h;
    minus(c) -= h;
    const StateVector numeric = (propagate(model, plus, tau, densities()).mean -
                                 propagate(model, minus, tau, densities()).mean) /
                                (2.0 * h);
    EXPECT_LT((numeric - t.jacobian.col(c)).cwiseAbs().maxCoeff(), 1e-7)
        << to_string(model) << " omega " << omega << " tau " << tau << " column " << c
        << "\nnumeric  " << numeric.transpose() << "\nanalytic " << t.jacobian.col(c).transpose();
  }
}

TEST(MotionModels, JacobiansMatchCentralDifferences) {
  for (const double tau : {0.01, 0.4, 2.0}) {
    expect_jacobian_matches_differences(MotionModel::cv, 0.0, tau);
    expect_jacobian_matches_differences(MotionModel::ca, 0.0, tau);
    for (const double omega : {0.0, 1e-6, -0.3, 1.7})
      expect_jacobian_matches_differences(MotionModel::ct, omega, tau);
  }
}

TEST(MotionModels, CvIsKfCvsModel) {
  const StateVector x = sample_state(MotionModel::cv, 0.0);
  StateMatrix p = StateMatrix::Zero();
  Mat6 p6;
  p6 << 2.0, 0.1, 0.0, 0.3, 0.0, 0.0,  //
      0.1, 1.5, 0.2, 0.0, 0.1, 0.0,    //
      0.0, 0.2, 1.0, 0.0, 0.0, 0.2,    //
      0.3, 0.0, 0.0, 4.0, 0.5, 0.0,    //
      0.0, 0.1, 0.0, 0.5, 3.0, 0.1,    //
      0.0, 0.0, 0.2, 0.0, 0.1, 2.5;
  p.topLeftCorner<6, 6>() = p6;
  const double dt = 0.37;
  const Transition t = propagate(MotionModel::cv, x, dt, densities());
  const StateMatrix predicted = t.jacobian * p * t.jacobian.transpose() + t.noise;

  predictors::CvGaussian belief = predictors::CvGaussian::from(x.head<6>(), p6);
  predictors::predict(belief, dt, Vec3::Constant(densities().cv_acceleration));
  EXPECT_LT((t.mean.head<6>() - belief.state()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((predicted.topLeftCorner<6, 6>() - belief.covariance()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(predicted.bottomRows<4>().cwiseAbs().maxCoeff(), 0.0) << "cv owns no a or omega";
}

TEST(MotionModels, CaWithZeroAccelerationAndNoJerkMovesLikeCv) {
  StateVector x = sample_state(MotionModel::ca, 0.0);
  x.segment<3>(kAcceleration).setZero();
  const Transition ca = propagate(MotionModel::ca, x, 0.8, densities());
  const Transition cv = propagate(MotionModel::cv, x, 0.8, densities());
  EXPECT_LT((ca.mean.head<6>() - cv.mean.head<6>()).cwiseAbs().maxCoeff(), 1e-15);
  // And a constant acceleration moves p by tau^2/2 a exactly.
  x.segment<3>(kAcceleration) = Vec3(0.5, -1.0, 2.0);
  const Transition accelerated = propagate(MotionModel::ca, x, 0.8, densities());
  EXPECT_LT((accelerated.mean.head<3>() - cv.mean.head<3>() - 0.32 * Vec3(0.5, -1.0, 2.0))
                .cwiseAbs()
                .maxCoeff(),
            1e-14);
}

TEST(MotionModels, ACoordinatedTurnClosesItsCircle) {
  const double omega = 0.9;
  const StateVector x = sample_state(MotionModel::ct, omega);
  const double period = 2.0 * kPi / omega;
  const Transition full = propagate(MotionModel::ct, x, period, densities());
  EXPECT_LT((full.mean.head<2>() - x.head<2>()).norm(), 1e-12);
  EXPECT_NEAR(full.mean(2), x(2) + period * x(5), 1e-12);
  EXPECT_LT((full.mean.segment<3>(kVelocity) - x.segment<3>(kVelocity)).norm(), 1e-12);
  // A quarter turn: the horizontal velocity turns left by 90 degrees, the position moves by the
  // radius |v|/omega along the old and the new heading.
  const Transition quarter = propagate(MotionModel::ct, x, period / 4.0, densities());
  const Eigen::Vector2d v = x.segment<2>(kVelocity);
  const Eigen::Vector2d left(-v.y(), v.x());
  EXPECT_LT((quarter.mean.segment<2>(kVelocity) - left).norm(), 1e-12);
  EXPECT_LT((quarter.mean.head<2>() - x.head<2>() - (v + left) / omega).norm(), 1e-12);
}

/// The (p, v) process noise of the ct model with q_omega = 0, by Simpson's rule on
/// integral_0^tau Phi(s) B q B' Phi(s)' ds, Phi(s) the exact flow over s for the known omega.
Eigen::Matrix<double, 6, 6> integrated_turn_noise(double omega, double tau, double q) {
  const int intervals = 400;
  Eigen::Matrix<double, 6, 6> sum = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i <= intervals; ++i) {
    const double s = tau * i / intervals;
    const StateVector x = sample_state(MotionModel::ct, omega);
    const Eigen::Matrix<double, 6, 3> g =
        propagate(MotionModel::ct, x, s, densities()).jacobian.block<6, 3>(0, kVelocity);
    const double weight = (i == 0 || i == intervals) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += weight * g * g.transpose();
  }
  return q * sum * (tau / intervals / 3.0);
}

TEST(MotionModels, TurnProcessNoiseIsTheIntegralOfTheContinuousModel) {
  ProcessNoiseDensities q = densities();
  q.ct_turn_rate = 1e-300;  // isolate the acceleration noise's exact discretisation
  for (const double omega : {0.0, 0.4, -2.5}) {
    const double tau = 0.9;
    const StateVector x = sample_state(MotionModel::ct, omega);
    const Transition t = propagate(MotionModel::ct, x, tau, q);
    const Eigen::Matrix<double, 6, 6> expected =
        integrated_turn_noise(omega, tau, q.ct_acceleration);
    EXPECT_LT((t.noise.topLeftCorner<6, 6>() - expected).cwiseAbs().maxCoeff(), 1e-9)
        << "omega " << omega << "\nclosed form\n"
        << t.noise.topLeftCorner<6, 6>() << "\nintegrated\n"
        << expected;
  }
}

TEST(MotionModels, TurnAtZeroRateIsConstantVelocity) {
  ProcessNoiseDensities q = densities();
  q.ct_acceleration = q.cv_acceleration;
  const StateVector x = sample_state(MotionModel::ct, 0.0);
  const Transition ct = propagate(MotionModel::ct, x, 1.3, q);
  const Transition cv = propagate(MotionModel::cv, x, 1.3, q);
  EXPECT_LT((ct.mean.head<6>() - cv.mean.head<6>()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT(
      (ct.jacobian.topLeftCorner<6, 6>() - cv.jacobian.topLeftCorner<6, 6>()).cwiseAbs().maxCoeff(),
      1e-14);
  // The turn-rate noise adds only along the lateral direction; the along-track and vertical
  // blocks are cv's.
  const Eigen::Vector2d along = x.segment<2>(kVelocity).normalized();
  const Eigen::Vector2d pp_along = ct.noise.topLeftCorner<2, 2>() * along;
  EXPECT_NEAR(along.dot(pp_along), cv.noise(0, 0), 1e-12);
  EXPECT_NEAR(ct.noise(2, 2), cv.noise(2, 2), 1e-14);
}

TEST(MotionModels, ProcessNoiseIsSymmetricPositiveSemidefiniteOnTheOwnedBlock) {
  for (const MotionModel model : {MotionModel::cv, MotionModel::ca, MotionModel::ct}) {
    const Transition t = propagate(model, sample_state(model, 1.2), 0.05, densities());
    EXPECT_EQ((t.noise - t.noise.transpose()).cwiseAbs().maxCoeff(), 0.0) << to_string(model);
    const Eigen::SelfAdjointEigenSolver<StateMatrix> solver(t.noise);
    EXPECT_GE(solver.eigenvalues().minCoeff(), -1e-15) << to_string(model);
    const StateVector unowned = StateVector::Ones() - owned_components(model);
    EXPECT_EQ((t.noise * unowned).cwiseAbs().maxCoeff(), 0.0) << to_string(model);
  }
}

}  // namespace
}  // namespace foresight::imm
