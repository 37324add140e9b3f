// The EGO planner in the paper's crossing scenario, seeded: the acceptance bar of the ego planner.
//   - with the oracle predictor, one agent passes 5 crossing obstacles at 1 and 3 m/s without
//     collision in at least 90% of 20 runs;
//   - no committed trajectory breaks the per-axis limits v 10 m/s and a 20 m/s^2 by more than
//     EGO's feasibility tolerance (5%, checked on every commit).
#include <gtest/gtest.h>

#include <string>

#include "scenario_suite.hpp"

namespace foresight {
namespace {

using scenario_testing::KinematicLimits;
using scenario_testing::ScenarioSuite;
using scenario_testing::Tally;

constexpr int kRunsPerCell = 20;
// The paper's limits as the pipeline below sets them; EGO has no jerk limit.
const KinematicLimits kEgoLimits{Vec3::Constant(10.0), Vec3::Constant(20.0),
                                 KinematicLimits().jerk};
constexpr double kFeasibilityTolerance = 0.05;

std::string crossing_pipeline(double speed) {
  return "clock: {mode: sim, step: 0.01, max_duration: 40}\n"
         "planning: {latency: fixed, fixed_latency: 0.05, budget: 60}\n"
         "world:\n"
         "  layout: {count: 5, motion: straight, speed: " +
         std::to_string(speed) +
         ", size: [0.3, 0.3, 0.3], nominal_speed: 8.0, nominal_acceleration: 20.0}\n"
         "sensing: {plugin: sim_mocap, rate: 100, noise: none}\n"
         "predictors:\n  oracle: {plugin: oracle}\n"
         "planners:\n  ego: {plugin: ego, max_vel: 10, max_acc: 20}\n"
         "agents:\n  - {name: uav0, start: [0, 0, 1], goal: [90, 0, 1], radius: 0.15, "
         "perception_range: 10.0, "
         "replan_period: 0.1, predictor: oracle, planner: ego}\n";
}

class EgoScenarios : public ScenarioSuite {};

class OracleEgoPassesCrossingObstacles : public EgoScenarios,
                                         public ::testing::WithParamInterface<double> {};

TEST_P(OracleEgoPassesCrossingObstacles, InAtLeast90PercentOf20Runs) {
  const Tally tally = run_seeds(crossing_pipeline(GetParam()), kRunsPerCell, kEgoLimits);
  EXPECT_LE(tally.failures(), 2) << "failed seeds: " << tally.failed();  // >= 90% of 20
  EXPECT_LE(tally.worst_limit_excess, kFeasibilityTolerance)
      << "a committed trajectory broke v_max or a_max";
}

INSTANTIATE_TEST_SUITE_P(OneAndThreeMetresPerSecond, OracleEgoPassesCrossingObstacles,
                         ::testing::Values(1.0, 3.0), [](const auto& test) {
                           return std::to_string(static_cast<int>(test.param)) + "ms";
                         });

}  // namespace
}  // namespace foresight
