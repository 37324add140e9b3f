#include "initial_guess.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "spline/spline_basis.hpp"

namespace foresight::ego {
namespace {

TrajectoryPoint moving_start() {
  TrajectoryPoint start;
  start.position = Vec3(1.0, -2.0, 0.5);
  start.velocity = Vec3(3.0, 1.0, -0.5);
  start.acceleration = Vec3(-1.0, 2.0, 0.0);
  return start;
}

Vec3 evaluate(const Eigen::Matrix<double, 3, 6>& c, double tau, int order) {
  Vec3 value = Vec3::Zero();
  for (int k = order; k < 6; ++k) {
    double falling = 1.0;
    for (int j = 0; j < order; ++j) falling *= k - j;
    value += falling * std::pow(tau, k - order) * c.col(k);
  }
  return value;
}

TEST(QuinticToRest, MeetsTheSixBoundaryConditions) {
  const TrajectoryPoint start = moving_start();
  const Vec3 target(4.0, 0.0, 1.0);
  const double T = 1.7;
  const Eigen::Matrix<double, 3, 6> c = quintic_to_rest(start, target, T);
  EXPECT_TRUE(evaluate(c, 0.0, 0).isApprox(start.position));
  EXPECT_TRUE(evaluate(c, 0.0, 1).isApprox(start.velocity));
  EXPECT_TRUE(evaluate(c, 0.0, 2).isApprox(start.acceleration));
  EXPECT_TRUE(evaluate(c, T, 0).isApprox(target));
  EXPECT_LT(evaluate(c, T, 1).norm(), 1e-12);
  EXPECT_LT(evaluate(c, T, 2).norm(), 1e-12);
}

TEST(InitialGuess, StartsInTheStartStateAndEndsAtRestOnTheTarget) {
  const TrajectoryPoint start = moving_start();
  const Vec3 target(4.0, 0.0, 1.0);
  const int segments = 8;
  const double dt = 0.2;
  const ControlPoints q = initial_guess(start, target, segments, dt);
  const Trajectory t = planners::to_trajectory(q, planners::SplineBasis(segments), 0.0, dt);
  EXPECT_TRUE(t.position(0.0).isApprox(start.position));
  EXPECT_TRUE(t.derivative(0.0, 1).isApprox(start.velocity));
  EXPECT_TRUE(t.derivative(0.0, 2).isApprox(start.acceleration));
  EXPECT_TRUE(t.position(t.end_time()).isApprox(target));
  EXPECT_LT(t.derivative(t.end_time(), 1).norm(), 1e-12);
  // The Greville polygon follows the quintic closely in between (an O(dt^2) approximation).
  const Eigen::Matrix<double, 3, 6> quintic = quintic_to_rest(start, target, segments * dt);
  for (double tau = 0.0; tau <= segments * dt; tau += 0.05)
    EXPECT_LT((t.position(tau) - evaluate(quintic, tau, 0)).norm(), 0.05) << "at " << tau;
}

}  // namespace
}  // namespace foresight::ego
