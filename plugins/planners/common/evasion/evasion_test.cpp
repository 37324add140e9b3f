#include "evasion/evasion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "foresight/kinematic_limits.hpp"
#include "foresight/minimum_jerk.hpp"

namespace foresight::planners {
namespace {

const AxisAlignedBox kUnitBox{Vec3::Zero(), Vec3::Ones()};

TEST(SignedDistance, IsTheEuclideanDistanceOutsideAndMinusTheDepthInside) {
  EXPECT_DOUBLE_EQ(signed_distance(kUnitBox, Vec3(3.0, 0.0, 0.0)), 2.0);
  EXPECT_DOUBLE_EQ(signed_distance(kUnitBox, Vec3(2.0, 2.0, 1.0)), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(signed_distance(kUnitBox, Vec3(2.0, 3.0, 3.0)), std::sqrt(9.0));
  EXPECT_DOUBLE_EQ(signed_distance(kUnitBox, Vec3::Zero()), -1.0);
  EXPECT_DOUBLE_EQ(signed_distance(kUnitBox, Vec3(0.75, 0.5, -0.25)), -0.25);
  EXPECT_DOUBLE_EQ(signed_distance(kUnitBox, Vec3(1.0, 0.0, 0.0)), 0.0);
}

/// 20 m/s^2 and 30 m/s^3 per axis, 10 m/s: the paper's simulation limits.
KinematicLimits paper_limits() {
  KinematicLimits limits;
  limits.max_axis_velocity = Vec3::Constant(10.0);
  limits.max_axis_acceleration = Vec3::Constant(20.0);
  limits.max_axis_jerk = Vec3::Constant(30.0);
  return limits;
}

/// An obstacle whose forecast (no uncertainty) moves from `from` with constant `velocity`.
Forecast moving_obstacle(ObstacleId id, const Vec3& from, const Vec3& velocity) {
  Forecast f;
  f.obstacle = id;
  f.step = 0.1;
  f.half_extent = Vec3::Constant(0.15);
  for (int k = 0; k <= 40; ++k) {
    f.means.push_back(from + velocity * (k * f.step));
    f.covariances.push_back(Mat3::Zero());
  }
  return f;
}

EvasionProblem problem_with(const std::vector<Forecast>& obstacles) {
  EvasionProblem problem;
  problem.radius = 0.15;
  problem.limits = paper_limits();
  problem.obstacles = &obstacles;
  problem.region = [](const Forecast& f, double t) {
    return AxisAlignedBox{f.mean_at(t), f.half_extent};
  };
  problem.horizon = 4.0;
  return problem;
}

TEST(Clearance, OfAHoverBesideAStaticBoxIsItsDistanceLessTheRadiusAndTheInflation) {
  const std::vector<AxisAlignedBox> boxes = {kUnitBox};
  EvasionProblem problem;
  problem.radius = 0.25;
  problem.static_boxes = &boxes;
  problem.static_inflation = 0.5;
  const Clearance kept = clearance(Trajectory::hold(2.0, Vec3(4.0, 0.0, 0.0)), problem);
  EXPECT_DOUBLE_EQ(kept.metres, 4.0 - 1.0 - 0.5 - 0.25);
  EXPECT_EQ(kept.from, "static box 0");
}

TEST(Clearance, IsInfiniteWhenNothingIsListed) {
  const Clearance kept = clearance(Trajectory::hold(0.0, Vec3::Zero()), EvasionProblem{});
  EXPECT_EQ(kept.metres, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(kept.from.empty());
}

TEST(Clearance, FindsTheClosestApproachOfAnotherAgent) {
  // The other agent passes 1 m beside a hover, at closest approach at t = 1.
  TrajectoryPiece pass;
  pass.duration = 2.0;
  pass.position.col(0) = Vec3(-2.0, 1.0, 0.0);
  pass.position.col(1) = Vec3(2.0, 0.0, 0.0);
  SharedTrajectory other{4, 0.1, Trajectory({pass}), true, 0.0, 0.0};
  EvasionProblem problem;
  problem.radius = 0.15;
  problem.others = {&other};
  problem.horizon = 2.0;
  const Clearance kept = clearance(Trajectory::hold(0.0, Vec3::Zero()), problem);
  EXPECT_NEAR(kept.metres, 1.0 - 0.25, 1e-12);
  EXPECT_NEAR(kept.time, 1.0, 1e-12);
  EXPECT_EQ(kept.from, "agent 4");
}

/// The clearance of `trajectory` sample by sample, every obstacle, box and agent evaluated there.
Clearance sampled_clearance(const Trajectory& trajectory, const EvasionProblem& problem) {
  Clearance best{std::numeric_limits<double>::infinity(), trajectory.start_time(), {}};
  const auto lower = [&best](double metres, double t, const std::string& from) {
    if (metres < best.metres) best = {metres, t, from};
  };
  const auto samples = static_cast<int>(std::ceil(problem.horizon / problem.step));
  for (int k = 0; k <= samples; ++k) {
    const double t = trajectory.start_time() + std::min(problem.horizon, k * problem.step);
    const Vec3 p = trajectory.position(t);
    for (const Forecast& f : *problem.obstacles)
      lower(signed_distance(problem.region(f, t), p) - problem.radius, t,
            "obstacle " + std::to_string(f.obstacle));
    for (std::size_t b = 0; b < problem.static_boxes->size(); ++b) {
      const AxisAlignedBox& box = (*problem.static_boxes)[b];
      lower(signed_distance(
                {box.center, box.half_extent + Vec3::Constant(problem.static_inflation)}, p) -
                problem.radius,
            t, "static box " + std::to_string(b));
    }
    for (const SharedTrajectory* other : problem.others)
      if (!other->trajectory.empty())
        lower((other->trajectory.position(t) - p).norm() - problem.radius - other->radius, t,
              "agent " + std::to_string(other->agent));
  }
  return best;
}

// One field, computed once from the flights' start, scores each of them as sampling does; a
// trajectory from another start gets a field of its own.
TEST(ClearanceField, ScoresEveryFlightAsSamplingDoes) {
  const std::vector<Forecast> obstacles = {moving_obstacle(3, Vec3(3, -2, 1), Vec3(0, 2, 0)),
                                           moving_obstacle(5, Vec3(1, 2, 1), Vec3(0.5, -1, 0))};
  const std::vector<AxisAlignedBox> boxes = {{Vec3(2, 0, 3), Vec3::Constant(0.4)}};
  TrajectoryPiece pass;
  pass.duration = 2.0;
  pass.position.col(0) = Vec3(-2.0, 1.0, 1.0);
  pass.position.col(1) = Vec3(2.0, 0.0, 0.0);
  const SharedTrajectory other{4, 0.1, Trajectory({pass}), true, 0.0, 0.0};
  const SharedTrajectory silent{6, 0.1, Trajectory(), true, 0.0, 0.0};
  EvasionProblem problem = problem_with(obstacles);
  problem.static_boxes = &boxes;
  problem.static_inflation = 0.2;
  problem.others = {&silent, &other};
  const ClearanceField field(problem, 0.0);
  TrajectoryPoint start;
  start.position = Vec3(0, 0, 1);
  start.velocity = Vec3(3, 0, 0);
  int compared = 0;
  for (const Vec3& target : {Vec3(2, 0, 1), Vec3(2, 1, 1), Vec3(1, -1, 2), Vec3(3, 0, 3)}) {
    const std::optional<Trajectory> flight = flight_to_rest(start, target, problem.limits);
    ASSERT_TRUE(flight);
    const Clearance expected = sampled_clearance(*flight, problem);
    const Clearance scored = field.of(*flight);
    EXPECT_EQ(scored.metres, expected.metres);
    EXPECT_EQ(scored.time, expected.time);
    EXPECT_EQ(scored.from, expected.from);
    ++compared;
  }
  const Trajectory later = Trajectory::hold(0.7, Vec3(2.0, 0.5, 1.0));
  EXPECT_EQ(field.of(later).metres, sampled_clearance(later, problem).metres);
  EXPECT_EQ(field.of(later).time, sampled_clearance(later, problem).time);
  EXPECT_EQ(compared, 4);
}

/// Flying along +x at 4 m/s from the origin.
TrajectoryPoint cruising() {
  TrajectoryPoint start;
  start.position = Vec3(0.0, 0.0, 1.0);
  start.velocity = Vec3(4.0, 0.0, 0.0);
  return start;
}

// Head-on: the obstacle comes down the route at 4 m/s from 6 m ahead. Braking alone leaves the
// agent on the route, where the obstacle arrives a little later; a sidestep lets it pass.
TEST(BestEvasion, StepsOutOfTheWayOfAnObstacleComingDownTheRoute) {
  const std::vector<Forecast> obstacles = {
      moving_obstacle(3, Vec3(6.0, 0.0, 1.0), Vec3(-4.0, 0.0, 0.0))};
  const EvasionProblem problem = problem_with(obstacles);
  const TrajectoryPoint start = cruising();
  const std::optional<Trajectory> brake = stop_at_rest(start, problem.limits);
  ASSERT_TRUE(brake);
  EXPECT_LT(clearance(*brake, problem).metres, 0.0) << "braking alone is hit";

  const std::optional<Evasion> evasion = best_evasion(start, problem, Deadline::never());
  ASSERT_TRUE(evasion);
  EXPECT_GT(evasion->clearance.metres, 0.3) << evasion->manoeuvre;
  EXPECT_NE(evasion->manoeuvre, "brake");
  const Trajectory& flight = evasion->trajectory;
  EXPECT_EQ(limit_violation(flight, problem.limits), "");
  const TrajectoryPoint first = flight.at(flight.start_time());
  EXPECT_LT((first.position - start.position).norm(), 1e-12);
  EXPECT_LT((first.velocity - start.velocity).norm(), 1e-12);
  EXPECT_LT(flight.at(flight.end_time()).velocity.norm(), 1e-9) << "it ends at rest";
  // The clearance it reports is the one it keeps, sampled finer.
  for (double t = 0.0; t <= problem.horizon; t += 0.001) {
    const AxisAlignedBox box{obstacles[0].mean_at(t), obstacles[0].half_extent};
    EXPECT_GT(box.distance_to(flight.position(t)), problem.radius) << "t = " << t;
  }
}

TEST(BestEvasion, StaysInItsRoom) {
  const std::vector<Forecast> obstacles = {
      moving_obstacle(3, Vec3(6.0, 0.0, 1.0), Vec3(-4.0, 0.0, 0.0))};
  EvasionProblem problem = problem_with(obstacles);
  // A corridor 0.5 m wide and 1 m high: no room beside or above the route, only below it.
  problem.room = Eigen::AlignedBox3d(Vec3(-10.0, -0.25, 0.0), Vec3(10.0, 0.25, 1.0));
  const std::optional<Evasion> evasion = best_evasion(cruising(), problem, Deadline::never());
  ASSERT_TRUE(evasion);
  const Trajectory& flight = evasion->trajectory;
  for (double t = flight.start_time(); t <= flight.end_time(); t += 0.001)
    EXPECT_TRUE(problem.room->contains(flight.position(t))) << "t = " << t;
  EXPECT_NE(evasion->manoeuvre.find("down"), std::string::npos) << evasion->manoeuvre;
}

TEST(BestEvasion, BrakesWhenNothingThreatens) {
  const std::vector<Forecast> none;
  const std::optional<Evasion> evasion =
      best_evasion(cruising(), problem_with(none), Deadline::never());
  ASSERT_TRUE(evasion);
  EXPECT_EQ(evasion->manoeuvre, "brake") << "the first of equals: the shortest stop";
}

/// The cruise of cruising() held on for 4 s: the committed trajectory of the tests below.
Trajectory cruise() {
  TrajectoryPiece piece;
  piece.duration = 4.0;
  piece.position.col(0) = cruising().position;
  piece.position.col(1) = cruising().velocity;
  return Trajectory({piece});
}

TEST(EvasionInsteadOf, KeepsACommittedTrajectoryThatKeepsClear) {
  // The obstacle crosses the route at x = 6 two seconds after the cruise has passed it.
  const std::vector<Forecast> obstacles = {
      moving_obstacle(3, Vec3(6.0, 14.0, 1.0), Vec3(0.0, -4.0, 0.0))};
  EXPECT_FALSE(
      evasion_instead_of(cruise(), cruising(), problem_with(obstacles), Deadline::never()));
}

TEST(EvasionInsteadOf, GivesUpACommittedTrajectoryThatMeetsAnObstacleForTheBestEvasion) {
  const std::vector<Forecast> obstacles = {
      moving_obstacle(3, Vec3(6.0, 0.0, 1.0), Vec3(-4.0, 0.0, 0.0))};
  const EvasionProblem problem = problem_with(obstacles);
  const std::optional<Fallback> fallback =
      evasion_instead_of(cruise(), cruising(), problem, Deadline::never());
  ASSERT_TRUE(fallback);
  EXPECT_EQ(fallback->committed.from, "obstacle 3");
  EXPECT_LE(fallback->committed.metres, 0.0);
  EXPECT_NEAR(fallback->committed.time, 0.75, 0.05) << "head-on at 8 m/s closing from 6 m";
  const std::optional<Evasion> best = best_evasion(cruising(), problem, Deadline::never());
  ASSERT_TRUE(best);
  EXPECT_EQ(fallback->evasion.manoeuvre, best->manoeuvre);
  EXPECT_DOUBLE_EQ(fallback->evasion.clearance.metres, best->clearance.metres);
}

TEST(EvasionInsteadOf, KeepsTheCommittedTrajectoryWhenNoEvasionDoesBetter) {
  // Wrapped in a static box from the start: every flight starts as deep inside it.
  const std::vector<Forecast> none;
  const std::vector<AxisAlignedBox> boxes = {{cruising().position, Vec3::Constant(0.5)}};
  EvasionProblem problem = problem_with(none);
  problem.static_boxes = &boxes;
  EXPECT_FALSE(evasion_instead_of(cruise(), cruising(), problem, Deadline::never()));
}

TEST(EvasionInsteadOf, KeepsACommittedTrajectoryThatMeetsOnlyAnotherAgent) {
  // Another agent hovers on the route 6 m ahead: its own planner deconflicts too.
  SharedTrajectory other{2, 0.15, Trajectory::hold(0.0, Vec3(6.0, 0.0, 1.0)), true, 0.0, 0.0};
  const std::vector<Forecast> none;
  EvasionProblem problem = problem_with(none);
  problem.others = {&other};
  EXPECT_LT(clearance(cruise(), problem).metres, 0.0);
  EXPECT_FALSE(evasion_instead_of(cruise(), cruising(), problem, Deadline::never()));
}

TEST(BestEvasion, FindsNothingFromAStartThatIsNotFinite) {
  const std::vector<Forecast> none;
  TrajectoryPoint start = cruising();
  start.velocity.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(best_evasion(start, problem_with(none), Deadline::never()));
}

TEST(CappedUncertainty, ScalesOnlyTheCovariancesWhoseLargestAxisExceedsTheCap) {
  Forecast forecast;
  forecast.obstacle = 3;
  forecast.step = 0.1;
  forecast.means = {Vec3::Zero(), Vec3::Ones()};
  Mat3 wide = Mat3::Zero();
  wide.diagonal() << 0.16, 0.04, 0.01;  // axes 0.4, 0.2 and 0.1 m
  const Mat3 narrow = 0.01 * Mat3::Identity();
  forecast.covariances = {narrow, wide};
  const std::vector<Forecast> capped = capped_uncertainty({forecast}, 0.2);
  ASSERT_EQ(capped.size(), 1U);
  EXPECT_EQ(capped[0].means, forecast.means);
  EXPECT_EQ(capped[0].covariances[0], narrow) << "0.1 m is under the cap: untouched";
  // Scaled by 0.2^2 / 0.16: the largest axis becomes the cap, the shape stays.
  EXPECT_NEAR(std::sqrt(Forecast::largest_eigenvalue(capped[0].covariances[1])), 0.2, 1e-12);
  EXPECT_TRUE(capped[0].covariances[1].isApprox(wide * (0.04 / 0.16), 1e-12));
}

}  // namespace
}  // namespace foresight::planners
