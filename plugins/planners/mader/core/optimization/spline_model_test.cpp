#include "optimization/spline_model.hpp"

#include <gtest/gtest.h>

#include <random>

#include "optimization/optimization_test_support.hpp"

namespace foresight::mader {
namespace {

using testing::check_contract;
using testing::own_vertices;
using testing::Scenario;
using testing::scenario_for;
using testing::ScenarioOptions;

/// x near the guess, by up to `spread` metres per coordinate.
Eigen::VectorXd random_x(const SplineModel& model, const Scenario& scenario, double spread,
                         std::mt19937_64& random) {
  std::uniform_real_distribution<double> offset(-spread, spread);
  Eigen::VectorXd x = model.free_variables(scenario.guess.control_points);
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += offset(random);
  return x;
}

PlaneSet random_planes(const SplineProblem& problem, std::mt19937_64& random) {
  std::normal_distribution<double> normal(0.0, 1.0);
  PlaneSet planes(problem.obstacles.size());
  for (auto& row : planes) {
    for (int j = 0; j < problem.basis->num_pieces(); ++j) {
      row.push_back(Plane{Vec3(normal(random), normal(random), normal(random)), normal(random)});
    }
  }
  return planes;
}

// The cost written out independently: the jerk of the exact piecewise polynomial (to_trajectory),
// times delta_t^3 as MADER leaves the factor out, plus the terminal term.
double trajectory_cost(const SplineProblem& problem, const planners::ControlPoints& points) {
  const double dt = problem.grid.delta_t;
  const Trajectory trajectory = planners::to_trajectory(points, *problem.basis, 0.0, dt);
  double cost = 0.0;
  for (int j = 0; j < problem.basis->num_pol(); ++j) {
    cost += (trajectory.derivative((j + 0.5) * dt, 3) * dt * dt * dt).squaredNorm();
  }
  return cost +
         problem.terminal_weight * (points.col(points.cols() - 1) - problem.goal).squaredNorm();
}

TEST(SplineModel, FreeVariablesRoundTripThroughTheControlPoints) {
  for (int num_pol = 3; num_pol <= 6; ++num_pol) {
    const Scenario scenario = scenario_for(num_pol, 1, 11);
    const SplineModel model(scenario.problem);
    EXPECT_EQ(model.num_variables(), 3 * (num_pol - 2));
    const planners::ControlPoints& points = scenario.guess.control_points;
    EXPECT_TRUE(model.control_points(model.free_variables(points)).isApprox(points, 1e-15))
        << "num_pol " << num_pol;
  }
}

TEST(SplineModel, CostIsTheJerkOfTheTrajectoryPlusTheTerminalTerm) {
  std::mt19937_64 random(3);
  for (int num_pol = 3; num_pol <= 6; ++num_pol) {
    const Scenario scenario = scenario_for(num_pol, 0, 5);
    const SplineModel model(scenario.problem);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd x = random_x(model, scenario, 2.0, random);
      const double expected = trajectory_cost(scenario.problem, model.control_points(x));
      EXPECT_NEAR(model.cost(x), expected, 1e-9 * expected) << "num_pol " << num_pol;
    }
  }
}

TEST(SplineModel, CostGradientMatchesCentralDifferences) {
  std::mt19937_64 random(4);
  const Scenario scenario = scenario_for(5, 0, 9);
  const SplineModel model(scenario.problem);
  const Eigen::VectorXd x = random_x(model, scenario, 1.0, random);
  const Eigen::VectorXd gradient = model.cost_gradient(x);
  const double h = 1e-4;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd plus = x, minus = x;
    plus[i] += h;
    minus[i] -= h;
    const double numeric = (model.cost(plus) - model.cost(minus)) / (2 * h);
    EXPECT_NEAR(gradient[i], numeric, 1e-7 * std::max(1.0, std::abs(numeric))) << "entry " << i;
  }
}

// Each kind of constraint alone is the binding one when the others are loose; the model's
// violation must then equal the contract's, evaluated from the control points directly.
TEST(SplineModel, ViolationMatchesTheContractForEveryKindOfConstraint) {
  std::mt19937_64 random(5);
  const double loose = 1e9;
  for (int kind = 0; kind < 5; ++kind) {
    Scenario scenario = scenario_for(4, 2, 21);
    SplineProblem& problem = scenario.problem;
    problem.limits.v_max = Vec3::Constant(kind == 0 ? 2.0 : loose);
    problem.limits.a_max = Vec3::Constant(kind == 1 ? 6.0 : loose);
    problem.limits.j_max = Vec3::Constant(kind == 2 ? 10.0 : loose);
    problem.sphere_radius = kind == 3 ? 2.5 : loose;
    if (kind != 4) problem.obstacles.clear();
    const SplineModel model(problem);
    int violated = 0;
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd x = random_x(model, scenario, 1.5, random);
      SplineSolution solution;
      solution.control_points = model.control_points(x);
      solution.planes = random_planes(problem, random);
      const double contract = check_contract(problem, solution).violation;
      violated += contract > 0.0 ? 1 : 0;
      const Violation violation = model.violation(x, solution.planes);
      EXPECT_NEAR(violation.max(), contract, 1e-9 * std::max(1.0, contract))
          << "kind " << kind << ", trial " << trial;
    }
    EXPECT_GE(violated, 5) << "kind " << kind << " is rarely violated: the test would not see it";
  }
}

TEST(SplineModel, TheStartAccelerationIsAFixedViolation) {
  Scenario scenario = scenario_for(4, 0, 1);
  scenario.problem.a0 = Vec3(0.0, 0.0, -12.0);
  const SplineModel model(scenario.problem);
  EXPECT_NEAR(model.fixed_violation(), 12.0 - 9.6, 1e-12);
  for (Eigen::Index r = 0; r < model.kinematic_rows().size(); ++r) {
    EXPECT_GT(model.kinematic_rows().G.row(r).lpNorm<Eigen::Infinity>(), 0.0) << "row " << r;
  }
}

// With one collision interval a segment and with three: the model's vertices are the intervals'.
TEST(SplineModel, SphereConstraintsAndGradients) {
  std::mt19937_64 random(6);
  for (const int pieces : {1, 3}) {
    const Scenario scenario = scenario_for(4, 0, 2, pieces);
    const SplineModel model(scenario.problem);
    const Eigen::VectorXd x = random_x(model, scenario, 2.0, random);
    const planners::ControlPoints points = model.control_points(x);
    const double radius = scenario.problem.sphere_radius;
    const double h = 1e-5;
    for (int j = 0; j < model.num_intervals(); ++j) {
      const Eigen::Matrix<double, 3, 4> vertices = own_vertices(scenario.problem, points, j);
      for (int k = 0; k < 4; ++k) {
        const QuadraticConstraint& sphere = model.sphere_constraints()[4 * j + k];
        const double distance = (vertices.col(k) - scenario.problem.p0).norm();
        EXPECT_NEAR(sphere.value(x), (distance * distance - radius * radius) / (2 * radius), 1e-12);
        const Eigen::VectorXd gradient = sphere.gradient(x);
        for (Eigen::Index i = 0; i < x.size(); ++i) {
          Eigen::VectorXd plus = x, minus = x;
          plus[i] += h;
          minus[i] -= h;
          EXPECT_NEAR(gradient[i], (sphere.value(plus) - sphere.value(minus)) / (2 * h), 1e-8);
        }
      }
    }
  }
}

TEST(SplineModel, PlaneRowsAreThePlaneValuesInMetres) {
  std::mt19937_64 random(7);
  for (const int pieces : {1, 3}) {
    const Scenario scenario = scenario_for(4, 3, 8, pieces);
    const SplineModel model(scenario.problem);
    const PlaneSet planes = random_planes(scenario.problem, random);
    const LinearRows rows = model.plane_rows(planes);
    const Eigen::VectorXd x = random_x(model, scenario, 1.0, random);
    const planners::ControlPoints points = model.control_points(x);
    const Eigen::VectorXd values = rows.G * x - rows.h;
    Eigen::Index r = 0;
    for (std::size_t o = 0; o < planes.size(); ++o) {
      for (int j = 0; j < model.num_intervals(); ++j) {
        const Plane& plane = planes[o][static_cast<std::size_t>(j)];
        const Eigen::Matrix<double, 3, 4> vertices = own_vertices(scenario.problem, points, j);
        for (int k = 0; k < 4; ++k, ++r) {
          EXPECT_NEAR(values[r] * plane.normal.norm(), plane.value(vertices.col(k)) + 1.0, 1e-9);
        }
      }
    }
  }
}

TEST(SplineModel, PlaneAlongADirectionIsTightOnBothSides) {
  const Scenario scenario = scenario_for(4, 3, 8);
  const SplineModel model(scenario.problem);
  const Eigen::VectorXd x = model.free_variables(scenario.guess.control_points);
  for (std::size_t o = 0; o < scenario.guess.planes.size(); ++o) {
    for (int j = 0; j < model.num_intervals(); ++j) {
      const Vec3 direction = scenario.guess.planes[o][static_cast<std::size_t>(j)].normal;
      const auto plane = model.plane_along(direction, static_cast<int>(o), j, x);
      ASSERT_TRUE(plane) << "pair " << o << ", " << j;
      const Eigen::Matrix3Xd& hull = scenario.problem.obstacles[o][static_cast<std::size_t>(j)];
      EXPECT_NEAR((plane->normal.transpose() * hull).minCoeff() + plane->offset, 1.0, 1e-9);
      const auto vertices = own_vertices(scenario.problem, scenario.guess.control_points, j);
      EXPECT_NEAR((plane->normal.transpose() * vertices).maxCoeff() + plane->offset, -1.0, 1e-9);
      EXPECT_FALSE(model.plane_along(-direction, static_cast<int>(o), j, x));
    }
  }
}

TEST(SplineModel, RejectsMalformedProblems) {
  const Scenario scenario = scenario_for(4, 1, 3);
  auto rejects = [](SplineProblem problem, const char* what) {
    try {
      const SplineModel model(problem);
      ADD_FAILURE() << "accepted a problem with " << what;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("SplineProblem"), std::string::npos) << what;
    }
  };
  SplineProblem problem = scenario.problem;
  problem.basis = nullptr;
  rejects(problem, "no basis");
  problem = scenario.problem;
  problem.grid.intervals = 5;
  rejects(problem, "a grid of the wrong size");
  problem = scenario.problem;
  problem.grid.delta_t = 0.0;
  rejects(problem, "delta_t 0");
  problem = scenario.problem;
  problem.obstacles[0].pop_back();
  rejects(problem, "an obstacle missing an interval");
  problem = scenario.problem;
  problem.obstacles[0][1].resize(3, 0);
  rejects(problem, "an empty hull");
  problem = scenario.problem;
  problem.limits.j_max.z() = 0.0;
  rejects(problem, "a zero jerk limit");

  const SplineModel model(scenario.problem);
  EXPECT_THROW(model.free_variables(planners::ControlPoints::Zero(3, 6)), std::invalid_argument);
  EXPECT_THROW(model.plane_rows(PlaneSet{}), std::invalid_argument);
}

}  // namespace
}  // namespace foresight::mader
