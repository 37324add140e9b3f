// ModeForecast against the full prediction it shortcuts: at every look-ahead, its mean and
// covariance are the position block of propagate()'s f(x) and F P F' + Q, for each model, with a
// covariance that couples every pair of owned components, and for ct at turn angles on both sides
// of the series switch of the trigonometric ratios.
#include "imm/mode_forecast.hpp"

#include <gtest/gtest.h>

#include <random>
#include "imm/imm_test_support.hpp"

namespace foresight::imm {
namespace {

using test::densities;

/// A random positive definite covariance, zero outside the components `model` owns.
StateMatrix coupled_covariance(MotionModel model) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  StateMatrix root;
  for (Eigen::Index i = 0; i < root.size(); ++i) root(i) = normal(rng);
  const StateVector owned = owned_components(model);
  const StateMatrix p = root * root.transpose() + StateMatrix::Identity();
  return (p.array() * (owned * owned.transpose()).array()).matrix();
}

TEST(ModeForecast, IsThePositionBlockOfTheFullPrediction) {
  for (const MotionModel model : {MotionModel::cv, MotionModel::ca, MotionModel::ct}) {
    for (const double omega : {0.7, 1e-5}) {
      StateVector x;
      x << 1.0, -2.0, 1.5, 3.0, 1.2, -0.4, 0.8, -1.1, 0.3, omega;
      x = x.cwiseProduct(owned_components(model));
      const StateMatrix p = coupled_covariance(model);
      const ModeForecast forecast(model, x, p, densities());
      for (const double tau : {0.0, 0.05, 1.1, 2.0}) {
        const Transition t = propagate(model, x, tau, densities());
        const Mat3 expected =
            (t.jacobian * p * t.jacobian.transpose() + t.noise).topLeftCorner<3, 3>();
        Vec3 mean;
        Mat3 covariance;
        forecast.at(tau, mean, covariance);
        EXPECT_LT((mean - t.mean.head<3>()).cwiseAbs().maxCoeff(), 1e-12)
            << to_string(model) << " omega " << omega << " tau " << tau;
        EXPECT_LT((covariance - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff())
            << to_string(model) << " omega " << omega << " tau " << tau;
        EXPECT_EQ(covariance, covariance.transpose());
      }
    }
  }
}

}  // namespace
}  // namespace foresight::imm
