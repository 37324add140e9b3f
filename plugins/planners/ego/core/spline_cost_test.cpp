// The gradient of every cost term against central differences, on a polygon where each term is
// active: velocities and accelerations above their limits, samples inside both branches of the
// clearance penalty of several bodies (Euclidean and along a push direction), the end away from
// the target.
#include "spline_cost.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "lbfgs_solver.hpp"

namespace foresight::ego {
namespace {

constexpr int kSegments = 6;

class SplineCostTest : public ::testing::Test {
 protected:
  SplineCostTest() : basis_(kSegments) {
    cost_.basis = &basis_;
    cost_.delta_t = 0.2;
    cost_.max_vel = 1.0;
    cost_.max_acc = 2.0;
    cost_.local_target = Vec3(4.0, 1.0, 1.0);
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.15);
    q_.resize(3, basis_.num_control_points());
    for (Eigen::Index i = 0; i < q_.cols(); ++i)
      q_.col(i) =
          Vec3(0.5 * static_cast<double>(i), 0.0, 1.0) + Vec3(noise(rng), noise(rng), noise(rng));
    cost_.samples = clearance_samples(basis_, 3, 0.0, cost_.delta_t);
    for (ClearanceSample& sample : cost_.samples) {
      sample.first_target = cost_.targets.size();
      const Vec3 near = q_.middleCols<4>(sample.segment) * sample.weights;
      // A box just beside the sample (cubic branch) and a sphere over it (quadratic branch).
      cost_.targets.push_back({near + Vec3(0.0, 0.45, 0.05), Vec3(0.1, 0.15, 0.2), 0.15, 0.5});
      cost_.targets.push_back({near + Vec3(0.05, -0.1, 0.0), Vec3::Zero(), 0.3, 0.5});
      // And a box measured along a push direction (a rebound pair).
      cost_.targets.push_back(
          {near + Vec3(0.1, 0.2, 0.0), Vec3(0.15, 0.15, 0.15), 0.15, 0.5, Vec3(0.6, -0.8, 0.0)});
      sample.end_target = cost_.targets.size();
    }
  }

  using Term = std::function<double(const ControlPoints&, ControlPoints*)>;

  void expect_gradient_matches_differences(const Term& term, double tolerance) const {
    ControlPoints analytic = ControlPoints::Zero(3, q_.cols());
    const double value = term(q_, &analytic);
    ASSERT_GT(value, 0.0) << "the term is not active at the test polygon";
    const double h = 1e-6;
    for (Eigen::Index i = 0; i < q_.size(); ++i) {
      ControlPoints plus = q_;
      ControlPoints minus = q_;
      plus(i) += h;
      minus(i) -= h;
      const double numeric = (term(plus, nullptr) - term(minus, nullptr)) / (2.0 * h);
      EXPECT_NEAR(analytic(i), numeric, tolerance * std::max(1.0, std::abs(numeric)))
          << "entry " << i;
    }
  }

  planners::SplineBasis basis_;
  SplineCost cost_;
  ControlPoints q_;
};

TEST_F(SplineCostTest, SmoothnessGradientMatchesDifferences) {
  expect_gradient_matches_differences(
      [&](const ControlPoints& q, ControlPoints* g) { return cost_.smoothness(q, g); }, 1e-6);
}

TEST_F(SplineCostTest, FeasibilityGradientMatchesDifferences) {
  expect_gradient_matches_differences(
      [&](const ControlPoints& q, ControlPoints* g) { return cost_.feasibility(q, g); }, 1e-5);
}

TEST_F(SplineCostTest, TerminalGradientMatchesDifferences) {
  expect_gradient_matches_differences(
      [&](const ControlPoints& q, ControlPoints* g) { return cost_.terminal(q, g); }, 1e-6);
}

TEST_F(SplineCostTest, ClearanceGradientMatchesDifferences) {
  expect_gradient_matches_differences(
      [&](const ControlPoints& q, ControlPoints* g) { return cost_.clearance(q, g); }, 1e-5);
}

TEST_F(SplineCostTest, WeightedGradientMatchesDifferences) {
  const CostWeights weights{1.0, 0.5, 0.1, 0.5};
  expect_gradient_matches_differences(
      [&](const ControlPoints& q, ControlPoints* g) { return cost_.weighted(weights, q, g); },
      1e-5);
}

TEST_F(SplineCostTest, StretchingTheDurationByTheLimitRatioBringsItToOne) {
  // Velocity scales as 1 / delta_t and acceleration as 1 / delta_t^2: both ratios of the stretched
  // spline are the old ones over the stretch, and the larger becomes exactly 1.
  const LimitRatios ratios = limit_ratios(cost_, q_);
  ASSERT_FALSE(ratios.within(0.0));
  SplineCost stretched = cost_;
  stretched.delta_t = cost_.delta_t * ratios.stretch();
  const LimitRatios after = limit_ratios(stretched, q_);
  EXPECT_NEAR(std::max(after.velocity, after.acceleration), 1.0, 1e-12);
  EXPECT_NEAR(after.velocity, ratios.velocity / ratios.stretch(), 1e-12);
  EXPECT_NEAR(after.acceleration, ratios.acceleration / (ratios.stretch() * ratios.stretch()),
              1e-12);
}

TEST(MinimiseFreePoints, ReturnsToTheZeroCostPolygonAndKeepsTheFixedPoints) {
  const planners::SplineBasis basis(5);
  SplineCost cost;
  cost.basis = &basis;
  cost.delta_t = 0.3;
  cost.local_target = Vec3(1.0, -2.0, 0.5);
  ControlPoints q(3, basis.num_control_points());
  q.colwise() = cost.local_target;
  ControlPoints start = q;
  start.middleCols(3, 3) += ControlPoints::Constant(3, 3, 0.4);  // perturb the free points
  start.col(6) = start.col(5);
  start.col(7) = start.col(5);
  const SolveSummary summary =
      minimise_free_points(cost, CostWeights{1.0, 0.5, 0.1, 0.5}, EndCondition::free, start,
                           SolverSettings{200, 16, 1e-8});
  ASSERT_TRUE(summary.usable);
  EXPECT_TRUE(start.isApprox(q, 1e-4)) << start;
  EXPECT_GT(summary.iterations, 0);
  EXPECT_EQ(start.col(6), start.col(5));
  EXPECT_EQ(start.col(7), start.col(5));
}

TEST(MinimiseFreePoints, AFixedEndStaysWhereItIs) {
  const planners::SplineBasis basis(5);
  SplineCost cost;
  cost.basis = &basis;
  cost.delta_t = 0.3;
  cost.local_target = Vec3(9.0, 9.0, 9.0);  // a pull the fixed end must not follow
  ControlPoints q = ControlPoints::Zero(3, basis.num_control_points());
  const Vec3 end(2.0, 0.0, 0.0);
  for (Eigen::Index i = 5; i < q.cols(); ++i) q.col(i) = end;
  q.col(3) = Vec3(0.5, 0.3, 0.0);
  q.col(4) = Vec3(1.5, -0.3, 0.0);
  const SolveSummary summary = minimise_free_points(
      cost, CostWeights{1.0, 0.5, 0.1, 0.5}, EndCondition::fixed, q, SolverSettings{200, 16, 1e-8});
  ASSERT_TRUE(summary.usable);
  for (Eigen::Index i = 5; i < q.cols(); ++i) EXPECT_EQ(q.col(i), end);
  // Jerk alone, from rest at 0 to rest at 2: the free points move from 0.3 m off the x axis onto
  // it, by symmetry of the cost in y and z (to the solver's tolerances).
  EXPECT_NEAR(q.col(3).y(), 0.0, 1e-3);
  EXPECT_NEAR(q.col(4).y(), 0.0, 1e-3);
}

}  // namespace
}  // namespace foresight::ego
