// RmaderPlanner against MaderPlanner in the constructed case where a delayed message makes MADER
// collide: two agents cross at right angles, each planning before anything of the other has
// arrived (the comm delay is 0.1 s).
//
// Geometry, in closed form: agent 0 flies from (-3, 0, 1) to (3, 0, 1), agent 1 from (0, -3, 1) to
// (0, 3, 1), neither seeing the other. The two problems are the same up to the rotation R by 90
// degrees about z, and without obstacles each is a strictly convex problem (jerk plus terminal
// cost), so the plans are rotations of each other, c1(t) = R c0(t), and c0 stays on the x axis
// (its problem is symmetric in y). Then |c0(t) - c1(t)| = sqrt(2) |x0(t)|, which is 0 when agent 0
// passes the origin: both arrive there at the same instant.
#include "rmader_planner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foresight/testing/planner_conformance.hpp"
#include "mader_planner.hpp"

namespace foresight {
namespace {

using ::testing::HasSubstr;

constexpr double kRadius = 0.15;
constexpr double kCommDelay = 0.1;
constexpr double kDelayCheck = kCommDelay + 0.075;

const std::map<std::string, ParamValue> kShared{{"v_max", std::vector<double>{2.5, 2.5, 2.5}},
                                                {"a_max", std::vector<double>{30, 30, 9.6}},
                                                {"planning_radius", 10.0},
                                                {"factor_alloc", 2.5},
                                                {"factor_alloc_close", 2.5}};

template <typename PlannerType>
void configure(PlannerType& planner, std::map<std::string, ParamValue> given, std::uint64_t seed) {
  std::vector<ParamIssue> issues;
  const std::optional<Params> params = resolve(planner.parameters(), given, &issues);
  ASSERT_TRUE(params) << issues.front().message;
  PluginContext context;
  context.seed = seed;
  planner.configure(*params, context);
}

PlanningProblem crossing(AgentIndex agent) {
  const Vec3 start = agent == 0 ? Vec3(-3, 0, 1) : Vec3(0, -3, 1);
  PlanningProblem p;
  p.agent = agent;
  p.now = 0.0;
  p.earliest_start = 0.05;
  p.radius = kRadius;
  p.goal = agent == 0 ? Vec3(3, 0, 1) : Vec3(0, 3, 1);
  p.committed = Trajectory::hold(0.0, start);
  p.state.position = start;
  return p;
}

/// The messages of `sender` that reach the other agent by then: its start (committed, sent at 0)
/// and its candidate (published when ready, at 0.05).
std::vector<SharedTrajectory> arrivals_from(AgentIndex sender, const Trajectory& candidate) {
  SharedTrajectory start;
  start.agent = sender;
  start.radius = kRadius;
  start.committed = true;
  start.trajectory = crossing(sender).committed;
  start.sent_time = 0.0;
  start.received_time = kCommDelay;
  SharedTrajectory published = start;
  published.committed = false;
  published.trajectory = candidate;
  published.sent_time = 0.05;
  published.received_time = 0.05 + kCommDelay;
  return {start, published};
}

double closest_approach(const Trajectory& a, const Trajectory& b) {
  double closest = 1e9;
  for (double t = a.start_time(); t <= a.end_time(); t += 0.001)
    closest = std::min(closest, (a.position(t) - b.position(t)).norm());
  return closest;
}

void expect_rotated_images(const Trajectory& c0, const Trajectory& c1) {
  for (double t = c0.start_time(); t <= c0.end_time(); t += 0.01) {
    const Vec3 p0 = c0.position(t);
    EXPECT_NEAR(p0.y(), 0.0, 1e-6) << "t = " << t;
    EXPECT_LE((c1.position(t) - Vec3(-p0.y(), p0.x(), p0.z())).norm(), 1e-6) << "t = " << t;
  }
}

TEST(CrossingUnderDelay, MadersCheckMissesTheConflictAndBothCommitIntoACollision) {
  mader::MaderPlanner planners[2];
  configure(planners[0], kShared, 11);
  configure(planners[1], kShared, 12);
  const PlanResult c0 = planners[0].plan(crossing(0), Deadline::in_seconds(5.0));
  const PlanResult c1 = planners[1].plan(crossing(1), Deadline::in_seconds(5.0));
  ASSERT_EQ(c0.status, PlanStatus::exact) << c0.message;
  ASSERT_EQ(c1.status, PlanStatus::exact) << c1.message;
  expect_rotated_images(c0.trajectory, c1.trajectory);
  EXPECT_LT(closest_approach(c0.trajectory, c1.trajectory), 1e-3)
      << "the plans cross at the origin together";
  // At the commit (0.05) nothing of the other has arrived (delay 0.1 s): MADER's check passes.
  EXPECT_TRUE(planners[0].validate(crossing(0), c0.trajectory, {}).accepted);
  EXPECT_TRUE(planners[1].validate(crossing(1), c1.trajectory, {}).accepted);
  EXPECT_EQ(c0.delay_check.duration, 0.0) << "MADER asks for no delay check";
}

TEST(CrossingUnderDelay, RmadersDelayCheckCatchesTheOthersCandidate) {
  std::map<std::string, ParamValue> given = kShared;
  given["delay_check"] = kDelayCheck;
  mader::RmaderPlanner planners[2];
  configure(planners[0], given, 11);
  configure(planners[1], given, 12);
  const PlanResult c0 = planners[0].plan(crossing(0), Deadline::in_seconds(5.0));
  const PlanResult c1 = planners[1].plan(crossing(1), Deadline::in_seconds(5.0));
  ASSERT_EQ(c0.status, PlanStatus::exact) << c0.message;
  ASSERT_EQ(c1.status, PlanStatus::exact) << c1.message;
  expect_rotated_images(c0.trajectory, c1.trajectory);
  // Ready at 0.05 + 0.175; factor_alpha 1.5 of that ahead.
  EXPECT_NEAR(c0.trajectory.start_time(), 1.5 * (0.05 + kDelayCheck), 1e-12);
  EXPECT_EQ(c0.delay_check.duration, kDelayCheck);
  EXPECT_EQ(c0.delay_check.rechecks, 5);

  // Publication at 0.05: nothing has arrived, and without `check` nothing is checked.
  EXPECT_TRUE(planners[0].validate(crossing(0), c0.trajectory, {}).accepted);
  // By the delay check's third instant (0.05 + 3 * 0.035 = 0.155) agent 1's start and candidate
  // (received at 0.1 and 0.15) have arrived; its candidate crosses agent 0's.
  const Validation verdict =
      planners[0].validate(crossing(0), c0.trajectory, arrivals_from(1, c1.trajectory));
  EXPECT_FALSE(verdict.accepted);
  EXPECT_THAT(verdict.reason, HasSubstr("uncommitted trajectory of agent 1 (delay check)"));
  // Agent 1, symmetrically.
  EXPECT_TRUE(planners[1].validate(crossing(1), c1.trajectory, {}).accepted);
  EXPECT_FALSE(
      planners[1].validate(crossing(1), c1.trajectory, arrivals_from(0, c0.trajectory)).accepted);
}

TEST(CrossingUnderDelay, TheStoreKeepsTheOthersCandidateBesideItsCommittedTrajectory) {
  std::map<std::string, ParamValue> given = kShared;
  given["delay_check"] = kDelayCheck;
  mader::RmaderPlanner planner;
  configure(planner, given, 11);
  mader::RmaderPlanner other;
  configure(other, given, 12);
  const PlanResult c1 = other.plan(crossing(1), Deadline::in_seconds(5.0));
  const PlanResult c0 = planner.plan(crossing(0), Deadline::in_seconds(5.0));
  ASSERT_TRUE(has_solution(c0.status));
  planner.validate(crossing(0), c0.trajectory, {});
  planner.validate(crossing(0), c0.trajectory, arrivals_from(1, c1.trajectory));
  const std::vector<SharedTrajectory>& stored = planner.store().entries();
  ASSERT_EQ(stored.size(), 2u);
  EXPECT_TRUE(stored[0].committed);
  EXPECT_FALSE(stored[1].committed);
  EXPECT_EQ(stored[1].trajectory.end_time(), c1.trajectory.end_time());
  // The next replan avoids both: its plan keeps clear of agent 1's candidate.
  PlanningProblem later = crossing(0);
  later.now = 0.3;
  later.earliest_start = 0.35;
  const PlanResult replanned = planner.plan(later, Deadline::in_seconds(5.0));
  ASSERT_TRUE(has_solution(replanned.status)) << replanned.message;
  EXPECT_GE(closest_approach(replanned.trajectory, c1.trajectory), 2 * kRadius - 1e-6);
}

TEST(RmaderPlanner, WithCheckTheCandidateIsAlsoCheckedAtPublication) {
  std::map<std::string, ParamValue> given = kShared;
  given["delay_check"] = kDelayCheck;
  given["check"] = true;
  mader::RmaderPlanner planners[2];
  configure(planners[0], given, 11);
  configure(planners[1], given, 12);
  const PlanResult c0 = planners[0].plan(crossing(0), Deadline::in_seconds(5.0));
  const PlanResult c1 = planners[1].plan(crossing(1), Deadline::in_seconds(5.0));
  ASSERT_TRUE(has_solution(c0.status) && has_solution(c1.status));
  const Validation verdict =
      planners[0].validate(crossing(0), c0.trajectory, arrivals_from(1, c1.trajectory));
  EXPECT_FALSE(verdict.accepted);
  EXPECT_THAT(verdict.reason, HasSubstr("(check at publication)"));
}

/// The SDK's planner suite with the limits both planners promise: every candidate within v_max,
/// a_max and j_max on each axis.
testing::PlannerConformanceOptions conformance_options() {
  testing::PlannerConformanceOptions options;
  options.params = {{"v_max", std::vector<double>{3, 3, 3}},
                    {"a_max", std::vector<double>{4, 4, 4}},
                    {"j_max", std::vector<double>{30, 30, 30}}};
  options.limits.max_axis_velocity = Vec3::Constant(3.0);
  options.limits.max_axis_acceleration = Vec3::Constant(4.0);
  options.limits.max_axis_jerk = Vec3::Constant(30.0);
  options.context.seed = 3;
  return options;
}

TEST(MaderPlanner, ConformsToThePlannerContract) {
  mader::MaderPlanner planner;
  testing::PlannerConformanceOptions options = conformance_options();
  options.another_instance = [] { return std::make_unique<mader::MaderPlanner>(); };
  testing::expect_planner_conforms(planner, options);
}

TEST(RmaderPlanner, ConformsToThePlannerContract) {
  mader::RmaderPlanner planner;
  testing::PlannerConformanceOptions options = conformance_options();
  options.another_instance = [] { return std::make_unique<mader::RmaderPlanner>(); };
  testing::expect_planner_conforms(planner, options);
}

}  // namespace
}  // namespace foresight
