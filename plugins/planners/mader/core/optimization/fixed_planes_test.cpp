#include "optimization/fixed_planes.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <vector>

#include "optimization/optimization_test_support.hpp"
#include "optimization/optimizer.hpp"

namespace foresight::mader {
namespace {

using testing::bounds_short_of_the_goal;
using testing::check_contract;
using testing::crossing_scenario;
using testing::kGoalTolerance;
using testing::own_vertices;
using testing::Scenario;
using testing::scenario_for;
using testing::ScenarioOptions;

constexpr double kFeasible = 1e-6;

/// Lawson-Hanson non-negative least squares: argmin |A l - b| subject to l >= 0.
Eigen::VectorXd non_negative_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  const Eigen::Index k = A.cols();
  Eigen::VectorXd l = Eigen::VectorXd::Zero(k);
  std::vector<bool> passive(static_cast<std::size_t>(k), false);
  const double tolerance = 1e-12 * std::max(1.0, (A.transpose() * b).lpNorm<Eigen::Infinity>());
  auto solve_passive = [&] {
    std::vector<Eigen::Index> columns;
    for (Eigen::Index i = 0; i < k; ++i) {
      if (passive[static_cast<std::size_t>(i)]) columns.push_back(i);
    }
    Eigen::MatrixXd sub(A.rows(), static_cast<Eigen::Index>(columns.size()));
    for (std::size_t c = 0; c < columns.size(); ++c) {
      sub.col(static_cast<Eigen::Index>(c)) = A.col(columns[c]);
    }
    const Eigen::VectorXd s_sub = sub.completeOrthogonalDecomposition().solve(b);
    Eigen::VectorXd s = Eigen::VectorXd::Zero(k);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      s[columns[c]] = s_sub[static_cast<Eigen::Index>(c)];
    }
    return s;
  };
  for (int outer = 0; outer < 3 * k + 10; ++outer) {
    const Eigen::VectorXd w = A.transpose() * (b - A * l);
    Eigen::Index best = -1;
    for (Eigen::Index i = 0; i < k; ++i) {
      if (!passive[static_cast<std::size_t>(i)] && w[i] > tolerance &&
          (best < 0 || w[i] > w[best])) {
        best = i;
      }
    }
    if (best < 0) break;
    passive[static_cast<std::size_t>(best)] = true;
    for (int inner = 0; inner < 3 * k + 10; ++inner) {
      const Eigen::VectorXd s = solve_passive();
      double step = 1.0;
      for (Eigen::Index i = 0; i < k; ++i) {
        if (passive[static_cast<std::size_t>(i)] && s[i] <= 0.0) {
          step = std::min(step, l[i] / (l[i] - s[i]));
        }
      }
      if (step >= 1.0) {
        l = s;
        break;
      }
      l += step * (s - l);
      for (Eigen::Index i = 0; i < k; ++i) {
        if (passive[static_cast<std::size_t>(i)] && l[i] <= 1e-15) {
          passive[static_cast<std::size_t>(i)] = false;
          l[i] = 0.0;
        }
      }
    }
  }
  return l;
}

struct Kkt {
  double stationarity = 0.0;     ///< |grad f + sum l_i grad c_i| / max(1, |grad f|)
  double complementarity = 0.0;  ///< max l_i |c_i|
  double primal = 0.0;           ///< max c_i
  int active = 0;
};

/// KKT residuals of x for the convex problem, multipliers fitted by NNLS on the constraints
/// within `active_band` of their bound.
Kkt kkt_at(const ConvexQcqp& problem, const Eigen::VectorXd& x, double active_band) {
  std::vector<Eigen::VectorXd> gradients;
  std::vector<double> values;
  const Eigen::VectorXd rows = problem.rows.G * x - problem.rows.h;
  Kkt kkt;
  for (Eigen::Index r = 0; r < rows.size(); ++r) {
    kkt.primal = std::max(kkt.primal, rows[r]);
    if (rows[r] < -active_band) continue;
    gradients.push_back(problem.rows.G.row(r).transpose());
    values.push_back(rows[r]);
  }
  for (const QuadraticConstraint& constraint : problem.quadratic) {
    const double value = constraint.value(x);
    kkt.primal = std::max(kkt.primal, value);
    if (value < -active_band) continue;
    gradients.push_back(constraint.gradient(x));
    values.push_back(value);
  }
  const Eigen::VectorXd objective_gradient = problem.H * x + problem.g;
  kkt.active = static_cast<int>(gradients.size());
  Eigen::VectorXd residual = objective_gradient;
  if (!gradients.empty()) {
    Eigen::MatrixXd A(x.size(), static_cast<Eigen::Index>(gradients.size()));
    for (std::size_t i = 0; i < gradients.size(); ++i) {
      A.col(static_cast<Eigen::Index>(i)) = gradients[i];
    }
    const Eigen::VectorXd multipliers = non_negative_least_squares(A, -objective_gradient);
    residual += A * multipliers;
    for (std::size_t i = 0; i < values.size(); ++i) {
      kkt.complementarity = std::max(
          kkt.complementarity, multipliers[static_cast<Eigen::Index>(i)] * std::abs(values[i]));
    }
  }
  kkt.stationarity = residual.norm() / std::max(1.0, objective_gradient.norm());
  return kkt;
}

OptimizerResult solve(const Scenario& scenario, const Deadline& deadline = Deadline::never()) {
  return make_fixed_planes_optimizer()->optimize(scenario.problem, scenario.guess, deadline);
}

TEST(FixedPlanes, FreeSpaceReachesTheGoalAtTheClosedFormMinimum) {
  for (int num_pol = 3; num_pol <= 6; ++num_pol) {
    ScenarioOptions options;
    options.num_pol = num_pol;
    options.obstacles = 0;
    const Scenario scenario = crossing_scenario(options, 1);
    const OptimizerResult result = solve(scenario);
    ASSERT_TRUE(result.solved) << result.message;
    // No constraint is active: the minimum of 0.5 x'Hx + g'x + c is at H x = -g.
    const SplineModel model(scenario.problem);
    const Eigen::VectorXd x = model.cost_hessian().ldlt().solve(-model.cost_linear());
    EXPECT_NEAR(result.cost, model.cost(x), 1e-8 * model.cost(x)) << "num_pol " << num_pol;
    const planners::ControlPoints& q = result.solution.control_points;
    EXPECT_LT((q.col(q.cols() - 1) - scenario.problem.goal).norm(), kGoalTolerance)
        << "num_pol " << num_pol;
    EXPECT_LE(check_contract(scenario.problem, result.solution).violation, kFeasible);
  }
}

// Every constraint of the contract holds at the solution (checked from the control points, not
// through the model), the KKT conditions of the convex problem hold with NNLS multipliers, and
// NLopt's SLSQP, started from the guess, finds nothing cheaper. Seeds 4-6 cut each segment into
// three collision intervals.
TEST(FixedPlanes, SolutionsAreFeasibleKktPointsThatSlsqpCannotImprove) {
  Eigen::Index active_planes = 0;
  for (const int obstacles : {1, 3, 5, 10}) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const int pieces = seed <= 3 ? 1 : 3;
      const Scenario scenario =
          scenario_for(4 + static_cast<int>(seed % 2), obstacles, seed, pieces);
      const std::string where = "obstacles " + std::to_string(obstacles) + ", seed " +
                                std::to_string(scenario.seed) + ", pieces " +
                                std::to_string(pieces);
      const OptimizerResult result = solve(scenario);
      ASSERT_TRUE(result.solved) << where << ": " << result.message;
      const auto contract = check_contract(scenario.problem, result.solution);
      EXPECT_LE(contract.violation, kFeasible) << where << ": " << contract.worst;

      const SplineModel model(scenario.problem);
      std::string reason;
      const auto fixed = fix_planes(model, scenario.guess, reason);
      ASSERT_TRUE(fixed) << reason;
      const Eigen::VectorXd x = model.free_variables(result.solution.control_points);
      const Kkt kkt = kkt_at(fixed->qcqp, x, 1e-6);
      EXPECT_LE(kkt.primal, 1e-8) << where;
      EXPECT_LT(kkt.stationarity, 1e-6) << where << ", active " << kkt.active;
      EXPECT_LT(kkt.complementarity, 1e-6) << where;
      const Eigen::VectorXd rows = fixed->qcqp.rows.G * x - fixed->qcqp.rows.h;
      active_planes +=
          (rows.tail(rows.size() - model.kinematic_rows().size()).array() > -1e-6).count();

      const QcqpSolution reference = solve_qcqp_slsqp(fixed->qcqp, fixed->start, Deadline::never());
      if (reference.primal_residual <= 1e-9) {
        EXPECT_GE(model.cost(reference.x), result.cost - 1e-7 * result.cost) << where;
      }
    }
  }
  EXPECT_GT(active_planes, 10) << "the obstacles hardly constrain the solutions";
}

// One free control point (num_pol = 3): a dense grid around the solution and a coarse one over
// the whole sphere hold no feasible point of the convex problem that is cheaper.
TEST(FixedPlanes, GridSearchFindsNothingCheaperWithOneFreePoint) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Scenario scenario = scenario_for(3, 2, seed);
    const OptimizerResult result = solve(scenario);
    ASSERT_TRUE(result.solved) << "seed " << scenario.seed << ": " << result.message;
    const SplineModel model(scenario.problem);
    std::string reason;
    const auto fixed = fix_planes(model, scenario.guess, reason);
    ASSERT_TRUE(fixed) << reason;
    const Eigen::VectorXd best = model.free_variables(result.solution.control_points);
    auto feasible = [&](const Eigen::VectorXd& x) {
      if ((fixed->qcqp.rows.G * x - fixed->qcqp.rows.h).maxCoeff() > 0.0) return false;
      for (const QuadraticConstraint& sphere : fixed->qcqp.quadratic) {
        if (sphere.value(x) > 0.0) return false;
      }
      return true;
    };
    int feasible_points = 0;
    auto search = [&](const Eigen::Vector3d& centre, double half_width, int steps) {
      for (int i = 0; i <= steps; ++i) {
        for (int j = 0; j <= steps; ++j) {
          for (int k = 0; k <= steps; ++k) {
            const Eigen::Vector3d x =
                centre +
                half_width * (2.0 * Eigen::Vector3d(i, j, k) / steps - Eigen::Vector3d::Ones());
            if (!feasible(x)) continue;
            ++feasible_points;
            EXPECT_GE(model.cost(x), result.cost - 1e-9 * result.cost)
                << "seed " << scenario.seed << " at " << x.transpose();
          }
        }
      }
    };
    search(best, 0.05, 40);
    search(scenario.problem.p0, scenario.problem.sphere_radius, 40);
    EXPECT_GT(feasible_points, 1000) << "seed " << scenario.seed;
  }
}

TEST(FixedPlanes, ReturnedPlanesSeparateTheSolutionFromEveryHull) {
  for (const int pieces : {1, 4}) {
    const Scenario scenario = scenario_for(4, 10, 3, pieces);
    const OptimizerResult result = solve(scenario);
    ASSERT_TRUE(result.solved) << result.message;
    Separator separator;
    for (std::size_t o = 0; o < scenario.problem.obstacles.size(); ++o) {
      for (int j = 0; j < scenario.problem.basis->num_pieces(); ++j) {
        const auto vertices = own_vertices(scenario.problem, result.solution.control_points, j);
        const Eigen::Matrix3Xd& hull = scenario.problem.obstacles[o][static_cast<std::size_t>(j)];
        const Plane& plane = result.solution.planes[o][static_cast<std::size_t>(j)];
        EXPECT_LE((plane.normal.transpose() * vertices).maxCoeff() + plane.offset, -1.0 + 1e-9);
        EXPECT_GE((plane.normal.transpose() * hull).minCoeff() + plane.offset, 1.0 - 1e-9);
        EXPECT_GT(separator.distance(hull, vertices), 0.0);
      }
    }
  }
}

TEST(FixedPlanes, TheSolutionIsNoWorseThanTheGuessAndMayApproachTheObstacles) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Scenario scenario = scenario_for(4, 5, seed);
    const OptimizerResult result = solve(scenario);
    ASSERT_TRUE(result.solved) << result.message;
    const SplineModel model(scenario.problem);
    EXPECT_LE(result.cost, model.cost(model.free_variables(scenario.guess.control_points)));
  }
}

// The guesses end at the goal, outside the bounds; the solution ends on the face x = 3 (where the
// unbounded one does not), feasible by the contract and a KKT point of the problem with the bound
// rows. With obstacles, the planes fixed by a guess that ends elsewhere can leave nothing feasible
// inside the bounds: the optimiser then fails (the planner's search gives guesses inside them).
TEST(FixedPlanes, PositionBoundsHoldTheEndOnTheirFaceAtAKktPoint) {
  const double face = bounds_short_of_the_goal().max().x();
  int solved_with_obstacles = 0;
  for (const int obstacles : {0, 3}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Scenario scenario = scenario_for(4, obstacles, seed);
      const std::string where =
          "obstacles " + std::to_string(obstacles) + ", seed " + std::to_string(scenario.seed);
      const OptimizerResult unbounded = solve(scenario);
      ASSERT_TRUE(unbounded.solved) << where << ": " << unbounded.message;
      ASSERT_GT(unbounded.solution.control_points.rightCols<1>().x(), face + 0.5) << where;

      scenario.problem.position_bounds = bounds_short_of_the_goal();
      const OptimizerResult result = solve(scenario);
      if (obstacles > 0 && !result.solved) {
        EXPECT_NE(result.message.find("not solved"), std::string::npos)
            << where << ": " << result.message;
        continue;
      }
      ASSERT_TRUE(result.solved) << where << ": " << result.message;
      solved_with_obstacles += obstacles > 0 ? 1 : 0;
      const auto contract = check_contract(scenario.problem, result.solution);
      EXPECT_LE(contract.violation, kFeasible) << where << ": " << contract.worst;
      EXPECT_NEAR(result.solution.control_points.rightCols<1>().x(), face, 1e-6) << where;

      const SplineModel model(scenario.problem);
      std::string reason;
      const auto fixed = fix_planes(model, scenario.guess, reason);
      ASSERT_TRUE(fixed) << reason;
      ASSERT_EQ(fixed->qcqp.rows.size(),
                model.kinematic_rows().size() + 2 * model.num_variables() + 4 * 4 * obstacles);
      const Kkt kkt =
          kkt_at(fixed->qcqp, model.free_variables(result.solution.control_points), 1e-6);
      EXPECT_LE(kkt.primal, 1e-8) << where;
      EXPECT_LT(kkt.stationarity, 1e-6) << where << ", active " << kkt.active;
      EXPECT_LT(kkt.complementarity, 1e-6) << where;
    }
  }
  EXPECT_GE(solved_with_obstacles, 1);
}

TEST(FixedPlanes, FailsWithoutACollisionFreeGuess) {
  Scenario scenario = scenario_for(4, 2, 1);
  scenario.guess.collision_free = false;
  OptimizerResult result = solve(scenario);
  EXPECT_FALSE(result.solved);
  EXPECT_NE(result.message.find("collision-free"), std::string::npos) << result.message;

  scenario.guess.collision_free = true;
  scenario.guess.planes.pop_back();
  result = solve(scenario);
  EXPECT_FALSE(result.solved);
  EXPECT_NE(result.message.find("plane"), std::string::npos) << result.message;
}

TEST(FixedPlanes, FailsWhenAGuessPlaneDoesNotSeparate) {
  Scenario scenario = scenario_for(4, 2, 1);
  Plane& plane = scenario.guess.planes[1][2];
  plane.normal = -plane.normal;
  plane.offset = -plane.offset;
  const OptimizerResult result = solve(scenario);
  EXPECT_FALSE(result.solved);
  EXPECT_NE(result.message.find("(obstacle 1, interval 2)"), std::string::npos) << result.message;
}

TEST(FixedPlanes, FailsWhenTheStartStateExceedsTheLimits) {
  Scenario scenario = scenario_for(4, 0, 1);
  scenario.problem.a0 = Vec3(0.0, 25.0, 0.0);
  const OptimizerResult result = solve(scenario);
  EXPECT_FALSE(result.solved);
  EXPECT_NE(result.message.find("start state"), std::string::npos) << result.message;
}

TEST(FixedPlanes, FailsCleanlyWhenTheLimitsLeaveNothingFeasible) {
  Scenario scenario = scenario_for(4, 2, 1);
  scenario.problem.limits.v_max = Vec3::Constant(0.05);  // the start speed alone breaks it
  const OptimizerResult result = solve(scenario);
  EXPECT_FALSE(result.solved);
  EXPECT_FALSE(result.message.empty());
}

TEST(FixedPlanes, AnExpiredDeadlineFailsWithoutACrash) {
  const Scenario scenario = scenario_for(4, 5, 2);
  const OptimizerResult result = solve(scenario, Deadline::in_seconds(0.0));
  EXPECT_FALSE(result.solved);
  EXPECT_NE(result.message.find("deadline"), std::string::npos) << result.message;
}

}  // namespace
}  // namespace foresight::mader
