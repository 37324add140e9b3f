#include "direct_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "foresight/testing/planner_conformance.hpp"

namespace foresight {
namespace {

Params resolved(const Planner& planner, const std::map<std::string, ParamValue>& given = {}) {
  std::vector<ParamIssue> issues;
  const std::optional<Params> params = resolve(planner.parameters(), given, &issues);
  if (!params) throw std::logic_error(issues.front().message);
  return *params;
}

std::unique_ptr<DirectPlanner> configured(const std::map<std::string, ParamValue>& given = {}) {
  auto planner = std::make_unique<DirectPlanner>();
  planner->configure(resolved(*planner, given), PluginContext{});
  return planner;
}

PlanningProblem hovering_at(const Vec3& position, const Vec3& goal, double now) {
  PlanningProblem problem;
  problem.now = now;
  problem.earliest_start = now + 0.1;
  problem.committed = Trajectory::hold(now, position);
  problem.state.time = now;
  problem.state.position = position;
  problem.goal = goal;
  return problem;
}

TEST(DirectPlanner, DefaultsAreThePapersLimits) {
  const auto planner = configured();
  EXPECT_DOUBLE_EQ(planner->limits().max_speed, 10.0);
  EXPECT_DOUBLE_EQ(planner->limits().max_acceleration, 20.0);
}

TEST(DirectPlanner, RejectsNonPositiveLimits) {
  DirectPlanner planner;
  std::vector<ParamIssue> issues;
  EXPECT_FALSE(resolve(planner.parameters(), {{"v_max", 0.0}}, &issues));
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].name, "v_max");
  EXPECT_FALSE(resolve(planner.parameters(), {{"a_max", -1.0}}, &issues));
}

TEST(DirectPlanner, FliesOneQuinticToTheGoalFromHover) {
  const auto planner = configured();
  const PlanningProblem problem = hovering_at(Vec3(0.0, 0.0, 1.0), Vec3(90.0, 0.0, 1.0), 2.0);
  const PlanResult result = planner->plan(problem, Deadline::never());
  ASSERT_EQ(result.status, PlanStatus::exact) << result.message;
  ASSERT_EQ(result.trajectory.pieces().size(), 1u);
  const TrajectoryPiece& piece = result.trajectory.pieces()[0];
  EXPECT_DOUBLE_EQ(piece.start_time, problem.earliest_start);
  EXPECT_NEAR(piece.duration, 1.875 * 90.0 / 10.0, 1e-5);
  EXPECT_EQ(piece.position.col(6), Vec3::Zero());
  EXPECT_EQ(piece.position.col(7), Vec3::Zero());
  const TrajectoryPoint end = result.trajectory.at(result.trajectory.end_time());
  EXPECT_LT((end.position - problem.goal).norm(), 1e-9);
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_GT(result.stats.iterations, 0);
}

// The committed trajectory is itself a flight in progress: the candidate leaves it at
// earliest_start with the same position, velocity and acceleration, so splicing it there leaves
// no jump in any of them.
TEST(DirectPlanner, CandidateIsC2ContinuousWithTheCommittedTrajectory) {
  const FlightStart launch{Vec3::Zero(), Vec3(1.0, 0.0, 0.0), Vec3::Zero()};
  const Trajectory committed({minimum_jerk_piece(0.0, launch, Vec3(10.0, 10.0, 2.0), 4.0)});
  PlanningProblem problem;
  problem.now = 1.3;
  problem.earliest_start = 1.45;
  problem.committed = committed;
  problem.goal = Vec3(-5.0, 20.0, 1.0);

  const auto planner = configured();
  const PlanResult result = planner->plan(problem, Deadline::never());
  ASSERT_EQ(result.status, PlanStatus::exact) << result.message;
  EXPECT_DOUBLE_EQ(result.trajectory.start_time(), problem.earliest_start);
  const TrajectoryPoint from = committed.at(problem.earliest_start);
  const TrajectoryPoint to = result.trajectory.at(problem.earliest_start);
  EXPECT_TRUE(to.position.isApprox(from.position, 1e-12));
  EXPECT_TRUE(to.velocity.isApprox(from.velocity, 1e-12));
  EXPECT_TRUE(to.acceleration.isApprox(from.acceleration, 1e-12));
  const Trajectory spliced = committed.spliced(problem.earliest_start, result.trajectory);
  for (int order = 0; order <= 2; ++order) EXPECT_LT(spliced.largest_jump(order), 1e-9) << order;
  const TrajectoryPoint end = result.trajectory.at(result.trajectory.end_time());
  EXPECT_LT((end.position - problem.goal).norm(), 1e-9);
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_LT(end.acceleration.norm(), 1e-9);
}

// Replanning every half second along the flight toward the same goal always succeeds: the tail
// of the committed flight is itself feasible (the search is given its remaining time as a hint).
// It may end sooner than the committed flight: once past the speed-limited middle, a replan may
// brake harder than the first plan did, up to a_max.
TEST(DirectPlanner, ReplanningTowardTheSameGoalAlwaysSucceeds) {
  const auto planner = configured();
  const Vec3 goal(30.0, -10.0, 2.0);
  PlanningProblem problem = hovering_at(Vec3(0.0, 0.0, 1.0), goal, 0.0);
  const PlanResult first = planner->plan(problem, Deadline::never());
  ASSERT_EQ(first.status, PlanStatus::exact) << first.message;
  Trajectory committed = first.trajectory;
  for (double now = 0.5; now < committed.end_time() - 0.2; now += 0.5) {
    problem.now = now;
    problem.earliest_start = now + 0.05;
    problem.committed = committed;
    const PlanResult replan = planner->plan(problem, Deadline::never());
    ASSERT_EQ(replan.status, PlanStatus::exact) << "at t = " << now << ": " << replan.message;
    EXPECT_LE(replan.trajectory.end_time(), committed.end_time() + 1e-9) << now;
    committed = committed.spliced(problem.earliest_start, replan.trajectory);
    for (int order = 0; order <= 2; ++order) EXPECT_LT(committed.largest_jump(order), 1e-9) << now;
    EXPECT_LT((committed.position(committed.end_time()) - goal).norm(), 1e-9) << now;
  }
}

TEST(DirectPlanner, AtTheGoalAtRestItHolds) {
  const auto planner = configured();
  const Vec3 goal(1.0, 2.0, 3.0);
  const PlanResult result = planner->plan(hovering_at(goal, goal, 0.0), Deadline::never());
  ASSERT_EQ(result.status, PlanStatus::exact);
  EXPECT_DOUBLE_EQ(result.trajectory.start_time(), 0.1);
  EXPECT_DOUBLE_EQ(result.trajectory.end_time(), 0.1);
  EXPECT_EQ(result.trajectory.position(5.0), goal);
}

TEST(DirectPlanner, NonFiniteInputIsInvalid) {
  const auto planner = configured();
  PlanningProblem problem = hovering_at(Vec3::Zero(), Vec3(1.0, 0.0, 0.0), 0.0);
  problem.goal.y() = std::numeric_limits<double>::quiet_NaN();
  PlanResult result = planner->plan(problem, Deadline::never());
  EXPECT_EQ(result.status, PlanStatus::invalid_input);
  EXPECT_NE(result.message.find("goal"), std::string::npos) << result.message;

  problem = hovering_at(Vec3::Zero(), Vec3(1.0, 0.0, 0.0), 0.0);
  problem.earliest_start = std::numeric_limits<double>::infinity();
  result = planner->plan(problem, Deadline::never());
  EXPECT_EQ(result.status, PlanStatus::invalid_input);
  EXPECT_NE(result.message.find("earliest_start"), std::string::npos) << result.message;

  problem = hovering_at(Vec3::Zero(), Vec3(1.0, 0.0, 0.0), 0.0);
  problem.committed = Trajectory();
  result = planner->plan(problem, Deadline::never());
  EXPECT_EQ(result.status, PlanStatus::invalid_input);
  EXPECT_NE(result.message.find("committed"), std::string::npos) << result.message;
}

TEST(DirectPlanner, StartAboveTheSpeedLimitIsInfeasible) {
  const FlightStart fast{Vec3::Zero(), Vec3(15.0, 0.0, 0.0), Vec3::Zero()};
  PlanningProblem problem;
  problem.earliest_start = 0.0;
  problem.committed = Trajectory({minimum_jerk_piece(0.0, fast, Vec3(40.0, 0.0, 0.0), 5.0)});
  problem.goal = Vec3(40.0, 0.0, 0.0);
  const auto planner = configured();
  const PlanResult result = planner->plan(problem, Deadline::never());
  EXPECT_EQ(result.status, PlanStatus::infeasible);
  EXPECT_NE(result.message.find("v_max"), std::string::npos) << result.message;
  EXPECT_FALSE(has_solution(result.status));
}

// The SDK's planner suite, with the limits direct promises: every candidate within v_max and a_max.
TEST(DirectPlanner, ConformsToThePlannerContract) {
  DirectPlanner planner;
  testing::PlannerConformanceOptions options;
  options.params = {{"v_max", 4.0}, {"a_max", 5.0}};
  options.limits.max_speed = 4.0;
  options.limits.max_acceleration = 5.0;
  options.another_instance = [] { return std::make_unique<DirectPlanner>(); };
  testing::expect_planner_conforms(planner, options);
}

}  // namespace
}  // namespace foresight
