// MADER in the paper's scenarios, seeded: the acceptance bar of the MADER planner.
//   - with the oracle predictor, one agent passes 5 crossing obstacles of each of the four motions
//     at 1, 3 and 5 m/s without collision in at least 95% of 20 runs;
//   - POF+MADER (kf_cv) beats MADER (hold_last) in success rate on the same seeds, for the
//     sinusoid at 5 m/s;
//   - 8 agents swapping to antipodal goals on a 10 m circle never collide (20 runs);
//   - no committed trajectory ever breaks v_max, a_max or j_max (checked on every commit).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenario_suite.hpp"

namespace foresight {
namespace {

using scenario_testing::KinematicLimits;
using scenario_testing::ScenarioSuite;
using scenario_testing::Tally;

constexpr int kRunsPerCell = 20;
// The paper's simulation limits, as in the pipelines below.
const KinematicLimits kPaperLimits{Vec3::Constant(10.0), Vec3::Constant(20.0),
                                   Vec3::Constant(30.0)};
// The circle swap's own limits.
const KinematicLimits kCircleLimits{Vec3::Constant(2.5), Vec3(30.0, 30.0, 9.6),
                                    Vec3::Constant(30.0)};

// Both pipelines are the paper's open space, without the referee's floor: these bars were set for
// the planner's avoidance, and its dodges below an obstacle reach under 0.15 m of height (the
// floor's effect is measured by the benches, docs/benchmarks.md "The floor").
std::string single_agent_pipeline(const std::string& motion, double speed,
                                  const std::string& predictor,
                                  const std::string& failed_replan = "evade") {
  return "clock: {mode: sim, step: 0.01, max_duration: 40}\n"
         "planning: {latency: fixed, fixed_latency: 0.05, budget: 0.5}\n"
         "world:\n"
         "  bounds: {floor: none}\n"
         "  layout: {count: 5, motion: " +
         motion + ", speed: " + std::to_string(speed) +
         ", nominal_speed: 8.0, nominal_acceleration: 20.0}\n"
         "sensing: {plugin: sim_mocap, rate: 100, noise: isotropic, sigma: 0.1}\n"
         "predictors:\n  forecast: {plugin: " +
         predictor +
         "}\n"
         "planners:\n  mader: {plugin: mader, v_max: [10, 10, 10], a_max: [20, 20, 20], j_max: "
         "[30, 30, 30], "
         "planning_radius: 10, factor_alloc: 1.5, separation_pieces: 4, uncertainty_cap: 0.05, "
         "failed_replan: " +
         failed_replan +
         "}\n"
         "agents:\n  - {name: uav0, start: [0, 0, 1], goal: [90, 0, 1], perception_range: 10.0, "
         "predictor: forecast, planner: mader}\n";
}

std::string circle_swap_pipeline(int agents, double radius) {
  std::string text =
      "clock: {mode: sim, step: 0.01, max_duration: 30}\n"
      "planning: {latency: fixed, fixed_latency: 0.05, budget: 0.5}\n"
      "world: {obstacles: [], bounds: {floor: none}}\n"
      "sensing: {plugin: sim_mocap}\n"
      "predictors:\n  none: {plugin: hold_last}\n"
      "planners:\n  mader: {plugin: mader, v_max: [2.5, 2.5, 2.5], a_max: [30, 30, 9.6], j_max: "
      "[30, 30, 30]}\n"
      "agents:\n";
  for (int i = 0; i < agents; ++i) {
    const double angle = 2.0 * M_PI * i / agents;
    const Vec3 start(radius * std::cos(angle), radius * std::sin(angle), 1.0);
    text += "  - {name: uav" + std::to_string(i) + ", start: [" + std::to_string(start.x()) + ", " +
            std::to_string(start.y()) + ", 1.0], goal: [" + std::to_string(-start.x()) + ", " +
            std::to_string(-start.y()) + ", 1.0], radius: 0.15, predictor: none, planner: mader}\n";
  }
  return text;
}

class MaderScenarios : public ScenarioSuite {};

struct Cell {
  const char* motion;
  double speed;
};

class OracleMaderPassesCrossingObstacles : public MaderScenarios,
                                           public ::testing::WithParamInterface<Cell> {};

TEST_P(OracleMaderPassesCrossingObstacles, InAtLeast95PercentOf20Runs) {
  const Tally tally =
      run_seeds(single_agent_pipeline(GetParam().motion, GetParam().speed, "oracle"), kRunsPerCell,
                kPaperLimits);
  EXPECT_LE(tally.failures(), 1) << "failed seeds: " << tally.failed();  // >= 95% of 20
  EXPECT_LE(tally.worst_limit_excess, 1e-5) << "a committed trajectory broke v_max, a_max or j_max";
}

INSTANTIATE_TEST_SUITE_P(
    FourMotionsThreeSpeeds, OracleMaderPassesCrossingObstacles,
    ::testing::Values(Cell{"straight", 1}, Cell{"straight", 3}, Cell{"straight", 5},
                      Cell{"sinusoid", 1}, Cell{"sinusoid", 3}, Cell{"sinusoid", 5},
                      Cell{"vertical_wave", 1}, Cell{"vertical_wave", 3}, Cell{"vertical_wave", 5},
                      Cell{"trefoil", 1}, Cell{"trefoil", 3}, Cell{"trefoil", 5}),
    [](const auto& test) {
      return std::string(test.param.motion) + "_" + std::to_string(int(test.param.speed)) + "ms";
    });

// The pipelines plan as configs/default.yaml: four collision intervals a segment
// (separation_pieces 4) and the uncertainty retries down to 0.05 m. With MADER's one interval a
// segment, the POF's swept and inflated boxes left no feasible first segment in most of its
// replans before an encounter, and it lost this cell (16 against 18 of 20; docs/benchmarks.md,
// "Collision intervals"). Both keep their committed plan after a failed replan, as the paper's
// MADER does: with the evasion (failed_replan: evade) MADER gains more in this cell than the POF
// (19 and 18 of 20), which the benches' hundreds of runs a cell rank (docs/benchmarks.md). Under
// AddressSanitizer only the first seeds run (seeds_to_run): too few to rank the two, so there the
// runs check memory and the limits only.
TEST_F(MaderScenarios, PofMaderBeatsMaderOnTheSinusoidAt5MetresPerSecond) {
  const Tally pof =
      run_seeds(single_agent_pipeline("sinusoid", 5.0, "kf_cv, initialisation: single_point",
                                      "keep_committed"),
                kRunsPerCell, kPaperLimits);
  const Tally mader =
      run_seeds(single_agent_pipeline("sinusoid", 5.0, "hold_last", "keep_committed"), kRunsPerCell,
                kPaperLimits);
  if (pof.runs == kRunsPerCell) {
    EXPECT_GT(pof.successes, mader.successes)
        << "POF+MADER " << pof.successes << "/20 (failed: " << pof.failed() << "), MADER "
        << mader.successes << "/20 (failed: " << mader.failed() << ")";
  }
  EXPECT_LE(std::max(pof.worst_limit_excess, mader.worst_limit_excess), 1e-5);
}

TEST_F(MaderScenarios, EightAgentsSwappingOnACircleNeverCollide) {
  const Tally tally = run_seeds(circle_swap_pipeline(8, 10.0), kRunsPerCell, kCircleLimits);
  EXPECT_EQ(tally.collisions, 0) << "seeds with a failure: " << tally.failed();
  EXPECT_EQ(tally.failures(), 0) << "seeds with a failure: " << tally.failed();
  EXPECT_LE(tally.worst_limit_excess, 1e-5) << "a committed trajectory broke the swap's limits";
}

}  // namespace
}  // namespace foresight
