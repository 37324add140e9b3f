// A complete, valid pipeline: every key lands in the spec, defaults apply, paths are resolved.
#include "config/pipeline_spec.hpp"

#include <gtest/gtest.h>

#include "config/config_test_support.hpp"

namespace foresight {
namespace {

using config_testing::kMinimalPipeline;
using config_testing::TempDirectory;

const char* const kCompletePipeline = R"yaml(seed: 7
plugin_paths: [../myplugins, /opt/foresight/plugins]
clock: {mode: realtime, step: 0.02, max_duration: 30}
planning: {latency: measured, fixed_latency: 0.1, budget: 0.25}
world:
  layout:
    count: 4
    motion: trefoil
    speed: 3.0
    size: [0.4, 0.6, 0.8]
    shape: {trefoil_scale: 2.0}
    first_fraction: 0.3
    last_fraction: 0.7
    jitter: 0.1
    nominal_speed: 8.0
    nominal_acceleration: 12.0
    max_heading_deviation: 0.2
    first_id: 10
    agent: uav1
  obstacles:
    - id: 100
      size: [0.2, 0.2, 0.4]
      motion: sinusoid
      speed: 2.0
      anchor: [45, 0, 1]
      anchor_time: 4.0
      heading: [-1, 0, 0]
      phase: 0.5
      shape: {sinusoid_amplitude: 0.5, sinusoid_wavelength: 6.0}
    - {id: 101, motion: samples, file: data/truth.csv}
    - {id: 102, motion: expression, x: "40 - t", y: "0", z: "1 + 0.5*sin(t)"}
  static_boxes:
    - {center: [10, 0, 1], size: [1, 2, 4]}
sensing: {plugin: sim_mocap, rate: 100, sigma: [0.2, 0.2, 0.3]}
predictors:
  pof: {plugin: kf_cv, accel_noise_density: 2.0, library: lib/libmy_kf.so}
  baseline: {plugin: hold_last}
planners:
  straight: {plugin: direct, v_max: 10.0}
outputs:
  log: {plugin: run_log, directory: out}
comm: {delay: 0.05, delay_jitter: 0.01, drop_rate: 0.1, clock_offsets: [0.02, -0.01], range: 25}
agents:
  - name: uav0
    start: [0, 0, 1]
    goal: [90, 0, 1]
    radius: 0.2
    perception_range: 12.0
    grace_period: 0.5
    goal_tolerance: 0.3
    replan_period: 0.2
    predictor: pof
    planner: straight
  - {name: uav1, start: [0, 5, 1], goal: [90, 5, 1], predictor: baseline, planner: straight}
metrics: {lookaheads: [0.25, 1.5]}
)yaml";

class CompletePipeline : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_.write("data/truth.csv", "t,x,y,z\n0,0,0,0\n1,1,0,0\n");
    directory_.write("lib/libmy_kf.so", "");
    path_ = directory_.write("pipelines/../complete.yaml", kCompletePipeline);
    spec_ = load_pipeline(path_);
  }
  std::string in_directory(const std::string& relative) const {
    return (directory_.path() / relative).lexically_normal().string();
  }

  TempDirectory directory_;
  std::string path_;
  PipelineSpec spec_;
};

TEST_F(CompletePipeline, KeepsThePathAndItsDirectory) {
  EXPECT_EQ(spec_.path, path_);
  EXPECT_EQ(spec_.directory, in_directory(""));
}

TEST_F(CompletePipeline, TopLevelScalarsAndPluginPaths) {
  EXPECT_EQ(spec_.seed, 7u);
  ASSERT_EQ(spec_.plugin_paths.size(), 2u);
  EXPECT_EQ(spec_.plugin_paths[0], (directory_.path().parent_path() / "myplugins").string());
  EXPECT_EQ(spec_.plugin_paths[1], "/opt/foresight/plugins");
}

TEST_F(CompletePipeline, ClockPlanningCommMetrics) {
  EXPECT_EQ(spec_.clock.mode, ClockSpec::Mode::realtime);
  EXPECT_DOUBLE_EQ(spec_.clock.step, 0.02);
  EXPECT_DOUBLE_EQ(spec_.clock.max_duration, 30.0);
  EXPECT_EQ(spec_.planning.latency, PlanningSpec::Latency::measured);
  EXPECT_DOUBLE_EQ(spec_.planning.fixed_latency, 0.1);
  EXPECT_DOUBLE_EQ(spec_.planning.budget, 0.25);
  EXPECT_DOUBLE_EQ(spec_.comm.delay, 0.05);
  EXPECT_DOUBLE_EQ(spec_.comm.delay_jitter, 0.01);
  EXPECT_DOUBLE_EQ(spec_.comm.drop_rate, 0.1);
  EXPECT_EQ(spec_.comm.clock_offsets, (std::vector<double>{0.02, -0.01}));
  EXPECT_EQ(spec_.comm.range, std::optional<double>(25.0));
  EXPECT_EQ(spec_.metrics.lookaheads, (std::vector<double>{0.25, 1.5}));
}

TEST_F(CompletePipeline, Layout) {
  ASSERT_TRUE(spec_.world);
  ASSERT_TRUE(spec_.world->layout);
  EXPECT_EQ(spec_.world->where.line, 5);
  const CrossingLayoutSpec& layout = spec_.world->layout->layout;
  EXPECT_EQ(spec_.world->layout->agent, "uav1");
  EXPECT_EQ(layout.count, 4);
  EXPECT_EQ(layout.motion, MotionKind::trefoil);
  EXPECT_DOUBLE_EQ(layout.speed, 3.0);
  EXPECT_TRUE(layout.half_extent.isApprox(Vec3(0.2, 0.3, 0.4)));
  EXPECT_DOUBLE_EQ(layout.shape.trefoil_scale, 2.0);
  EXPECT_DOUBLE_EQ(layout.shape.sinusoid_amplitude, MotionShape().sinusoid_amplitude);
  EXPECT_DOUBLE_EQ(layout.first_fraction, 0.3);
  EXPECT_DOUBLE_EQ(layout.last_fraction, 0.7);
  EXPECT_DOUBLE_EQ(layout.jitter, 0.1);
  EXPECT_DOUBLE_EQ(layout.nominal_speed, 8.0);
  EXPECT_DOUBLE_EQ(layout.nominal_acceleration, 12.0);
  EXPECT_DOUBLE_EQ(layout.max_heading_deviation, 0.2);
  EXPECT_EQ(layout.first_id, 10);
}

TEST_F(CompletePipeline, ObstaclesAndStaticBoxes) {
  ASSERT_TRUE(spec_.world);
  ASSERT_EQ(spec_.world->obstacles.size(), 3u);
  const ObstacleSpec& wave = spec_.world->obstacles[0];
  EXPECT_EQ(wave.id, 100);
  EXPECT_EQ(wave.kind, MotionKind::sinusoid);
  EXPECT_TRUE(wave.half_extent.isApprox(Vec3(0.1, 0.1, 0.2)));
  EXPECT_DOUBLE_EQ(wave.speed, 2.0);
  EXPECT_TRUE(wave.anchor.isApprox(Vec3(45, 0, 1)));
  EXPECT_DOUBLE_EQ(wave.anchor_time, 4.0);
  EXPECT_TRUE(wave.heading.isApprox(Vec3(-1, 0, 0)));
  EXPECT_DOUBLE_EQ(wave.phase, 0.5);
  EXPECT_DOUBLE_EQ(wave.shape.sinusoid_amplitude, 0.5);
  EXPECT_DOUBLE_EQ(wave.shape.sinusoid_wavelength, 6.0);

  const ObstacleSpec& samples = spec_.world->obstacles[1];
  EXPECT_EQ(samples.kind, MotionKind::samples);
  EXPECT_EQ(samples.samples_file, in_directory("data/truth.csv"));
  EXPECT_TRUE(samples.half_extent.isApprox(ObstacleSpec().half_extent));

  const ObstacleSpec& expression = spec_.world->obstacles[2];
  EXPECT_EQ(expression.kind, MotionKind::expression);
  EXPECT_EQ(expression.expressions, (std::array<std::string, 3>{"40 - t", "0", "1 + 0.5*sin(t)"}));

  ASSERT_EQ(spec_.world->static_boxes.size(), 1u);
  EXPECT_TRUE(spec_.world->static_boxes[0].center.isApprox(Vec3(10, 0, 1)));
  EXPECT_TRUE(spec_.world->static_boxes[0].half_extent.isApprox(Vec3(0.5, 1, 2)));
}

TEST_F(CompletePipeline, InstancesKeepRawParamsWithTheirPlaces) {
  EXPECT_EQ(spec_.sensing.instance, "sensing");
  EXPECT_EQ(spec_.sensing.plugin, "sim_mocap");
  ASSERT_EQ(spec_.sensing.params.size(), 2u);
  const RawParam& rate = spec_.sensing.params.at("rate");
  EXPECT_FALSE(rate.is_list);
  EXPECT_EQ(rate.items, (std::vector<std::string>{"100"}));
  EXPECT_EQ(rate.where.file, path_);
  EXPECT_EQ(rate.where.line, 34);
  EXPECT_EQ(rate.where.column, 36);
  EXPECT_EQ(rate.where.key, "sensing.rate");
  const RawParam& sigma = spec_.sensing.params.at("sigma");
  EXPECT_TRUE(sigma.is_list);
  EXPECT_EQ(sigma.items, (std::vector<std::string>{"0.2", "0.2", "0.3"}));

  ASSERT_EQ(spec_.predictors.size(), 2u);
  EXPECT_EQ(spec_.predictors[0].instance, "pof");
  EXPECT_EQ(spec_.predictors[0].plugin, "kf_cv");
  EXPECT_EQ(spec_.predictors[0].library, in_directory("lib/libmy_kf.so"));
  EXPECT_EQ(spec_.predictors[0].params.count("library"), 0u);
  EXPECT_EQ(spec_.predictors[0].params.count("plugin"), 0u);
  EXPECT_EQ(spec_.predictors[0].where.key, "predictors.pof");
  EXPECT_EQ(spec_.predictors[0].where.line, 36);
  EXPECT_EQ(spec_.predictors[1].instance, "baseline");
  EXPECT_TRUE(spec_.predictors[1].library.empty());
  EXPECT_TRUE(spec_.predictors[1].params.empty());
  ASSERT_EQ(spec_.planners.size(), 1u);
  EXPECT_EQ(spec_.planners[0].params.at("v_max").items, (std::vector<std::string>{"10.0"}));
  ASSERT_EQ(spec_.outputs.size(), 1u);
  EXPECT_EQ(spec_.outputs[0].plugin, "run_log");
  EXPECT_EQ(spec_.outputs[0].where.key, "outputs.log");
}

TEST_F(CompletePipeline, Agents) {
  ASSERT_EQ(spec_.agents.size(), 2u);
  const AgentSpec& first = spec_.agents[0];
  EXPECT_EQ(first.name, "uav0");
  EXPECT_TRUE(first.start.isApprox(Vec3(0, 0, 1)));
  EXPECT_TRUE(first.goal.isApprox(Vec3(90, 0, 1)));
  EXPECT_DOUBLE_EQ(first.radius, 0.2);
  EXPECT_DOUBLE_EQ(first.perception_range, 12.0);
  EXPECT_DOUBLE_EQ(first.grace_period, 0.5);
  EXPECT_DOUBLE_EQ(first.goal_tolerance, 0.3);
  EXPECT_DOUBLE_EQ(first.replan_period, 0.2);
  EXPECT_EQ(first.predictor, "pof");
  EXPECT_EQ(first.planner, "straight");
  EXPECT_EQ(first.where.line, 44);
  EXPECT_EQ(first.where.key, "agents[0]");
  const AgentSpec& second = spec_.agents[1];
  EXPECT_EQ(second.name, "uav1");
  EXPECT_EQ(second.predictor, "baseline");
  EXPECT_DOUBLE_EQ(second.radius, AgentSpec().radius);
  EXPECT_EQ(second.where.key, "agents[1]");
}

TEST(MinimalPipeline, DefaultsApply) {
  const PipelineSpec spec = config_testing::parse(kMinimalPipeline);
  const PipelineSpec defaults;
  EXPECT_EQ(spec.path, config_testing::kTestFile);
  EXPECT_EQ(spec.directory, config_testing::kTestDirectory);
  EXPECT_EQ(spec.seed, defaults.seed);
  EXPECT_TRUE(spec.plugin_paths.empty());
  EXPECT_EQ(spec.clock.mode, ClockSpec::Mode::sim);
  EXPECT_DOUBLE_EQ(spec.clock.step, defaults.clock.step);
  EXPECT_DOUBLE_EQ(spec.clock.max_duration, defaults.clock.max_duration);
  EXPECT_EQ(spec.planning.latency, PlanningSpec::Latency::fixed);
  EXPECT_DOUBLE_EQ(spec.planning.fixed_latency, defaults.planning.fixed_latency);
  EXPECT_DOUBLE_EQ(spec.planning.budget, defaults.planning.budget);
  EXPECT_FALSE(spec.world);
  EXPECT_TRUE(spec.outputs.empty());
  EXPECT_DOUBLE_EQ(spec.comm.drop_rate, 0.0);
  EXPECT_TRUE(spec.comm.clock_offsets.empty());
  EXPECT_FALSE(spec.comm.range) << "every agent hears every broadcast";
  EXPECT_EQ(spec.metrics.lookaheads, defaults.metrics.lookaheads);
  ASSERT_EQ(spec.agents.size(), 1u);
  const AgentSpec agent_defaults;
  EXPECT_DOUBLE_EQ(spec.agents[0].radius, agent_defaults.radius);
  EXPECT_DOUBLE_EQ(spec.agents[0].perception_range, agent_defaults.perception_range);
  EXPECT_DOUBLE_EQ(spec.agents[0].grace_period, agent_defaults.grace_period);
  EXPECT_DOUBLE_EQ(spec.agents[0].goal_tolerance, agent_defaults.goal_tolerance);
  EXPECT_DOUBLE_EQ(spec.agents[0].replan_period, agent_defaults.replan_period);
}

TEST(MinimalPipeline, NoFinalApproachUnlessItsLimitsAreGiven) {
  EXPECT_FALSE(config_testing::parse(kMinimalPipeline).planning.final_approach);
  const PipelineSpec spec = config_testing::parse(
      kMinimalPipeline +
      "planning: {final_approach: {v_max: [1, 1, 0.5], a_max: [2, 2, 1], j_max: [5, 5, 4]}}\n");
  ASSERT_TRUE(spec.planning.final_approach);
  EXPECT_EQ(spec.planning.final_approach->max_axis_velocity, Vec3(1, 1, 0.5));
  EXPECT_EQ(spec.planning.final_approach->max_axis_acceleration, Vec3(2, 2, 1));
  EXPECT_EQ(spec.planning.final_approach->max_axis_jerk, Vec3(5, 5, 4));
}

TEST(MinimalPipeline, LayoutDefaultsToTheFirstAgent) {
  const PipelineSpec spec =
      config_testing::parse(kMinimalPipeline + "world: {layout: {count: 2}}\n");
  ASSERT_TRUE(spec.world && spec.world->layout);
  EXPECT_EQ(spec.world->layout->agent, "uav0");
  EXPECT_EQ(spec.world->layout->layout.count, 2);
  EXPECT_EQ(spec.world->layout->layout.motion, CrossingLayoutSpec().motion);
  EXPECT_TRUE(spec.world->obstacles.empty());
}

TEST(MinimalPipeline, RelativeDirectoryIsMadeAbsolute) {
  const PipelineSpec spec =
      parse_pipeline(kMinimalPipeline + "plugin_paths: [p]\n", "x.yaml", "rel");
  EXPECT_EQ(spec.directory, (std::filesystem::current_path() / "rel").string());
  ASSERT_EQ(spec.plugin_paths.size(), 1u);
  EXPECT_EQ(spec.plugin_paths[0], (std::filesystem::current_path() / "rel" / "p").string());
}

TEST(MinimalPipeline, QuotedNumbersAndAnchorsAreRead) {
  const PipelineSpec spec = config_testing::parse(kMinimalPipeline +
                                                  "clock: {step: \"0.5\", max_duration: &d 20}\n"
                                                  "planning: {budget: *d}\n");
  EXPECT_DOUBLE_EQ(spec.clock.step, 0.5);
  EXPECT_DOUBLE_EQ(spec.planning.budget, 20.0);
}

}  // namespace
}  // namespace foresight
