#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "optimization/joint_problem.hpp"
#include "optimization/optimization_test_support.hpp"
#include "optimization/optimizer.hpp"

namespace foresight::mader {
namespace {

using testing::check_contract;
using testing::crossing_scenario;
using testing::kGoalTolerance;
using testing::own_vertices;
using testing::Scenario;
using testing::scenario_for;
using testing::ScenarioOptions;

/// MADER's settings with an evaluation budget, so that a run is the same on every machine.
NloptJointOptions bounded(const char* local_algorithm = "LD_MMA") {
  NloptJointOptions options;
  options.local_algorithm = local_algorithm;
  options.max_evaluations = 10000;
  return options;
}

OptimizerResult solve(const Scenario& scenario, const SplineSolution& guess,
                      const Deadline& deadline = Deadline::never(),
                      const NloptJointOptions& options = bounded()) {
  return make_nlopt_joint_optimizer(options)->optimize(scenario.problem, guess, deadline);
}

/// |analytic - numeric| <= tolerance * max(1, |numeric|) for each entry.
void expect_close(double analytic, double numeric, const std::string& where) {
  EXPECT_LE(std::abs(analytic - numeric), 1e-6 * std::max(1.0, std::abs(numeric)))
      << where << ": analytic " << analytic << ", central difference " << numeric;
}

// The cost is quadratic and every constraint at most bilinear, so central differences are exact
// up to rounding: any mismatch beyond 1e-6 relative is a wrong gradient.
TEST(NloptJoint, AnalyticGradientsOfTheCostAndEveryConstraintMatchCentralDifferences) {
  const std::uint64_t seed = 42;
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (const auto& [num_pol, pieces] :
       {std::pair{3, 1}, std::pair{4, 1}, std::pair{5, 1}, std::pair{4, 3}}) {
    const Scenario scenario = scenario_for(num_pol, 3, seed, pieces);
    const SplineModel model(scenario.problem);
    const JointProblem joint(model);
    const int n = joint.num_variables();
    const int m = joint.num_constraints();
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<double> y(static_cast<std::size_t>(n));
      for (double& value : y) value = 2.0 * normal(random);
      std::vector<double> gradient(static_cast<std::size_t>(n));
      joint.cost(y.data(), gradient.data());
      std::vector<double> jacobian(static_cast<std::size_t>(m) * static_cast<std::size_t>(n));
      std::vector<double> values(static_cast<std::size_t>(m));
      joint.constraints(y.data(), values.data(), jacobian.data());
      const double h = 1e-5;
      std::vector<double> plus_values(values.size()), minus_values(values.size());
      for (int i = 0; i < n; ++i) {
        std::vector<double> plus = y, minus = y;
        plus[static_cast<std::size_t>(i)] += h;
        minus[static_cast<std::size_t>(i)] -= h;
        const std::string where = "seed " + std::to_string(seed) + ", num_pol " +
                                  std::to_string(num_pol) + ", pieces " + std::to_string(pieces) +
                                  ", variable " + std::to_string(i);
        expect_close(
            gradient[static_cast<std::size_t>(i)],
            (joint.cost(plus.data(), nullptr) - joint.cost(minus.data(), nullptr)) / (2 * h),
            "cost, " + where);
        joint.constraints(plus.data(), plus_values.data(), nullptr);
        joint.constraints(minus.data(), minus_values.data(), nullptr);
        for (int r = 0; r < m; ++r) {
          const auto index = static_cast<std::size_t>(r);
          expect_close(jacobian[index * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)],
                       (plus_values[index] - minus_values[index]) / (2 * h),
                       "constraint " + std::to_string(r) + ", " + where);
        }
      }
    }
  }
}

TEST(NloptJoint, ConstraintValuesAreTheModelsViolations) {
  const Scenario scenario = scenario_for(4, 4, 3);
  const SplineModel model(scenario.problem);
  const JointProblem joint(model);
  const Eigen::VectorXd x = model.free_variables(scenario.guess.control_points);
  const std::vector<double> y = joint.pack(x, scenario.guess.planes);
  std::vector<double> values(static_cast<std::size_t>(joint.num_constraints()));
  joint.constraints(y.data(), values.data(), nullptr);
  const double worst = std::max(0.0, *std::max_element(values.begin(), values.end()));
  const Violation violation = model.violation(x, scenario.guess.planes);
  EXPECT_NEAR(worst, std::max({violation.planes, violation.kinematics}), 1e-12);
  EXPECT_LE(violation.planes, 0.0);
  const PlaneSet planes = joint.planes(y.data());
  EXPECT_TRUE(planes[3][2].normal.isApprox(scenario.guess.planes[3][2].normal));
  EXPECT_EQ(planes[3][2].offset, scenario.guess.planes[3][2].offset);
}

TEST(NloptJoint, UnknownLocalAlgorithmsAreRejectedWithTheChoices) {
  NloptJointOptions options;
  options.local_algorithm = "LD_MAM";
  try {
    make_nlopt_joint_optimizer(options);
    FAIL() << "accepted LD_MAM";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("LD_MAM"), std::string::npos) << message;
    for (const char* name : {"LD_MMA", "LD_CCSAQ", "LD_SLSQP", "LD_LBFGS"}) {
      EXPECT_NE(message.find(name), std::string::npos) << message;
    }
  }
  options.local_algorithm = "LD_MMA";
  options.constraint_tolerance = 0.0;
  EXPECT_THROW(make_nlopt_joint_optimizer(options), std::invalid_argument);
}

TEST(NloptJoint, FreeSpaceReachesTheGoalNearTheClosedFormMinimum) {
  for (int num_pol = 3; num_pol <= 5; ++num_pol) {
    ScenarioOptions options;
    options.num_pol = num_pol;
    options.obstacles = 0;
    const Scenario scenario = crossing_scenario(options, 1);
    const OptimizerResult result = solve(scenario, scenario.guess);
    ASSERT_TRUE(result.solved) << result.message;
    const SplineModel model(scenario.problem);
    const Eigen::VectorXd x = model.cost_hessian().ldlt().solve(-model.cost_linear());
    EXPECT_NEAR(result.cost, model.cost(x), 1e-4 * model.cost(x)) << "num_pol " << num_pol;
    const planners::ControlPoints& q = result.solution.control_points;
    EXPECT_LT((q.col(q.cols() - 1) - scenario.problem.goal).norm(), kGoalTolerance)
        << "num_pol " << num_pol;
    EXPECT_LE(check_contract(scenario.problem, result.solution).violation, 1e-6);
  }
}

Scenario collision_free_only(int obstacles, std::uint64_t seed) {
  ScenarioOptions options;
  options.obstacles = obstacles;
  options.feasible_guess = false;
  return crossing_scenario(options, seed);
}

// NLopt's bounds: from the guess moved into them, every solution keeps the free points inside
// (checked by the contract); in free space the end is pressed against the face x = 3.
TEST(NloptJoint, PositionBoundsHoldEverySolutionInside) {
  const double face = testing::bounds_short_of_the_goal().max().x();
  for (const int obstacles : {0, 3}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Scenario scenario = scenario_for(4, obstacles, seed);
      scenario.problem.position_bounds = testing::bounds_short_of_the_goal();
      const std::string where =
          "obstacles " + std::to_string(obstacles) + ", seed " + std::to_string(scenario.seed);
      const OptimizerResult result = solve(scenario, scenario.guess);
      ASSERT_TRUE(result.solved || obstacles > 0) << where << ": " << result.message;
      if (!result.solved) continue;
      const auto contract = testing::check_contract(scenario.problem, result.solution);
      EXPECT_LE(contract.violation, 1e-6) << where << ": " << contract.worst;
      if (obstacles == 0) {
        EXPECT_NEAR(result.solution.control_points.rightCols<1>().x(), face, 1e-4) << where;
      }
    }
  }
}

bool feasible(const Scenario& scenario, const SplineSolution& solution) {
  return check_contract(scenario.problem, solution).violation <= 1e-6;
}

void expect_feasible_and_separated(const Scenario& scenario, const OptimizerResult& result,
                                   const std::string& where) {
  const auto contract = check_contract(scenario.problem, result.solution);
  EXPECT_LE(contract.violation, 1e-6) << where << ": " << contract.worst;
  Separator separator;
  for (std::size_t o = 0; o < scenario.problem.obstacles.size(); ++o) {
    for (int j = 0; j < scenario.problem.basis->num_pieces(); ++j) {
      EXPECT_GT(
          separator.distance(scenario.problem.obstacles[o][static_cast<std::size_t>(j)],
                             own_vertices(scenario.problem, result.solution.control_points, j)),
          0.0)
          << where << ", obstacle " << o << ", interval " << j;
    }
  }
}

// With MADER's LD_MMA: from a feasible guess it always returns a solution, at worst the guess.
// From an infeasible guess it may find none within its budget (AUGLAG's iterates only become
// feasible as it converges, and with LD_MMA the first subproblem alone exhausts the budget here),
// but whatever it returns is feasible.
TEST(NloptJoint, SolutionsWithObstaclesAreFeasibleAndSeparated) {
  int feasible_guesses = 0;
  for (const int obstacles : {1, 3, 5}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const Scenario scenario = collision_free_only(obstacles, seed);
      const std::string where =
          "obstacles " + std::to_string(obstacles) + ", seed " + std::to_string(scenario.seed);
      const OptimizerResult result = solve(scenario, scenario.guess);
      const bool feasible_guess = feasible(scenario, scenario.guess);
      feasible_guesses += feasible_guess ? 1 : 0;
      if (!feasible_guess && !result.solved) {
        EXPECT_NE(result.message.find("no feasible"), std::string::npos) << result.message;
        continue;
      }
      ASSERT_TRUE(result.solved) << where << ": " << result.message;
      expect_feasible_and_separated(scenario, result, where);
      const SplineModel model(scenario.problem);
      if (feasible_guess) {
        EXPECT_LE(result.cost, model.cost(model.free_variables(scenario.guess.control_points)))
            << where;
      }
    }
  }
  EXPECT_GE(feasible_guesses, 3);
}

// With LD_SLSQP inside AUGLAG, guesses that violate the acceleration limits lead to feasible,
// separated solutions: the constraints and their gradients do drive it to feasibility.
TEST(NloptJoint, ReachesFeasibilityFromInfeasibleGuessesWithSlsqp) {
  int infeasible_guesses = 0;
  for (const int obstacles : {1, 3, 5}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const Scenario scenario = collision_free_only(obstacles, seed);
      if (feasible(scenario, scenario.guess)) continue;
      ++infeasible_guesses;
      const std::string where =
          "obstacles " + std::to_string(obstacles) + ", seed " + std::to_string(scenario.seed);
      const OptimizerResult result =
          solve(scenario, scenario.guess, Deadline::never(), bounded("LD_SLSQP"));
      ASSERT_TRUE(result.solved) << where << ": " << result.message;
      expect_feasible_and_separated(scenario, result, where);
    }
  }
  EXPECT_GE(infeasible_guesses, 3);
}

// Started from the fixed_planes optimum (feasible), the joint problem can only improve on it: the
// planes are free, so its feasible set contains that point.
TEST(NloptJoint, NeverReturnsWorseThanAFeasibleStart) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scenario scenario = scenario_for(4, 5, seed);
    const OptimizerResult fixed = make_fixed_planes_optimizer()->optimize(
        scenario.problem, scenario.guess, Deadline::never());
    ASSERT_TRUE(fixed.solved) << fixed.message;
    const OptimizerResult joint = solve(scenario, fixed.solution);
    ASSERT_TRUE(joint.solved) << joint.message;
    EXPECT_LE(joint.cost, fixed.cost * (1.0 + 1e-12)) << "seed " << scenario.seed;
    EXPECT_LE(check_contract(scenario.problem, joint.solution).violation, 1e-6);
  }
}

TEST(NloptJoint, AnExpiredDeadlineReturnsTheFeasibleStartOrNothing) {
  const Scenario scenario = scenario_for(4, 5, 2);
  const OptimizerResult fixed =
      make_fixed_planes_optimizer()->optimize(scenario.problem, scenario.guess, Deadline::never());
  ASSERT_TRUE(fixed.solved);
  const OptimizerResult from_feasible = solve(scenario, fixed.solution, Deadline::in_seconds(0.0));
  ASSERT_TRUE(from_feasible.solved) << from_feasible.message;
  EXPECT_NEAR(from_feasible.cost, fixed.cost, 1e-9 * fixed.cost);
  EXPECT_NE(from_feasible.message.find("deadline"), std::string::npos) << from_feasible.message;

  SplineSolution infeasible = scenario.guess;
  infeasible.control_points.col(3) += Vec3(0.0, 0.0, 50.0);  // far outside the sphere
  const OptimizerResult from_infeasible = solve(scenario, infeasible, Deadline::in_seconds(0.0));
  EXPECT_FALSE(from_infeasible.solved);
  EXPECT_NE(from_infeasible.message.find("no feasible"), std::string::npos)
      << from_infeasible.message;
}

TEST(NloptJoint, AShortDeadlineStopsItWithAFeasibleResultOrNone) {
  for (const double seconds : {1e-5, 1e-4, 1e-3}) {
    const Scenario scenario = scenario_for(4, 10, 4);
    const OptimizerResult result = solve(scenario, scenario.guess, Deadline::in_seconds(seconds));
    if (result.solved) {
      EXPECT_LE(check_contract(scenario.problem, result.solution).violation, 1e-6)
          << seconds << " s: " << result.message;
    } else {
      EXPECT_FALSE(result.message.empty());
    }
  }
}

// Without the guess's planes the start takes the Separator's; had it taken planes that do not
// separate, the start would be infeasible and the run would rarely end feasible.
TEST(NloptJoint, StartsFromSeparatorPlanesWhenTheGuessHasNone) {
  std::uint64_t seed = 5;
  Scenario scenario = scenario_for(4, 3, seed);
  while (!feasible(scenario, scenario.guess)) scenario = scenario_for(4, 3, ++seed);
  SplineSolution guess = scenario.guess;
  guess.planes.clear();
  guess.collision_free = false;
  const OptimizerResult result = solve(scenario, guess);
  ASSERT_TRUE(result.solved) << result.message;
  EXPECT_LE(check_contract(scenario.problem, result.solution).violation, 1e-6);
}

TEST(NloptJoint, AGuessThroughAnObstacleStartsFromCentroidPlanesWithoutFailing) {
  Scenario scenario = scenario_for(4, 3, 7);
  SplineSolution guess = scenario.guess;
  guess.planes.clear();
  guess.collision_free = false;
  // Move the last free point into the first obstacle's last hull: no plane separates them.
  const Eigen::Matrix3Xd& hull = scenario.problem.obstacles[0][3];
  guess.control_points.rightCols<3>().colwise() = Vec3(hull.rowwise().mean());
  Separator separator;
  ASSERT_FALSE(separator.separate(hull, own_vertices(scenario.problem, guess.control_points, 3)));
  const OptimizerResult result = solve(scenario, guess);
  if (result.solved) {
    EXPECT_TRUE(feasible(scenario, result.solution)) << result.message;
  } else {
    EXPECT_NE(result.message.find("no feasible"), std::string::npos) << result.message;
  }
}

TEST(NloptJoint, OtherLocalAlgorithmsRunWithoutFailing) {
  const Scenario scenario = scenario_for(4, 2, 6);
  for (const char* name : {"LD_CCSAQ", "LD_SLSQP", "LD_LBFGS", "LN_COBYLA"}) {
    const OptimizerResult result =
        solve(scenario, scenario.guess, Deadline::never(), bounded(name));
    if (result.solved) {
      EXPECT_LE(check_contract(scenario.problem, result.solution).violation, 1e-6) << name;
    } else {
      EXPECT_FALSE(result.message.empty()) << name;
    }
  }
}

}  // namespace
}  // namespace foresight::mader
