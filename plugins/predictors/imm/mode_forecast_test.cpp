// ModeForecast against the full prediction it shortcuts: at every look-ahead, its mean and
// covariance are the position block of propagate()'s f(x) and F P F' + Q, for each model, with a
// covariance that couples every pair of owned components, and for ct at turn angles on both sides
// of the series switch of the trigonometric ratios; and its grid walk, which is at() along the
// grid.
#include "mode_forecast.hpp"

#include <gtest/gtest.h>

#include <random>

#include "imm_test_support.hpp"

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
        EXPECT_LT((covariance - expected).cwiseAbs().maxCoeff(),
                  1e-12 * expected.cwiseAbs().maxCoeff())
            << to_string(model) << " omega " << omega << " tau " << tau;
        EXPECT_EQ(covariance, covariance.transpose());
      }
    }
  }
}

TEST(ModeForecast, ItsGridWalkIsAtAtEveryPoint) {
  // ct steps its sine and cosine by angle addition along the walk: they drift by about an ulp a
  // step, far below this tolerance; cv and ca evaluate the same polynomials as at().
  for (const MotionModel model : {MotionModel::cv, MotionModel::ca, MotionModel::ct}) {
    for (const double omega : {0.7, -2.5, 1e-5}) {
      StateVector x;
      x << 1.0, -2.0, 1.5, 3.0, 1.2, -0.4, 0.8, -1.1, 0.3, omega;
      x = x.cwiseProduct(owned_components(model));
      ModeForecast forecast(model, x, coupled_covariance(model), densities());
      const double first = 0.03;
      const double step = 0.1;
      forecast.start_grid(first, step);
      for (int k = 0; k <= 40; ++k) {
        Vec3 expected_mean, mean;
        Mat3 expected, covariance;
        forecast.at(first + k * step, expected_mean, expected);
        forecast.next(mean, covariance);
        const double scale = expected.cwiseAbs().maxCoeff();
        EXPECT_LT((mean - expected_mean).cwiseAbs().maxCoeff(), 1e-12 * expected_mean.norm())
            << to_string(model) << " omega " << omega << " point " << k;
        EXPECT_LT((covariance - expected).cwiseAbs().maxCoeff(), 1e-12 * scale)
            << to_string(model) << " omega " << omega << " point " << k;
      }
    }
  }
}

}  // namespace
}  // namespace foresight::imm
