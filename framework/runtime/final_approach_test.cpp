// The final approach (runtime/final_approach.hpp): an approach from a moving state ends at the goal
// at rest within the limits and continues the committed trajectory; it is refused where a forecast
// or another agent stands; and in the run loop a flight whose plan stops short of the goal ends at
// the goal with planning.final_approach, and at the goal test without it.
#include "runtime/final_approach.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>

#include "config/pipeline_spec.hpp"
#include "foresight/septic_hermite.hpp"
#include "runtime/pipeline.hpp"
#include "runtime/run_loop.hpp"

namespace foresight {
namespace {

using ::testing::HasSubstr;

KinematicLimits crazyflie_limits() {
  KinematicLimits limits;
  limits.max_axis_velocity = Vec3::Constant(1.0);
  limits.max_axis_acceleration = Vec3::Constant(2.0);
  limits.max_axis_jerk = Vec3::Constant(5.0);
  return limits;
}

/// From rest at `from` at `start` to rest at `to`, in `duration`, then rest.
Trajectory rest_to_rest(const Vec3& from, const Vec3& to, double start, double duration) {
  TrajectoryPoint a;
  a.position = from;
  TrajectoryPoint b;
  b.position = to;
  return Trajectory({septic_hermite_piece(a, b, start, duration)});
}

/// An agent about 0.12 m short of its goal at (2, 0, 1), still moving towards a rest 0.1 m short
/// of it at t = 3.9 (its plan keeps within the limits: peak speed 35/16 1.9/5 = 0.83 m/s).
PlanningProblem near_the_goal() {
  PlanningProblem problem;
  problem.now = 3.9;
  problem.goal = Vec3(2.0, 0.0, 1.0);
  problem.radius = 0.05;
  problem.committed = rest_to_rest(Vec3(0, 0, 1), Vec3(1.9, 0, 1), 0.0, 5.0);
  return problem;
}

TEST(FinalApproach, EndsAtTheGoalAtRestContinuingTheCommittedMotion) {
  const PlanningProblem problem = near_the_goal();
  const FinalApproach approach = plan_final_approach(problem, crazyflie_limits(), 0.01);
  ASSERT_TRUE(approach.refusal.empty()) << approach.refusal;
  const Trajectory& path = approach.trajectory;
  EXPECT_EQ(path.start_time(), 3.9);
  const TrajectoryPoint from = problem.committed.at(3.9);
  const TrajectoryPoint start = path.at(3.9);
  EXPECT_LT((start.position - from.position).norm(), 1e-12);
  EXPECT_LT((start.velocity - from.velocity).norm(), 1e-12);
  EXPECT_LT((start.acceleration - from.acceleration).norm(), 1e-12);
  EXPECT_GT(from.velocity.x(), 0.01) << "the committed motion is still moving";
  const TrajectoryPoint end = path.at(path.end_time());
  EXPECT_LT((end.position - problem.goal).norm(), 1e-9);
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_LT(end.acceleration.norm(), 1e-9);
  EXPECT_EQ(limit_violation(path, crazyflie_limits()), "");
}

TEST(FinalApproach, IsRefusedWhereAForecastOrAnotherAgentStands) {
  PlanningProblem problem = near_the_goal();
  Forecast forecast;
  forecast.obstacle = 7;
  forecast.start_time = 3.9;
  forecast.means = {Vec3(2.1, 0.0, 1.0), Vec3(2.1, 0.0, 1.0)};
  forecast.covariances = {Mat3::Identity() * 1e-4, Mat3::Identity() * 1e-4};
  forecast.half_extent = Vec3::Constant(0.1);
  problem.obstacles = {forecast};
  EXPECT_THAT(plan_final_approach(problem, crazyflie_limits(), 0.01).refusal,
              HasSubstr("would be inside obstacle 7's forecast box"));
  problem.obstacles.clear();
  SharedTrajectory other;
  other.agent = 3;
  other.radius = 0.05;
  other.trajectory = Trajectory::hold(0.0, Vec3(2.0, 0.05, 1.0));
  problem.others = {other};
  EXPECT_THAT(plan_final_approach(problem, crazyflie_limits(), 0.01).refusal,
              HasSubstr("within 0.100 m of agent 3"));
}

TEST(FinalApproach, ARefusalSaysWhenNoApproachKeepsWithinTheLimits) {
  PlanningProblem problem = near_the_goal();
  KinematicLimits slow = crazyflie_limits();
  slow.max_axis_velocity = Vec3::Constant(0.01);  // the committed motion itself is faster
  EXPECT_THAT(plan_final_approach(problem, slow, 0.01).refusal,
              HasSubstr("keeps within the limits"));
}

// ---- in the run loop

/// Plans at t = 0 only: from rest at the start to rest 0.1 m short of the goal in 4 s (inside the
/// goal tolerance of 0.15 m), as a planner whose terminal cost trades the last centimetres does.
class ShortOfTheGoalPlanner final : public Planner {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  PlanResult plan(const PlanningProblem& problem, const Deadline&) override {
    PlanResult result;
    if (problem.now > 0.0) return result;  // infeasible: the agent keeps its committed plan
    result.status = PlanStatus::exact;
    result.trajectory = rest_to_rest(problem.state.position, problem.goal - Vec3(0.1, 0, 0),
                                     problem.earliest_start, 4.0);
    return result;
  }
};

class SensingNothing final : public Sensing {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  void poll(double, std::vector<Measurement>&) override {}
};

class PredictingNothing final : public Predictor {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  std::unique_ptr<TrackFilter> create_filter(const Measurement&) override { return nullptr; }
};

class StepsAndPlans final : public Output {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  void on_plan(const PlanRecord& plan) override { plans.push_back(plan); }
  void on_step(const StepRecord& step) override { steps.push_back(step); }
  std::vector<PlanRecord> plans;
  std::vector<StepRecord> steps;
};

std::string approach_pipeline(const std::string& planning, const std::string& extra_agent) {
  return "clock: {mode: sim, step: 0.01, max_duration: 8}\n"
         "planning: {latency: fixed, fixed_latency: 0.05, budget: 1.0" +
         planning +
         "}\n"
         "sensing: {plugin: none}\n"
         "predictors: {none: {plugin: none}}\n"
         "planners: {short: {plugin: short}}\n"
         "agents:\n"
         "  - {name: uav0, start: [0, 0, 1], goal: [1.5, 0, 1], radius: 0.05, replan_period: 10,"
         " predictor: none, planner: short}\n" +
         extra_agent;
}

const std::string kFinalApproach =
    ", final_approach: {v_max: [1, 1, 1], a_max: [2, 2, 2], j_max: [5, 5, 5]}";

struct ApproachRun {
  std::shared_ptr<StepsAndPlans> output = std::make_shared<StepsAndPlans>();
  RunMetrics metrics;
};

ApproachRun run_approach(const std::string& yaml) {
  ApproachRun run;
  Pipeline pipeline;
  pipeline.spec = parse_pipeline(yaml, "approach.yaml", ".");
  pipeline.seed = 1;
  pipeline.sensing = {"sensing", nullptr, std::make_shared<SensingNothing>()};
  for (std::size_t i = 0; i < pipeline.spec.agents.size(); ++i)
    pipeline.agents.push_back({{"predictor", nullptr, std::make_shared<PredictingNothing>()},
                               {"planner", nullptr, std::make_shared<ShortOfTheGoalPlanner>()}});
  pipeline.outputs.push_back({"steps", nullptr, run.output});
  run.metrics = run_pipeline(pipeline);
  return run;
}

TEST(FinalApproachInTheRunLoop, WithoutItTheRunEndsAtTheGoalTestShortOfTheGoal) {
  const ApproachRun run = run_approach(approach_pipeline("", ""));
  ASSERT_TRUE(run.metrics.agents[0].reached_goal);
  const AgentState& last = run.output->steps.back().agents[0];
  EXPECT_GT((last.position - Vec3(1.5, 0, 1)).norm(), 0.1) << "ended at the goal test";
  EXPECT_LT((last.position - Vec3(1.5, 0, 1)).norm(), 0.15);
  EXPECT_GT(last.velocity.norm(), 0.0) << "still moving";
  EXPECT_EQ(run.output->plans.size(), 1u);
}

TEST(FinalApproachInTheRunLoop, WithItTheFlightEndsAtTheGoalAtRestAndTheRunGoesOnUntilThen) {
  const ApproachRun run = run_approach(approach_pipeline(kFinalApproach, ""));
  ASSERT_TRUE(run.metrics.success);
  EXPECT_FALSE(run.metrics.timed_out);
  ASSERT_EQ(run.output->plans.size(), 2u);
  const PlanRecord& approach = run.output->plans[1];
  EXPECT_TRUE(approach.committed) << approach.reason;
  EXPECT_EQ(approach.status, PlanStatus::exact);
  const double goal_test = approach.time;  // made at the step that passed the goal test
  EXPECT_LT(goal_test, 4.05) << "before the plan came to rest short of the goal";
  EXPECT_NEAR(run.metrics.duration, run.output->steps.back().time, 1e-9);
  EXPECT_GE(run.output->steps.back().time, approach.trajectory.end_time() - 1e-9);
  const AgentState& last = run.output->steps.back().agents[0];
  EXPECT_LT((last.position - Vec3(1.5, 0, 1)).norm(), 1e-9);
  EXPECT_LT(last.velocity.norm(), 1e-9);
  // The navigation duration is still the goal test's.
  EXPECT_NEAR(run.metrics.agents[0].navigation_duration, goal_test, 0.011);
}

TEST(FinalApproachInTheRunLoop, ABlockedApproachIsTriedEveryReplanPeriodAndReported) {
  // uav1 rests on uav0's goal from the start (its own goal is where it stands).
  const std::string blocker =
      "  - {name: uav1, start: [1.5, 0, 1], goal: [1.5, 0, 1], radius: 0.05, replan_period: 0.5,"
      " predictor: none, planner: short}\n";
  std::string yaml = approach_pipeline(kFinalApproach, blocker);
  yaml.replace(yaml.find("replan_period: 10"), 17, "replan_period: 0.5");
  const ApproachRun run = run_approach(yaml);
  std::size_t refused = 0;
  for (const PlanRecord& plan : run.output->plans)
    if (plan.agent == 0 && !plan.committed && plan.time > 0.0 &&
        plan.status == PlanStatus::infeasible && plan.reason.rfind("final approach: ", 0) == 0) {
      ++refused;
      EXPECT_THAT(plan.reason, HasSubstr("of agent 1"));
    }
  EXPECT_GE(refused, 5u) << "every 0.5 s until the time limit";
  EXPECT_NEAR(run.output->steps.back().time, 8.0, 1e-9) << "the run ends at max_duration";
  EXPECT_FALSE(run.metrics.timed_out) << "both agents reached their goal tests";
}

}  // namespace
}  // namespace foresight
