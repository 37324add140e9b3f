#include "replan/replanner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "foresight/geometry.hpp"

namespace foresight::mader {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

MaderOptions paper_options() {
  MaderOptions options;
  options.limits = {Vec3::Constant(10.0), Vec3::Constant(20.0), Vec3::Constant(30.0)};
  return options;
}

/// The double-integrator time ignores j_max: from hover, with MADER's factor_alloc of 1, a plan
/// reaches well short of a sub-goal 4 m away (the terminal cost trades the rest); 2.5 times that
/// time is enough to arrive within 5 cm.
MaderOptions arriving_options() {
  MaderOptions options = paper_options();
  options.factor_alloc = 2.5;
  options.factor_alloc_close = 2.5;
  return options;
}

PlanningProblem hovering_at(const Vec3& position, const Vec3& goal) {
  PlanningProblem p;
  p.now = 0.0;
  p.earliest_start = 0.05;
  p.radius = 0.15;
  p.goal = goal;
  p.committed = Trajectory::hold(0.0, position);
  p.state.position = position;
  return p;
}

Forecast standing_obstacle(ObstacleId id, const Vec3& position) {
  Forecast f;
  f.obstacle = id;
  f.start_time = 0.0;
  f.step = 0.1;
  f.half_extent = Vec3::Constant(0.15);
  f.means.assign(31, position);
  f.covariances.assign(31, Mat3::Zero());
  return f;
}

void expect_within_limits(const Trajectory& t, const KinematicLimits& limits) {
  for (double time = t.start_time(); time <= t.end_time(); time += 0.002) {
    const TrajectoryPoint p = t.at(time);
    EXPECT_LE((p.velocity.cwiseAbs() - limits.v_max).maxCoeff(), 1e-6) << "t = " << time;
    EXPECT_LE((p.acceleration.cwiseAbs() - limits.a_max).maxCoeff(), 1e-6) << "t = " << time;
    EXPECT_LE((p.jerk.cwiseAbs() - limits.j_max).maxCoeff(), 1e-6) << "t = " << time;
  }
}

TEST(Replanner, FreeSpaceHeadsForTheSubGoalOnThePlanningSphere) {
  Replanner replanner(arriving_options(), 1);
  const PlanningProblem problem = hovering_at(Vec3(0, 0, 1), Vec3(90, 0, 1));
  const PlanResult result = replanner.plan(problem, Deadline::in_seconds(1.0));
  ASSERT_TRUE(has_solution(result.status)) << result.message;
  EXPECT_EQ(result.status, PlanStatus::approximate) << "the goal is beyond the planning sphere";
  const Trajectory& t = result.trajectory;
  // factor_alpha = 1.5 expected latencies of 0.05 s ahead.
  EXPECT_NEAR(t.start_time(), 0.075, 1e-12);
  EXPECT_LE((t.position(t.end_time()) - Vec3(4, 0, 1)).norm(), 0.05);
  EXPECT_LT(t.at(t.end_time()).velocity.norm(), 1e-9);
  expect_within_limits(t, paper_options().limits);
}

TEST(Replanner, ReachableGoalIsExact) {
  Replanner replanner(arriving_options(), 1);
  const PlanResult result =
      replanner.plan(hovering_at(Vec3(0, 0, 1), Vec3(2, 1, 1)), Deadline::in_seconds(1.0));
  ASSERT_EQ(result.status, PlanStatus::exact) << result.message;
  EXPECT_LE((result.trajectory.position(result.trajectory.end_time()) - Vec3(2, 1, 1)).norm(),
            0.05);
}

TEST(Replanner, KeepsACommittedTrajectoryThatAlreadyEndsAtTheGoal) {
  Replanner replanner(paper_options(), 1);
  const PlanResult result =
      replanner.plan(hovering_at(Vec3(5, 0, 1), Vec3(5.05, 0, 1)), Deadline::in_seconds(1.0));
  ASSERT_EQ(result.status, PlanStatus::exact);
  EXPECT_NEAR(result.trajectory.start_time(), 0.075, 1e-12);
  EXPECT_EQ(result.trajectory.position(1.0), Vec3(5, 0, 1));
}

TEST(Replanner, AvoidsAnObstacleStandingOnTheRoute) {
  Replanner replanner(paper_options(), 1);
  PlanningProblem problem = hovering_at(Vec3(0, 0, 1), Vec3(90, 0, 1));
  problem.obstacles.push_back(standing_obstacle(7, Vec3(2.0, 0, 1)));
  const PlanResult result = replanner.plan(problem, Deadline::in_seconds(1.0));
  ASSERT_TRUE(has_solution(result.status)) << result.message;
  const AxisAlignedBox box{Vec3(2.0, 0, 1), Vec3::Constant(0.15)};
  for (double t = result.trajectory.start_time(); t <= result.trajectory.end_time(); t += 0.001)
    EXPECT_FALSE(sphere_intersects_box(result.trajectory.position(t), problem.radius, box))
        << "t = " << t;
}

TEST(Replanner, AvoidsAStaticBoxOnTheRouteAndChecksAgainstIt) {
  // A tree (a 0.5 m x 0.5 m x 4 m trunk standing on the floor) 2 m ahead, known as a static box.
  Replanner replanner(paper_options(), 1);
  PlanningProblem problem = hovering_at(Vec3(0, 0, 1), Vec3(90, 0, 1));
  const AxisAlignedBox tree{Vec3(2.0, 0.0, 2.0), Vec3(0.25, 0.25, 2.0)};
  problem.static_boxes.push_back(tree);
  const PlanResult result = replanner.plan(problem, Deadline::in_seconds(1.0));
  ASSERT_TRUE(has_solution(result.status)) << result.message;
  for (double t = result.trajectory.start_time(); t <= result.trajectory.end_time(); t += 0.001)
    EXPECT_FALSE(sphere_intersects_box(result.trajectory.position(t), problem.radius, tree))
        << "t = " << t;
  // A box the agent's start is wrapped in leaves no plan the final check would accept (with
  // MADER's rule for a failed replan: an evasion would fly the agent out of the box).
  problem.static_boxes = {{Vec3(0.5, 0.0, 1.0), Vec3(1.0, 1.0, 1.0)}};
  MaderOptions keeping = paper_options();
  keeping.evade = false;
  const PlanResult boxed = Replanner(keeping, 1).plan(problem, Deadline::in_seconds(1.0));
  EXPECT_FALSE(has_solution(boxed.status));
}

/// Cruising at 8 m/s along +x from (0, 0, 1).
PlanningProblem cruising_towards(const Vec3& goal) {
  PlanningProblem p = hovering_at(Vec3(0, 0, 1), goal);
  TrajectoryPiece cruise;
  cruise.duration = 10.0;
  cruise.position.col(0) = Vec3(0, 0, 1);
  cruise.position.col(1) = Vec3(8, 0, 0);
  p.committed = Trajectory({cruise});
  p.state.velocity = Vec3(8, 0, 0);
  return p;
}

/// A bar 0.4 x 1 x 6 m standing across the route at x = 3, sweeping along +y at 10 m/s: its centre
/// crosses the route at t = 0.05 s, and from t = 0.115 s on it is clear of a 0.15 m sphere on the
/// route. The agent, at x = 0.6 at the plan's start (t = 0.075), cannot swerve around 6 m of it;
/// cruising on, it reaches x = 2.65 at t = 0.33, after the bar has gone.
Forecast sweeping_bar() {
  Forecast bar;
  bar.obstacle = 9;
  bar.start_time = 0.0;
  bar.step = 0.05;
  bar.half_extent = Vec3(0.2, 0.5, 3.0);
  for (int k = 0; k <= 40; ++k) {
    bar.means.emplace_back(3.0, 10.0 * (k * bar.step - 0.05), 1.0);
    bar.covariances.push_back(Mat3::Zero());
  }
  return bar;
}

// The plan's segments last about 0.8 s (R_a 10 m, as in the paper's configs). With one plane per
// segment, the bar's hull over the first segment is a wall across the route for all of it, so no
// first segment is feasible; with four pieces of 0.2 s the first piece holds the bar only while
// the agent is still short of it (x < 2.2), and the plan passes behind it.
TEST(Replanner, PassesBehindAnObstacleThatCrossesTheRouteEarlyInASegmentOnlyWithPieces) {
  MaderOptions whole_segments = arriving_options();
  whole_segments.planning_radius = 10.0;
  whole_segments.separation_pieces = 1;
  PlanningProblem problem = cruising_towards(Vec3(90, 0, 1));
  problem.obstacles.push_back(sweeping_bar());
  const PlanResult blocked = Replanner(whole_segments, 1).plan(problem, Deadline::in_seconds(1.0));
  EXPECT_EQ(blocked.status, PlanStatus::infeasible) << blocked.message;
  EXPECT_THAT(blocked.message, HasSubstr("no feasible first segment"));

  MaderOptions pieces = whole_segments;
  pieces.separation_pieces = 4;
  const PlanResult passed = Replanner(pieces, 1).plan(problem, Deadline::in_seconds(1.0));
  ASSERT_TRUE(has_solution(passed.status)) << passed.message;
  const Trajectory& t = passed.trajectory;
  for (double time = t.start_time(); time <= t.end_time(); time += 0.001) {
    const AxisAlignedBox box{problem.obstacles[0].mean_at(time), problem.obstacles[0].half_extent};
    EXPECT_FALSE(sphere_intersects_box(t.position(time), problem.radius, box)) << "t = " << time;
  }
  EXPECT_GT(t.position(t.end_time()).x(), 3.5) << "the plan goes on past the bar";
  expect_within_limits(t, paper_options().limits);
}

/// An obstacle 0.3 m wide crossing the route at x = 8 along -y at 8 m/s, at the moment the
/// cruising agent (cruising_towards()) arrives there: t = 1 s.
Forecast crossing_at_the_agents_arrival() {
  Forecast crosser;
  crosser.obstacle = 5;
  crosser.step = 0.05;
  crosser.half_extent = Vec3::Constant(0.15);
  for (int k = 0; k <= 60; ++k) {
    crosser.means.emplace_back(8.0, 8.0 * (1.0 - k * crosser.step), 1.0);
    crosser.covariances.push_back(Mat3::Zero());
  }
  return crosser;
}

// A search allowed a single expansion finds no plan around the crossing obstacle. The committed
// cruise meets it; braking from 8 m/s within j_max = 30 m/s^3 takes about 1.3 s and 5 m, and
// stops the agent short of x = 8 - 0.3.
TEST(Replanner, EvadesWhenTheReplanFailsAndTheCommittedTrajectoryMeetsTheNewestForecast) {
  MaderOptions starved = paper_options();
  starved.search.max_expansions = 1;
  PlanningProblem problem = cruising_towards(Vec3(90, 0, 1));
  problem.obstacles.push_back(crossing_at_the_agents_arrival());

  MaderOptions keeping = starved;
  keeping.evade = false;
  const PlanResult kept = Replanner(keeping, 1).plan(problem, Deadline::in_seconds(1.0));
  ASSERT_FALSE(has_solution(kept.status)) << "the search must fail for this test to mean much";

  const PlanResult evaded = Replanner(starved, 1).plan(problem, Deadline::in_seconds(1.0));
  ASSERT_EQ(evaded.status, PlanStatus::approximate) << evaded.message;
  EXPECT_THAT(evaded.message, HasSubstr(kept.message));
  EXPECT_THAT(evaded.message, HasSubstr("meets obstacle 5 at t = "));
  EXPECT_THAT(evaded.message, HasSubstr("the agent evades"));
  const Trajectory& t = evaded.trajectory;
  EXPECT_NEAR(t.start_time(), 0.075, 1e-12) << "from A, on the committed trajectory";
  EXPECT_LT((t.at(t.start_time()).velocity - problem.committed.at(0.075).velocity).norm(), 1e-9);
  EXPECT_LT(t.at(t.end_time()).velocity.norm(), 1e-9) << "it ends at rest";
  expect_within_limits(t, paper_options().limits);
  const Forecast& crosser = problem.obstacles[0];
  for (double time = t.start_time(); time <= 3.0; time += 0.001) {  // the forecast's horizon
    const AxisAlignedBox box{crosser.mean_at(time), crosser.half_extent};
    EXPECT_FALSE(sphere_intersects_box(t.position(time), problem.radius, box)) << "t = " << time;
  }
}

TEST(Replanner, KeepsACommittedTrajectoryThatStaysClearWhenTheReplanFails) {
  MaderOptions starved = paper_options();
  starved.search.max_expansions = 1;
  PlanningProblem problem = cruising_towards(Vec3(90, 0, 1));
  Forecast late = crossing_at_the_agents_arrival();
  for (Vec3& mean : late.means) mean.y() += 8.0;  // it crosses 1 s after the agent
  problem.obstacles.push_back(late);
  const PlanResult result = Replanner(starved, 1).plan(problem, Deadline::in_seconds(1.0));
  EXPECT_FALSE(has_solution(result.status)) << result.message;
  EXPECT_THAT(result.message, Not(HasSubstr("evades")));
}

TEST(Replanner, RetriesWithLessUncertaintyWhenAllOfItLeavesNoPlan) {
  Replanner replanner(arriving_options(), 1);
  PlanningProblem problem = hovering_at(Vec3(0, 0, 1), Vec3(90, 0, 1));
  // sqrt(lambda_max) = 6 m: the inflated box holds the start, so no plan respects all of it.
  Forecast uncertain = standing_obstacle(7, Vec3(3.0, 0, 1));
  uncertain.covariances.assign(uncertain.means.size(), 36.0 * Mat3::Identity());
  problem.obstacles.push_back(uncertain);
  const PlanResult result = replanner.plan(problem, Deadline::in_seconds(1.0));
  ASSERT_TRUE(has_solution(result.status)) << result.message;
  EXPECT_THAT(result.message, HasSubstr("capped at"));
  EXPECT_THAT(result.message,
              HasSubstr("with all of it, the search found no feasible first segment"));
  const AxisAlignedBox box{Vec3(3.0, 0, 1),
                           Vec3::Constant(0.15 + replanner.options().uncertainty_cap)};
  for (double t = result.trajectory.start_time(); t <= result.trajectory.end_time(); t += 0.001)
    EXPECT_FALSE(sphere_intersects_box(result.trajectory.position(t), problem.radius, box))
        << "t = " << t;
}

TEST(Replanner, ReportsTheConflictWithATrajectoryReceivedWhilePlanning) {
  Replanner replanner(arriving_options(), 1);
  const PlanningProblem problem = hovering_at(Vec3(0, 0, 1), Vec3(90, 0, 1));
  const PlanResult result = replanner.plan(problem, Deadline::in_seconds(1.0));
  ASSERT_TRUE(has_solution(result.status));
  const Trajectory& candidate = result.trajectory;
  SharedTrajectory blocker;
  blocker.agent = 3;
  blocker.radius = 0.15;
  blocker.committed = true;
  blocker.trajectory = Trajectory::hold(0.0, Vec3(2.0, 0, 1));
  EXPECT_THAT(replanner.conflict(problem, candidate, {blocker}), HasSubstr("agent 3"));
  blocker.trajectory = Trajectory::hold(0.0, Vec3(2.0, 8.0, 1));
  EXPECT_EQ(replanner.conflict(problem, candidate, {blocker}), "");
  blocker.committed = false;
  blocker.trajectory = Trajectory::hold(0.0, Vec3(2.0, 0, 1));
  EXPECT_EQ(replanner.conflict(problem, candidate, {blocker}), "")
      << "MADER ignores uncommitted candidates";
}

/// Holds at `from` until `start`, then moves 5 m along -y over 1 s, rest to rest
/// (y(s) = from.y - 5 (10 s^3 - 15 s^4 + 6 s^5)), then rests.
Trajectory crossing_after(double start, const Vec3& from) {
  TrajectoryPiece hold;
  hold.start_time = 0.0;
  hold.duration = start;
  hold.position.col(0) = from;
  TrajectoryPiece move;
  move.start_time = start;
  move.duration = 1.0;
  move.position.col(0) = from;
  move.position(1, 3) = -50.0;
  move.position(1, 4) = 75.0;
  move.position(1, 5) = -30.0;
  TrajectoryPiece rest;
  rest.start_time = start + 1.0;
  rest.position.col(0) = from - Vec3(0, 5, 0);
  return Trajectory({hold, move, rest});
}

TEST(Replanner, ReportsAnAgentArrivingWhereTheCandidateRestsAfterItsEnd) {
  // The candidate ends at rest at (2, 1, 1); agent 4 waits 5 m away until after that end, then
  // crosses the rest point: no interval of the candidate meets it, its rest does.
  Replanner replanner(arriving_options(), 1);
  const PlanningProblem problem = hovering_at(Vec3(0, 0, 1), Vec3(2, 1, 1));
  const PlanResult result = replanner.plan(problem, Deadline::in_seconds(1.0));
  ASSERT_EQ(result.status, PlanStatus::exact) << result.message;
  SharedTrajectory crosser;
  crosser.agent = 4;
  crosser.radius = 0.15;
  crosser.committed = true;
  crosser.trajectory = crossing_after(result.trajectory.end_time() + 0.5, Vec3(2.0, 6.0, 1.0));
  EXPECT_THAT(replanner.conflict(problem, result.trajectory, {crosser}),
              HasSubstr("at rest after its end"));
  crosser.trajectory = crossing_after(result.trajectory.end_time() + 0.5, Vec3(4.0, 6.0, 1.0));
  EXPECT_EQ(replanner.conflict(problem, result.trajectory, {crosser}), "")
      << "crossing 2 m beside the rest point";
}

TEST(Replanner, ACommitDelayMovesTheStartByFactorAlphaTimesTheLongerLatency) {
  Replanner replanner(arriving_options(), 1);
  // Ready at earliest_start + delay = 0.05 + 0.1; A at 1.5 * 0.15 = 0.225.
  const PlanResult result = replanner.plan(hovering_at(Vec3(0, 0, 1), Vec3(90, 0, 1)),
                                           Deadline::in_seconds(1.0), ReplanRequest{nullptr, 0.1});
  ASSERT_TRUE(has_solution(result.status)) << result.message;
  EXPECT_NEAR(result.trajectory.start_time(), 0.225, 1e-12);
}

TEST(Replanner, DoesNotRetryWithLessUncertaintyWhenNoForecastStoppedTheSearch) {
  // Another agent stands 0.1 m from the start, so no plan is possible; a forecast 3.5 m to the
  // side, 0.5 m uncertain (more than uncertainty_cap), is in reach but refuses nothing.
  PlanningProblem problem = hovering_at(Vec3(0, 0, 1), Vec3(90, 0, 1));
  SharedTrajectory neighbour;
  neighbour.agent = 4;
  neighbour.radius = 0.15;
  neighbour.committed = true;
  neighbour.trajectory = Trajectory::hold(0.0, Vec3(0.1, 0, 1));
  problem.others = {neighbour};
  Forecast aside = standing_obstacle(7, Vec3(0, 3.5, 1));
  aside.covariances.assign(aside.means.size(), 0.25 * Mat3::Identity());
  problem.obstacles.push_back(aside);
  MaderOptions options = arriving_options();
  options.evade = false;
  const PlanResult result = Replanner(options, 1).plan(problem, Deadline::in_seconds(1.0));
  ASSERT_FALSE(has_solution(result.status)) << result.message;
  EXPECT_THAT(result.message, HasSubstr("no forecast stopped the search, so it was not retried"));
  EXPECT_THAT(result.message, Not(HasSubstr("capped at")));

  // Moved onto the route, the same forecast stops it, and the retry runs.
  problem.others.clear();
  problem.obstacles[0] = standing_obstacle(7, Vec3(1.0, 0, 1));
  problem.obstacles[0].covariances.assign(aside.means.size(), 36.0 * Mat3::Identity());
  const PlanResult retried = Replanner(options, 1).plan(problem, Deadline::in_seconds(1.0));
  EXPECT_THAT(retried.message, HasSubstr("capped at"));
}

TEST(Replanner, ARequestsAgentsAreAvoidedCommittedOrNot) {
  // A candidate of agent 3 standing 2 m down the route: MADER ignores it, a request listing it
  // plans around it, and the check of every trajectory reports the conflict of MADER's plan.
  SharedTrajectory candidate;
  candidate.agent = 3;
  candidate.radius = 0.15;
  candidate.committed = false;
  candidate.trajectory = Trajectory::hold(0.0, Vec3(2.0, 0, 1));
  const std::vector<SharedTrajectory> stored{candidate};
  PlanningProblem problem = hovering_at(Vec3(0, 0, 1), Vec3(90, 0, 1));
  problem.others = stored;

  Replanner mader(arriving_options(), 1);
  const PlanResult direct = mader.plan(problem, Deadline::in_seconds(1.0));
  ASSERT_TRUE(has_solution(direct.status));
  EXPECT_EQ(mader.conflict(problem, direct.trajectory, stored), "");
  EXPECT_THAT(mader.conflict(problem, direct.trajectory, stored, CheckedTrajectories::all),
              HasSubstr("with the uncommitted trajectory of agent 3"));

  Replanner rmader(arriving_options(), 1);
  const PlanResult avoiding =
      rmader.plan(problem, Deadline::in_seconds(1.0), ReplanRequest{&stored, 0.0});
  ASSERT_TRUE(has_solution(avoiding.status)) << avoiding.message;
  EXPECT_EQ(rmader.conflict(problem, avoiding.trajectory, stored, CheckedTrajectories::all), "");
  for (double t = avoiding.trajectory.start_time(); t <= avoiding.trajectory.end_time(); t += 0.001)
    EXPECT_GE((avoiding.trajectory.position(t) - Vec3(2.0, 0, 1)).norm(), 0.3 - 1e-9)
        << "t = " << t;
}

/// A slab across the route from (0, 0, 1) to (3, 0, 1), wider than the planning sphere: with the
/// agent's radius it leaves the centre 0.25 m of room below the route and 0.85 m above it.
Forecast slab_across_the_route() {
  Forecast slab = standing_obstacle(7, Vec3(1.5, 0, 1.3));
  slab.half_extent = Vec3(0.15, 5.0, 0.4);
  return slab;
}

/// A floor at z = 0.7: the sphere (radius 0.15) cannot pass under the slab, whose inflated bottom
/// is at z = 0.75.
MaderOptions with_floor(MaderOptions options) {
  options.workspace = Eigen::AlignedBox3d(Vec3(-5, -5, 0.7), Vec3(10, 5, 3));
  return options;
}

double lowest_sphere_point(const Trajectory& t, double radius) {
  double lowest = std::numeric_limits<double>::infinity();
  for (double time = t.start_time(); time <= t.end_time(); time += 0.001)
    lowest = std::min(lowest, t.position(time).z() - radius);
  return lowest;
}

TEST(Workspace, UnboundedTheDodgeGoesBelowTheFloor) {
  Replanner replanner(arriving_options(), 1);
  PlanningProblem problem = hovering_at(Vec3(0, 0, 1), Vec3(3, 0, 1));
  problem.obstacles.push_back(slab_across_the_route());
  const PlanResult result = replanner.plan(problem, Deadline::in_seconds(1.0));
  ASSERT_TRUE(has_solution(result.status)) << result.message;
  EXPECT_LT(lowest_sphere_point(result.trajectory, problem.radius), 0.7);
}

TEST(Workspace, BoundedTheDodgeGoesOverTheSlabAndTheSphereStaysInside) {
  const MaderOptions options = with_floor(arriving_options());
  Replanner replanner(options, 1);
  PlanningProblem problem = hovering_at(Vec3(0, 0, 1), Vec3(3, 0, 1));
  problem.obstacles.push_back(slab_across_the_route());
  const PlanResult result = replanner.plan(problem, Deadline::in_seconds(1.0));
  ASSERT_TRUE(has_solution(result.status)) << result.message;
  const Trajectory& t = result.trajectory;
  const Vec3 margin = Vec3::Constant(problem.radius);
  for (double time = t.start_time(); time <= t.end_time(); time += 0.001) {
    const Vec3 p = t.position(time);
    EXPECT_TRUE(((p - margin).array() >= options.workspace->min().array() - 1e-6).all() &&
                ((p + margin).array() <= options.workspace->max().array() + 1e-6).all())
        << "t = " << time << ": " << p.transpose();
  }
  const Forecast slab = slab_across_the_route();
  const AxisAlignedBox box{slab.means.front(), slab.half_extent};
  for (double time = t.start_time(); time <= t.end_time(); time += 0.001)
    EXPECT_FALSE(sphere_intersects_box(t.position(time), problem.radius, box)) << "t = " << time;
  EXPECT_GT(t.position(t.start_time() + 0.5 * (t.end_time() - t.start_time())).z(), 1.0)
      << "the plan passes over the slab";
}

TEST(Workspace, AGoalOutsideItIsInvalidInput) {
  Replanner replanner(with_floor(paper_options()), 1);
  // 0.75 m is above the floor but not by the radius.
  const PlanResult result =
      replanner.plan(hovering_at(Vec3(0, 0, 1), Vec3(3, 0, 0.75)), Deadline::in_seconds(1.0));
  EXPECT_EQ(result.status, PlanStatus::invalid_input);
  EXPECT_THAT(
      result.message,
      HasSubstr("the goal (3, 0, 0.75) is outside the workspace shrunk by the agent's radius"));
}

TEST(Workspace, AStartOutsideItIsInvalidInput) {
  Replanner replanner(with_floor(paper_options()), 1);
  const PlanResult result =
      replanner.plan(hovering_at(Vec3(0, 0, 0.5), Vec3(3, 0, 1)), Deadline::in_seconds(1.0));
  EXPECT_EQ(result.status, PlanStatus::invalid_input);
  EXPECT_THAT(result.message, HasSubstr("the start point (0, 0, 0.5) is outside the workspace"));
}

TEST(Workspace, NarrowerThanTheAgentIsInvalidInput) {
  MaderOptions options = paper_options();
  options.workspace =
      Eigen::AlignedBox3d(Vec3(-5, -5, 0.9), Vec3(10, 5, 1.1));  // 0.2 m < 2 x 0.15 m
  Replanner replanner(options, 1);
  const PlanResult result =
      replanner.plan(hovering_at(Vec3(0, 0, 1), Vec3(3, 0, 1)), Deadline::in_seconds(1.0));
  EXPECT_EQ(result.status, PlanStatus::invalid_input);
  EXPECT_THAT(result.message, HasSubstr("narrower than the agent's diameter"));
}

/// The problem's world bounds with a floor at z = 0.7 (the host's world.bounds), no workspace.
PlanningProblem above_a_floor(PlanningProblem problem) {
  problem.bounds.min.z() = 0.7;
  return problem;
}

TEST(WorldBounds, TheProblemsFloorKeepsTheDodgeAboveIt) {
  Replanner replanner(arriving_options(), 1);
  PlanningProblem problem = above_a_floor(hovering_at(Vec3(0, 0, 1), Vec3(3, 0, 1)));
  problem.obstacles.push_back(slab_across_the_route());
  const PlanResult result = replanner.plan(problem, Deadline::in_seconds(1.0));
  ASSERT_TRUE(has_solution(result.status)) << result.message;
  EXPECT_GE(lowest_sphere_point(result.trajectory, problem.radius), 0.7 - 1e-6);
  const Trajectory& t = result.trajectory;
  EXPECT_GT(t.position(t.start_time() + 0.5 * (t.end_time() - t.start_time())).z(), 1.0)
      << "the plan passes over the slab";
}

TEST(WorldBounds, AnAgentAlreadyBelowTheFloorPlansBackAboveIt) {
  Replanner replanner(arriving_options(), 1);
  const PlanningProblem problem = above_a_floor(hovering_at(Vec3(0, 0, 0.8), Vec3(3, 0, 1)));
  const PlanResult result = replanner.plan(problem, Deadline::in_seconds(1.0));
  ASSERT_TRUE(has_solution(result.status)) << result.message;
  const Trajectory& t = result.trajectory;
  EXPECT_GT(t.position(t.end_time()).z() - problem.radius, 0.7);
  EXPECT_GE(lowest_sphere_point(t, problem.radius), 0.8 - problem.radius - 1e-6)
      << "the plan never goes lower than where it started";
}

TEST(WorldBounds, AGoalBelowTheFloorIsInvalidInputNamingTheBounds) {
  Replanner replanner(paper_options(), 1);
  const PlanResult result = replanner.plan(
      above_a_floor(hovering_at(Vec3(0, 0, 1), Vec3(3, 0, 0.75))), Deadline::in_seconds(1.0));
  EXPECT_EQ(result.status, PlanStatus::invalid_input);
  EXPECT_THAT(result.message, HasSubstr("the goal (3, 0, 0.75) is outside the world's bounds "
                                        "shrunk by the agent's radius"));
}

TEST(WorldBounds, WithAWorkspaceBothHold) {
  Replanner replanner(with_floor(paper_options()), 1);  // the workspace's floor: z = 0.7
  PlanningProblem problem = hovering_at(Vec3(0, 0, 1), Vec3(3, 0, 2));
  problem.bounds.max.z() = 1.5;  // the world's ceiling: the centre stays below 1.35
  const PlanResult result = replanner.plan(problem, Deadline::in_seconds(1.0));
  EXPECT_EQ(result.status, PlanStatus::invalid_input);
  EXPECT_THAT(result.message, HasSubstr("the goal (3, 0, 2) is outside the workspace and the "
                                        "world's bounds shrunk by the agent's radius, (-4.85, "
                                        "-4.85, 0.85) to (9.85, 4.85, 1.35)"));
}

TEST(Replanner, RefusesAMalformedProblem) {
  Replanner replanner(paper_options(), 1);
  PlanningProblem problem = hovering_at(Vec3(0, 0, 1), Vec3(std::nan(""), 0, 1));
  EXPECT_EQ(replanner.plan(problem, Deadline::in_seconds(1.0)).status, PlanStatus::invalid_input);
}

TEST(Replanner, SameSeedSameProblemSameTrajectory) {
  PlanningProblem problem = hovering_at(Vec3(0, 0, 1), Vec3(90, 0, 1));
  problem.obstacles.push_back(standing_obstacle(7, Vec3(2.0, 0.1, 1)));
  Replanner first(paper_options(), 42);
  Replanner second(paper_options(), 42);
  const PlanResult a = first.plan(problem, Deadline::in_seconds(1.0));
  const PlanResult b = second.plan(problem, Deadline::in_seconds(1.0));
  ASSERT_TRUE(has_solution(a.status));
  ASSERT_EQ(a.trajectory.pieces().size(), b.trajectory.pieces().size());
  for (std::size_t i = 0; i < a.trajectory.pieces().size(); ++i)
    EXPECT_EQ(a.trajectory.pieces()[i].position, b.trajectory.pieces()[i].position);
}

}  // namespace
}  // namespace foresight::mader
