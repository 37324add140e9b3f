// The EGO planner in the paper's crossing scenario, seeded: the acceptance bar of the ego planner.
//   - with the oracle predictor, one agent passes 5 crossing obstacles at 1 and 3 m/s without
//     collision in at least 90% of 20 runs;
//   - no committed trajectory breaks the per-axis limits v 10 m/s and a 20 m/s^2 by more than
//     EGO's feasibility tolerance (5%, checked on every commit).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "config/pipeline_spec.hpp"
#include "foresight/output.hpp"
#include "loader/plugin_registry.hpp"
#include "runtime/pipeline.hpp"
#include "runtime/run_loop.hpp"

namespace foresight {
namespace {

constexpr int kRunsPerCell = 20;
constexpr double kVMax = 10.0;
constexpr double kAMax = 20.0;
constexpr double kFeasibilityTolerance = 0.05;

/// Samples every committed trajectory and records the worst relative excess over the limits.
class LimitWatcher final : public Output {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  void on_plan(const PlanRecord& plan) override {
    if (!plan.committed) return;
    const Trajectory& t = plan.trajectory;
    for (double time = t.start_time(); time <= t.end_time(); time += 0.005) {
      const TrajectoryPoint p = t.at(time);
      worst = std::max({worst, p.velocity.cwiseAbs().maxCoeff() / kVMax - 1.0,
                        p.acceleration.cwiseAbs().maxCoeff() / kAMax - 1.0});
    }
  }
  double worst = -1.0;
};

std::string crossing_pipeline(double speed) {
  return "clock: {mode: sim, step: 0.01, max_duration: 40}\n"
         "planning: {latency: fixed, fixed_latency: 0.05, budget: 60}\n"
         "world:\n"
         "  layout: {count: 5, motion: straight, speed: " + std::to_string(speed) +
         ", size: [0.3, 0.3, 0.3], nominal_speed: 8.0, nominal_acceleration: 20.0}\n"
         "sensing: {plugin: sim_mocap, rate: 100, noise: none}\n"
         "predictors:\n  oracle: {plugin: oracle}\n"
         "planners:\n  ego: {plugin: ego, max_vel: 10, max_acc: 20}\n"
         "agents:\n  - {name: uav0, start: [0, 0, 1], goal: [90, 0, 1], radius: 0.15, perception_range: 10.0, "
         "replan_period: 0.1, predictor: oracle, planner: ego}\n";
}

class EgoScenarios : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry();
    registry_->scan(plugin_search_path({}));
  }
  static void TearDownTestSuite() {
    delete registry_;
    registry_ = nullptr;
  }

  struct Tally {
    int successes = 0;
    double worst_limit_excess = -1.0;
    std::string failed_seeds;
  };

  static Tally run_seeds(const std::string& yaml, int runs) {
    const PipelineSpec spec = parse_pipeline(yaml, "scenario.yaml", FORESIGHT_SOURCE_DIR);
    Tally tally;
    for (int seed = 1; seed <= runs; ++seed) {
      RunOptions options;
      options.seed = static_cast<std::uint64_t>(seed);
      Pipeline pipeline = build_pipeline(spec, *registry_, options);
      auto watcher = std::make_shared<LimitWatcher>();
      pipeline.outputs.push_back({"limit watcher", nullptr, watcher});
      const RunMetrics metrics = run_pipeline(pipeline);
      if (metrics.success) ++tally.successes;
      else tally.failed_seeds += (tally.failed_seeds.empty() ? "" : ", ") + std::to_string(seed);
      tally.worst_limit_excess = std::max(tally.worst_limit_excess, watcher->worst);
    }
    return tally;
  }

  static PluginRegistry* registry_;
};

PluginRegistry* EgoScenarios::registry_ = nullptr;

class OracleEgoPassesCrossingObstacles : public EgoScenarios, public ::testing::WithParamInterface<double> {};

TEST_P(OracleEgoPassesCrossingObstacles, InAtLeast90PercentOf20Runs) {
  const Tally tally = run_seeds(crossing_pipeline(GetParam()), kRunsPerCell);
  EXPECT_GE(tally.successes, 18) << "failed seeds: " << tally.failed_seeds;
  EXPECT_LE(tally.worst_limit_excess, kFeasibilityTolerance) << "a committed trajectory broke v_max or a_max";
}

INSTANTIATE_TEST_SUITE_P(OneAndThreeMetresPerSecond, OracleEgoPassesCrossingObstacles, ::testing::Values(1.0, 3.0),
                         [](const auto& test) { return std::to_string(static_cast<int>(test.param)) + "ms"; });

}  // namespace
}  // namespace foresight
