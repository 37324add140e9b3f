#include "velocity_reversion.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace foresight::kf_cv {
namespace {

struct Discretised {
  double displacement_gain;  ///< Phi(0, 1)
  double position_variance;  ///< Q(0, 0) for unit noise density
};

/// One axis of dq = q_dot dt, dq_dot = -q_dot / tau_c dt + dW, discretised over tau by Van Loan's
/// matrix exponential: expm([-F, G G'; 0, F'] tau) = [., Phi^-1 Q; 0, Phi'].
Discretised van_loan(double time_constant, double tau) {
  Eigen::Matrix2d f;
  f << 0.0, 1.0, 0.0, -1.0 / time_constant;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m.topLeftCorner<2, 2>() = -f * tau;
  m(1, 3) = tau;  // G G' = [0, 0; 0, 1]
  m.bottomRightCorner<2, 2>() = f.transpose() * tau;
  const Eigen::Matrix4d e = m.exp();
  const Eigen::Matrix2d phi = e.bottomRightCorner<2, 2>().transpose();
  const Eigen::Matrix2d q = phi * e.topRightCorner<2, 2>();
  return {phi(0, 1), q(0, 0)};
}

TEST(VelocityReversion, ClosedFormEqualsTheMatrixExponentialOfTheOrnsteinUhlenbeckModel) {
  // tau / tau_c from 1.4e-4 to 3.3: both sides of the series threshold (0.1). Larger ratios make
  // Van Loan's exponential lose digits (Phi^-1 grows as e^(tau / tau_c)), not the closed form.
  for (const double time_constant : {0.3, 1.0, 7.0})
    for (const double tau : {1e-3, 0.01, 0.029, 0.031, 0.1, 0.5, 1.0}) {
      SCOPED_TRACE("tau_c = " + std::to_string(time_constant) + ", tau = " + std::to_string(tau));
      const VelocityReversion reversion(time_constant);
      const Discretised expected = van_loan(time_constant, tau);
      EXPECT_NEAR(reversion.displacement_gain(tau), expected.displacement_gain,
                  1e-12 * expected.displacement_gain);
      EXPECT_NEAR(reversion.noise_position_variance(tau), expected.position_variance,
                  1e-9 * expected.position_variance + 1e-18);
    }
}

TEST(VelocityReversion, TheSeriesAndTheClosedFormAgreeAtTheirBoundary) {
  const VelocityReversion reversion(1.0);
  // The neighbouring doubles of 0.1 (the threshold), on either side of it.
  const double below = reversion.noise_position_variance(std::nextafter(0.1, 0.0));
  const double above = reversion.noise_position_variance(std::nextafter(0.1, 1.0));
  EXPECT_NEAR(below, above, 1e-13 * above);
}

TEST(VelocityReversion, AnInfiniteTimeConstantIsConstantVelocityAndALongOneApproachesIt) {
  const VelocityReversion constant;
  const VelocityReversion long_memory(1e5);
  for (const double tau : {0.0, 0.1, 0.73, 2.0}) {
    EXPECT_EQ(constant.displacement_gain(tau), tau);
    EXPECT_EQ(constant.noise_position_variance(tau), tau * tau * tau / 3.0);
    // g = tau (1 - a/2 + ...), s = tau^3/3 (1 - 3a/4 + ...) with a = tau / tau_c.
    EXPECT_NEAR(long_memory.displacement_gain(tau), tau, tau * tau / 1e5);
    EXPECT_NEAR(long_memory.noise_position_variance(tau), tau * tau * tau / 3.0,
                tau * tau * tau * tau / 1e5);
  }
}

TEST(VelocityReversion, TheDisplacementIsBoundedAndTheSpreadBecomesARandomWalk) {
  const double time_constant = 0.4;
  const VelocityReversion reversion(time_constant);
  // g(5 s) = tau_c (1 - e^-12.5): below tau_c by a relative 3.7e-6.
  EXPECT_LT(reversion.displacement_gain(5.0), time_constant);
  EXPECT_GT(reversion.displacement_gain(5.0), time_constant * (1.0 - 4e-6));
  // For tau >> tau_c, s grows by tau_c^2 per second (velocity variance tau_c / 2 times the
  // integral 2 tau_c of its correlation e^(-|t| / tau_c)).
  const double slope =
      reversion.noise_position_variance(41.0) - reversion.noise_position_variance(40.0);
  EXPECT_NEAR(slope, time_constant * time_constant, 1e-12);
}

TEST(VelocityReversion, RejectsANonPositiveTimeConstant) {
  EXPECT_THROW(VelocityReversion(0.0), std::invalid_argument);
  EXPECT_THROW(VelocityReversion(-1.0), std::invalid_argument);
  EXPECT_THROW(VelocityReversion(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

}  // namespace
}  // namespace foresight::kf_cv
