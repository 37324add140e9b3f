// The run loop's side of the limits (issue 15): it counts the steps the configuration checked,
// refuses a clock nobody checked instead of overflowing its step count, and stops a sensing
// source that delivers more measurements than limits.max_measurements.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/pipeline_spec.hpp"
#include "loader/boundary.hpp"
#include "runtime/pipeline.hpp"
#include "runtime/run_loop.hpp"

namespace foresight {
namespace {

using ::testing::HasSubstr;

/// Delivers `per_poll` measurements of obstacle 1 at every poll.
class FloodingSensing final : public Sensing {
 public:
  explicit FloodingSensing(std::size_t per_poll) : per_poll_(per_poll) {}
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  void poll(double now, std::vector<Measurement>& out) override {
    Measurement m;
    m.obstacle = 1;
    m.time = now;
    m.position = Vec3(100.0, 0.0, 0.0);
    out.insert(out.end(), per_poll_, m);
  }

 private:
  std::size_t per_poll_;
};

class IdlePredictor final : public Predictor {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  std::unique_ptr<TrackFilter> create_filter(const Measurement&) override { return nullptr; }
};

/// Never plans anything: the agent stays at its start.
class IdlePlanner final : public Planner {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  PlanResult plan(const PlanningProblem&, const Deadline&) override {
    PlanResult result;
    result.status = PlanStatus::infeasible;
    return result;
  }
};

/// Counts the steps handed to outputs.
class StepCounter final : public Output {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  void on_step(const StepRecord&) override { ++steps; }
  int steps = 0;
};

const std::string kIdleAgent =
    "sensing: {plugin: flood}\n"
    "predictors: {idle: {plugin: idle}}\n"
    "planners: {idle: {plugin: idle}}\n"
    "agents:\n"
    "  - {name: uav0, start: [0, 0, 1], goal: [50, 0, 1], predictor: idle, planner: idle}\n";

Pipeline idle_pipeline(const PipelineSpec& spec, std::size_t measurements_per_poll,
                       std::shared_ptr<StepCounter> counter) {
  Pipeline pipeline;
  pipeline.spec = spec;
  pipeline.seed = 1;
  pipeline.sensing = {"sensing 'sensing' (flood)", nullptr,
                      std::make_shared<FloodingSensing>(measurements_per_poll)};
  pipeline.agents.push_back({{"predictor", nullptr, std::make_shared<IdlePredictor>()},
                             {"planner", nullptr, std::make_shared<IdlePlanner>()}});
  pipeline.outputs.push_back({"counter", nullptr, std::move(counter)});
  return pipeline;
}

TEST(RunLimits, TheRunLastsTheStepsItWasCheckedFor) {
  const PipelineSpec spec =
      parse_pipeline(kIdleAgent + "clock: {step: 0.01, max_duration: 0.5}\n", "idle.yaml", ".");
  const auto counter = std::make_shared<StepCounter>();
  Pipeline pipeline = idle_pipeline(spec, 0, counter);
  const RunMetrics metrics = run_pipeline(pipeline);
  EXPECT_TRUE(metrics.timed_out);
  EXPECT_EQ(counter->steps, run_step_count(spec.clock) + 1);  // t = 0 and each step after it
  EXPECT_NEAR(metrics.duration, 0.5, 1e-9);
}

// Point 1: max_duration 1e17 overflowed a long and the run "failed after 0.00 s".
TEST(RunLimits, AClockNobodyCheckedIsRefusedNotOverflowed) {
  PipelineSpec spec = parse_pipeline(kIdleAgent, "idle.yaml", ".");
  spec.clock.max_duration = 1e17;
  Pipeline pipeline = idle_pipeline(spec, 0, std::make_shared<StepCounter>());
  EXPECT_THROW(run_pipeline(pipeline), std::invalid_argument);
}

// Point 2: a sensing source whose configure() does not check the limit is stopped by the host.
TEST(RunLimits, ASensingSourceDeliveringMoreThanTheLimitFailsTheRun) {
  const PipelineSpec spec = parse_pipeline(
      kIdleAgent + "clock: {max_duration: 1}\nlimits: {max_measurements: 250}\n", "idle.yaml", ".");
  Pipeline pipeline = idle_pipeline(spec, 100, std::make_shared<StepCounter>());
  try {
    run_pipeline(pipeline);
    FAIL() << "the flood went on";
  } catch (const PluginError& error) {
    EXPECT_THAT(error.what(), HasSubstr("sensing 'sensing' (flood) delivered 300 measurements by "
                                        "t = 0.02 s, more than limits.max_measurements (250)"));
  }
}

}  // namespace
}  // namespace foresight
