#include "ego_replanner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "clearance.hpp"
#include "surroundings.hpp"

namespace foresight::ego {
namespace {

constexpr double kRadius = 0.15;
constexpr double kHalfExtent = 0.15;

EgoOptions paper_options() {
  EgoOptions o;
  o.max_vel = 10.0;
  o.max_acc = 20.0;
  return o;
}

PlanningProblem hover_problem(const Vec3& start, const Vec3& goal) {
  PlanningProblem p;
  p.now = 0.0;
  p.earliest_start = 0.05;
  p.radius = kRadius;
  p.goal = goal;
  p.committed = Trajectory::hold(0.0, start);
  p.state.position = start;
  return p;
}

/// An obstacle moving at constant velocity, with an isotropic covariance sigma^2 I.
Forecast moving_obstacle(ObstacleId id, const Vec3& at_zero, const Vec3& velocity, double sigma) {
  Forecast f;
  f.obstacle = id;
  f.start_time = 0.0;
  f.step = 0.1;
  f.half_extent = Vec3::Constant(kHalfExtent);
  for (int k = 0; k <= 30; ++k) {
    f.means.push_back(at_zero + velocity * (0.1 * k));
    f.covariances.push_back(Mat3::Identity() * sigma * sigma);
  }
  return f;
}

/// The least clearance of the agent's sphere to the obstacle's box, both as given (no inflation).
double least_clearance(const Trajectory& t, const Forecast& f) {
  double least = std::numeric_limits<double>::infinity();
  for (double time = t.start_time(); time <= t.end_time(); time += 0.005)
    least = std::min(
        least,
        signed_box_distance(t.position(time), f.mean_at(time), f.half_extent, nullptr) - kRadius);
  return least;
}

double worst_axis_speed(const Trajectory& t) {
  double worst = 0.0;
  for (double time = t.start_time(); time <= t.end_time(); time += 0.005)
    worst = std::max(worst, t.derivative(time, 1).cwiseAbs().maxCoeff());
  return worst;
}

TEST(EgoReplanner, InFreeSpaceFliesFromTheCommittedStateToRestAtTheGoal) {
  EgoReplanner planner(paper_options());
  const PlanningProblem problem = hover_problem(Vec3(0, 0, 1), Vec3(5, 0, 1));
  const PlanResult result = planner.plan(problem, Deadline::never());
  ASSERT_EQ(result.status, PlanStatus::exact) << result.message;
  const Trajectory& t = result.trajectory;
  EXPECT_DOUBLE_EQ(t.start_time(), problem.earliest_start);
  EXPECT_TRUE(t.position(t.start_time()).isApprox(Vec3(0, 0, 1)));
  EXPECT_LT(t.derivative(t.start_time(), 1).norm(), 1e-9);
  EXPECT_LT((t.position(t.end_time()) - problem.goal).norm(), 1e-9);
  EXPECT_LT(t.derivative(t.end_time(), 1).norm(), 1e-9);
  EXPECT_LE(worst_axis_speed(t), 10.0 * 1.05);
}

TEST(EgoReplanner, BeyondTheHorizonEndsPulledTowardsTheLocalTarget) {
  EgoReplanner planner(paper_options());
  const PlanResult result =
      planner.plan(hover_problem(Vec3(0, 0, 1), Vec3(50, 0, 1)), Deadline::never());
  ASSERT_EQ(result.status, PlanStatus::exact) << result.message;
  // The free end trades the terminal pull against the jerk of getting there: on the way to the
  // target 7.5 m ahead, short of it, never beyond it.
  const Vec3 end = result.trajectory.position(result.trajectory.end_time());
  EXPECT_LT((end - Vec3(end.x(), 0, 1)).norm(), 1e-4);
  EXPECT_GT(end.x(), 0.75 * 7.5);
  EXPECT_LT(end.x(), 7.5);
}

TEST(EgoReplanner, GoesAroundAnObstacleOnTheStraightLine) {
  EgoReplanner planner(paper_options());
  PlanningProblem problem = hover_problem(Vec3(0, 0, 1), Vec3(6, 0, 1));
  problem.obstacles.push_back(moving_obstacle(1, Vec3(3, 0.05, 1), Vec3::Zero(), 0.0));
  const PlanResult result = planner.plan(problem, Deadline::never());
  ASSERT_EQ(result.status, PlanStatus::exact) << result.message;
  EXPECT_GT(least_clearance(result.trajectory, problem.obstacles[0]), 0.0);
}

TEST(EgoReplanner, DodgesAnObstacleCrossingItsWayOnItsForecast) {
  EgoReplanner planner(paper_options());
  PlanningProblem problem = hover_problem(Vec3(0, 0, 1), Vec3(7, 0, 1));
  // Crosses y = 0 at x = 3.5 about when the straight plan passes there.
  problem.obstacles.push_back(moving_obstacle(1, Vec3(3.5, -1.6, 1), Vec3(0, 3, 0), 0.0));
  const PlanResult result = planner.plan(problem, Deadline::never());
  ASSERT_EQ(result.status, PlanStatus::exact) << result.message;
  EXPECT_GT(least_clearance(result.trajectory, problem.obstacles[0]), 0.0);
}

TEST(EgoReplanner, KeepsFartherFromAnUncertainObstacle) {
  EgoReplanner planner(paper_options());
  PlanningProblem sure = hover_problem(Vec3(0, 0, 1), Vec3(6, 0, 1));
  sure.obstacles.push_back(moving_obstacle(1, Vec3(3, 0.05, 1), Vec3::Zero(), 0.0));
  PlanningProblem unsure = sure;
  unsure.obstacles[0] = moving_obstacle(1, Vec3(3, 0.05, 1), Vec3::Zero(), 0.3);
  const PlanResult a = planner.plan(sure, Deadline::never());
  const PlanResult b = planner.plan(unsure, Deadline::never());
  ASSERT_EQ(a.status, PlanStatus::exact) << a.message;
  ASSERT_EQ(b.status, PlanStatus::exact) << b.message;
  // The 0.3 m deviation grows the box by 0.3 m a side: the plan keeps at least that much more.
  EXPECT_GT(least_clearance(b.trajectory, sure.obstacles[0]), 0.3);
  EXPECT_GT(least_clearance(b.trajectory, sure.obstacles[0]),
            least_clearance(a.trajectory, sure.obstacles[0]));
}

TEST(EgoReplanner, StartingFastAwayFromTheGoalStretchesTimeToKeepTheLimits) {
  EgoOptions options = paper_options();
  EgoReplanner planner(options);
  PlanningProblem problem = hover_problem(Vec3(0, 0, 1), Vec3(3, 0, 1));
  TrajectoryPiece cruise;  // x = -6 t: flying away from the goal
  cruise.start_time = 0.0;
  cruise.duration = 1.0;
  cruise.position.col(0) = Vec3(0, 0, 1);
  cruise.position.col(1) = Vec3(-6, 0, 0);
  problem.committed = Trajectory({cruise});
  const PlanResult result = planner.plan(problem, Deadline::never());
  ASSERT_EQ(result.status, PlanStatus::exact) << result.message;
  EXPECT_LE(worst_axis_speed(result.trajectory),
            options.max_vel * (1.0 + options.feasibility_tolerance));
  EXPECT_TRUE(result.trajectory.derivative(problem.earliest_start, 1).isApprox(Vec3(-6, 0, 0)));
}

double lowest_sphere_point(const Trajectory& t) {
  double lowest = std::numeric_limits<double>::infinity();
  for (double time = t.start_time(); time <= t.end_time(); time += 0.005)
    lowest = std::min(lowest, t.position(time).z() - kRadius);
  return lowest;
}

/// An obstacle a little above the straight line: its nearest face is the bottom one, so EGO's
/// clearance gradient pushes the plan under it (the sphere's lowest point to about 0.6 m).
PlanningProblem under_an_obstacle() {
  PlanningProblem problem = hover_problem(Vec3(0, 0, 1), Vec3(6, 0, 1));
  problem.obstacles.push_back(moving_obstacle(1, Vec3(3, 0, 1.05), Vec3::Zero(), 0.0));
  return problem;
}

TEST(EgoReplanner, UnboundedTheDodgeGoesUnderTheObstacle) {
  EgoReplanner planner(paper_options());
  const PlanResult result = planner.plan(under_an_obstacle(), Deadline::never());
  ASSERT_TRUE(has_solution(result.status)) << result.message;
  EXPECT_LT(lowest_sphere_point(result.trajectory), 0.75);
}

TEST(EgoReplanner, TheWorldsFloorKeepsTheDodgeAboveIt) {
  EgoReplanner planner(paper_options());
  PlanningProblem problem = under_an_obstacle();
  problem.bounds.min.z() = 0.75;
  const PlanResult result = planner.plan(problem, Deadline::never());
  ASSERT_TRUE(has_solution(result.status)) << result.message;
  EXPECT_GT(lowest_sphere_point(result.trajectory), 0.75);
  EXPECT_GT(least_clearance(result.trajectory, problem.obstacles[0]), 0.0);
}

TEST(Surroundings, TheWorldsBoundsAreWallsThatACheckNames) {
  Surroundings surroundings(kRadius, UncertaintyInflation::axes);
  WorldBounds arena;
  arena.min.z() = 0.0;
  arena.max = Vec3(std::numeric_limits<double>::infinity(), 2.0, 3.0);
  surroundings.add_bounds(arena, 0.1);
  ASSERT_EQ(surroundings.size(), 3u);  // z min, y max, z max
  EXPECT_EQ(surroundings.describe(0), "the world's bound y max");
  EXPECT_EQ(surroundings.describe(1), "the world's bound z min");
  EXPECT_EQ(surroundings.describe(2), "the world's bound z max");
  // Each wall's face is where the bound is.
  std::vector<ClearanceTarget> walls;
  surroundings.append_at(0.0, walls);
  EXPECT_NEAR(euclidean_clearance(Vec3(0, 0, 1), walls[1], nullptr), 1.0 - kRadius, 1e-9);
  EXPECT_NEAR(euclidean_clearance(Vec3(0, 1.5, 1), walls[0], nullptr), 0.5 - kRadius, 1e-9);
  // A flight down through the floor is found, and the floor named.
  TrajectoryPiece descent;  // z = 1 - t over 2 s
  descent.duration = 2.0;
  descent.position.col(0) = Vec3(0, 0, 1);
  descent.position.col(1) = Vec3(0, 0, -1);
  const Trajectory down({descent});
  const std::optional<std::string> hit = first_collision(down, surroundings, 0.01);
  ASSERT_TRUE(hit.has_value());
  EXPECT_THAT(*hit, ::testing::StartsWith("the world's bound z min at t = 0.85"));
  EXPECT_EQ(surroundings.static_bodies().size(), 3u);
  EXPECT_EQ(surroundings.static_boxes().size(), 3u);
}

TEST(EgoReplanner, AnObstacleOnTheStartIsInfeasibleAndSaysWhy) {
  EgoReplanner planner(paper_options());
  PlanningProblem problem = hover_problem(Vec3(0, 0, 1), Vec3(6, 0, 1));
  problem.obstacles.push_back(moving_obstacle(4, Vec3(0, 0, 1), Vec3::Zero(), 0.0));
  const PlanResult result = planner.plan(problem, Deadline::never());
  EXPECT_EQ(result.status, PlanStatus::infeasible);
  // Pushed out of the box from inside it, the plan breaks a limit or still touches the obstacle.
  EXPECT_TRUE(result.message.find("obstacle 4") != std::string::npos ||
              result.message.find("breaks a limit") != std::string::npos)
      << result.message;
}

TEST(EgoReplanner, AvoidsAStaticBox) {
  EgoReplanner planner(paper_options());
  PlanningProblem problem = hover_problem(Vec3(0, 0, 1), Vec3(6, 0, 1));
  problem.static_boxes.push_back({Vec3(3, 0.1, 1), Vec3(0.3, 0.3, 0.3)});
  const PlanResult result = planner.plan(problem, Deadline::never());
  ASSERT_EQ(result.status, PlanStatus::exact) << result.message;
  const Trajectory& t = result.trajectory;
  for (double time = t.start_time(); time <= t.end_time(); time += 0.005)
    ASSERT_GT(problem.static_boxes[0].distance_to(t.position(time)), kRadius) << "at t = " << time;
}

/// A wall across the straight way at x = 3: five 0.5 m boxes side by side over y in [-1.5, 1],
/// 4 m tall around the flight height, so the only way is round its +y end. Head-on, each box's
/// sideways direction points away from the line through its centre: the boxes either side of
/// the line push the path both ways at once.
PlanningProblem wall_problem(StaticRebound rebound, EgoOptions& options) {
  PlanningProblem problem = hover_problem(Vec3(0, 0, 1), Vec3(6, 0, 1));
  for (double y = -1.25; y < 1.0; y += 0.5)
    problem.static_boxes.push_back({Vec3(3, y, 1), Vec3(0.2, 0.25, 2.0)});
  options = paper_options();
  options.static_rebound = rebound;
  return problem;
}

double least_box_clearance(const Trajectory& t, const std::vector<AxisAlignedBox>& boxes) {
  double least = std::numeric_limits<double>::infinity();
  for (double time = t.start_time(); time <= t.end_time(); time += 0.005)
    for (const AxisAlignedBox& box : boxes)
      least = std::min(least, box.distance_to(t.position(time)) - kRadius);
  return least;
}

TEST(EgoReplanner, AstarReboundGoesRoundTheEndOfAWall) {
  EgoOptions options;
  const PlanningProblem problem = wall_problem(StaticRebound::astar, options);
  EgoReplanner replanner(options);
  const PlanResult result = replanner.plan(problem, Deadline::never());
  ASSERT_EQ(result.status, PlanStatus::exact) << result.message;
  EXPECT_GT(least_box_clearance(result.trajectory, problem.static_boxes), 0.0);
  EXPECT_NEAR((result.trajectory.position(result.trajectory.end_time()) - problem.goal).norm(), 0.0,
              1e-9);
}

TEST(EgoReplanner, SidewaysPushAloneDoesNotGetRoundTheWall) {
  EgoOptions options;
  const PlanningProblem problem = wall_problem(StaticRebound::sideways, options);
  EgoReplanner replanner(options);
  const PlanResult result = replanner.plan(problem, Deadline::never());
  EXPECT_EQ(result.status, PlanStatus::infeasible);
  EXPECT_NE(result.message.find("static box"), std::string::npos) << result.message;
}

/// Cruising at 8 m/s along +x from (0, 0, 1), towards a goal far ahead, with an obstacle crossing
/// the route at x = 8 along -y at 8 m/s just as the agent arrives there (t = 1 s).
PlanningProblem cruising_into_a_crossing() {
  PlanningProblem problem = hover_problem(Vec3(0, 0, 1), Vec3(90, 0, 1));
  TrajectoryPiece cruise;
  cruise.duration = 10.0;
  cruise.position.col(0) = Vec3(0, 0, 1);
  cruise.position.col(1) = Vec3(8, 0, 0);
  problem.committed = Trajectory({cruise});
  problem.state.velocity = Vec3(8, 0, 0);
  problem.obstacles.push_back(moving_obstacle(6, Vec3(8, 8, 1), Vec3(0, -8, 0), 0.0));
  return problem;
}

/// One L-BFGS iteration and no repairs, so that a replan fails; failed_replan evade.
EgoOptions starved_evading_options() {
  EgoOptions starved = paper_options();
  starved.max_iterations = 1;
  starved.max_collision_restarts = 0;
  starved.max_reallocations = 0;
  starved.evade = true;
  return starved;
}

// One L-BFGS iteration and no repairs leave no usable plan; braking from 8 m/s within 20 m/s^2
// stops the agent well short of the crossing.
TEST(EgoReplanner, EvadesWhenTheReplanFailsAndTheCommittedTrajectoryMeetsTheNewestForecast) {
  const EgoOptions starved = starved_evading_options();
  const PlanningProblem problem = cruising_into_a_crossing();

  EgoOptions keeping = starved;
  keeping.evade = false;
  const PlanResult kept = EgoReplanner(keeping).plan(problem, Deadline::never());
  ASSERT_EQ(kept.status, PlanStatus::infeasible)
      << "the replan must fail for this test to mean much";

  const PlanResult evaded = EgoReplanner(starved).plan(problem, Deadline::never());
  ASSERT_EQ(evaded.status, PlanStatus::approximate) << evaded.message;
  EXPECT_THAT(evaded.message, ::testing::HasSubstr(kept.message));
  EXPECT_THAT(evaded.message, ::testing::HasSubstr("meets obstacle 6 at t = "));
  const Trajectory& t = evaded.trajectory;
  EXPECT_NEAR(t.start_time(), problem.earliest_start, 1e-12);
  EXPECT_LT((t.at(t.start_time()).velocity - Vec3(8, 0, 0)).norm(), 1e-9);
  EXPECT_LT(t.at(t.end_time()).velocity.norm(), 1e-9) << "it ends at rest";
  EXPECT_LE(worst_axis_speed(t), 10.0 * (1.0 + 1e-9));
  const Forecast& crosser = problem.obstacles[0];
  for (double time = t.start_time(); time <= crosser.end_time(); time += 0.001)  // rests after
    ASSERT_GT(
        signed_box_distance(t.position(time), crosser.mean_at(time), crosser.half_extent, nullptr),
        kRadius)
        << "t = " << time;
}

// An obstacle that stops 1.5 m beside the agent's route with a 2 m sigma: its mean never comes
// near the committed cruise, its uncapped 1-sigma box does. Scored at evasion_uncertainty_cap
// (0.3 m) the cruise keeps clear, so a failed replan keeps it; with the cap above 2 m the evasion
// takes the whole uncertainty and gives the cruise up.
TEST(EgoReplanner, ScoresTheEvasionAgainstTheCappedUncertainty) {
  const EgoOptions starved = starved_evading_options();
  PlanningProblem problem = cruising_into_a_crossing();
  problem.obstacles = {moving_obstacle(6, Vec3(8, 9.5, 1), Vec3(0, -8, 0), 2.0)};
  problem.obstacles[0].means.resize(11);  // the forecast ends at y = 1.5, at t = 1 s
  problem.obstacles[0].covariances.resize(11);

  const PlanResult capped = EgoReplanner(starved).plan(problem, Deadline::never());
  EXPECT_EQ(capped.status, PlanStatus::infeasible) << capped.message;

  EgoOptions uncapped = starved;
  uncapped.evasion_uncertainty_cap = 100.0;
  const PlanResult evaded = EgoReplanner(uncapped).plan(problem, Deadline::never());
  EXPECT_EQ(evaded.status, PlanStatus::approximate) << evaded.message;
  EXPECT_THAT(evaded.message, ::testing::HasSubstr("meets obstacle 6 at t = "));
}

TEST(EgoReplanner, WithoutACommittedTrajectoryTheInputIsInvalid) {
  EgoReplanner planner(paper_options());
  PlanningProblem problem = hover_problem(Vec3(0, 0, 1), Vec3(6, 0, 1));
  problem.committed = Trajectory();
  EXPECT_EQ(planner.plan(problem, Deadline::never()).status, PlanStatus::invalid_input);
}

TEST(EgoReplanner, AtRestOnTheGoalHolds) {
  EgoReplanner planner(paper_options());
  const PlanResult result =
      planner.plan(hover_problem(Vec3(1, 2, 3), Vec3(1, 2, 3)), Deadline::never());
  ASSERT_EQ(result.status, PlanStatus::exact);
  EXPECT_TRUE(result.trajectory.position(10.0).isApprox(Vec3(1, 2, 3)));
}

TEST(EgoReplanner, ValidateRejectsACandidateCrossingATrajectoryThatArrived) {
  EgoReplanner planner(paper_options());
  const PlanningProblem problem = hover_problem(Vec3(0, 0, 1), Vec3(6, 0, 1));
  const PlanResult result = planner.plan(problem, Deadline::never());
  ASSERT_EQ(result.status, PlanStatus::exact) << result.message;
  SharedTrajectory parked;
  parked.agent = 2;
  parked.radius = 0.15;
  parked.trajectory =
      Trajectory::hold(0.0, result.trajectory.position(result.trajectory.end_time()));
  const Validation verdict = planner.validate(problem, result.trajectory, {parked});
  EXPECT_FALSE(verdict.accepted);
  EXPECT_NE(verdict.reason.find("agent 2"), std::string::npos) << verdict.reason;
  EXPECT_TRUE(planner.validate(problem, result.trajectory, {}).accepted);
}

}  // namespace
}  // namespace foresight::ego
