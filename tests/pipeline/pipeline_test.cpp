// Pipelines end to end, in process: the built-in plugins loaded through the loader, a run through
// the run loop, the run log written; determinism; paired seeds; the host's side of the commit.
#include "runtime/pipeline.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <boost/filesystem.hpp>
#include <chrono>
#include <fstream>
#include <sstream>

#include "config/pipeline_spec.hpp"
#include "loader/plugin_registry.hpp"
#include "runtime/run_loop.hpp"

namespace foresight {
namespace {

namespace fs = boost::filesystem;
using ::testing::HasSubstr;

const std::string kConfigs = std::string(FORESIGHT_SOURCE_DIR) + "/tests/pipeline/configs";

class PipelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = fs::temp_directory_path() / fs::unique_path("foresight-pipeline-%%%%-%%%%");
    fs::create_directories(scratch_);
    registry_.scan(plugin_search_path({FORESIGHT_PIPELINE_FIXTURES}));
  }
  void TearDown() override { fs::remove_all(scratch_); }

  /// Runs `spec`; `observer`, when given, is added to the pipeline's outputs.
  RunMetrics run(const PipelineSpec& spec, std::uint64_t seed, const std::string& out,
                 std::shared_ptr<Output> observer = nullptr) {
    RunOptions options;
    options.seed = seed;
    options.output_directory = (scratch_ / out).string();
    Pipeline pipeline = build_pipeline(spec, registry_, options);
    if (observer) pipeline.outputs.push_back({"test observer", nullptr, observer});
    return run_pipeline(pipeline);
  }

  std::string read(const std::string& relative) const {
    std::ifstream in((scratch_ / relative).string(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  /// The rows of run.csv whose record is `record`.
  std::vector<std::string> rows_of(const std::string& relative, const std::string& record) const {
    std::vector<std::string> rows;
    std::istringstream lines(read(relative));
    for (std::string line; std::getline(lines, line);)
      if (line.rfind(record + ",", 0) == 0) rows.push_back(line);
    return rows;
  }

  /// A one-agent pipeline flying 10 m with `planner` from the fixture library.
  PipelineSpec with_planner(const std::string& planner) const {
    const std::string text =
        "clock: {step: 0.01, max_duration: 2}\n"
        "world:\n  layout: {count: 1, motion: straight, speed: 1.0}\n"
        "sensing: {plugin: sim_mocap}\n"
        "predictors:\n  pof: {plugin: kf_cv}\n"
        "planners:\n  p: {plugin: " +
        planner +
        "}\n"
        "agents:\n  - {name: uav0, start: [0, 0, 1], goal: [10, 0, 1], predictor: pof, planner: "
        "p}\n";
    return parse_pipeline(text, "inline.yaml", scratch_.string());
  }

  fs::path scratch_;
  PluginRegistry registry_;
};

TEST_F(PipelineTest, DefaultScenarioFliesToTheGoalWithForecasts) {
  const PipelineSpec spec =
      load_pipeline(std::string(FORESIGHT_SOURCE_DIR) + "/configs/default.yaml");
  const RunMetrics metrics = run(spec, 1, "default");
  ASSERT_EQ(metrics.agents.size(), 1u);
  const AgentMetrics& agent = metrics.agents[0];
  EXPECT_TRUE(agent.reached_goal);
  EXPECT_FALSE(metrics.timed_out);
  EXPECT_GT(agent.navigation_duration, 9.0);  // 90 m at v_max 10 m/s cannot take less
  EXPECT_NEAR(agent.mean_velocity, agent.path_length / agent.navigation_duration, 1e-9);
  EXPECT_GE(agent.path_length, 90.0 - 2 * 0.15);
  EXPECT_GT(agent.replans, 10);
  // MADER keeps its committed plan when a replan finds nothing; some replans among crossing
  // obstacles do, but most must succeed for the agent to cruise.
  EXPECT_LT(agent.replan_failures, agent.replans / 4);
  EXPECT_GE(metrics.tracking.tracks_created, 5u)
      << "every obstacle crosses the route, so each is perceived";
  ASSERT_FALSE(metrics.forecast.samples.empty());
  EXPECT_GT(metrics.forecast.samples[0], 0u);
  EXPECT_TRUE(std::isfinite(metrics.forecast.rmse[0]));
  EXPECT_FALSE(read("default/run.csv").empty());
  // Every measurement the perception gate let through reached a track (kf_cv starts a filter from
  // each), so each has its estimate row.
  EXPECT_EQ(rows_of("default/run.csv", "estimate").size(), metrics.tracking.measurements);
  EXPECT_THAT(read("default/summary.json"), HasSubstr("\"seed\": 1"));
}

TEST_F(PipelineTest, SameSeedGivesByteIdenticalRunLogAndAnotherSeedDiffers) {
  const PipelineSpec spec = load_pipeline(kConfigs + "/short_crossing.yaml");
  run(spec, 5, "first");
  run(spec, 5, "second");
  run(spec, 6, "other");
  ASSERT_FALSE(read("first/run.csv").empty());
  EXPECT_EQ(read("first/run.csv"), read("second/run.csv"));
  EXPECT_EQ(read("first/summary.json"), read("second/summary.json"));
  EXPECT_NE(read("first/run.csv"), read("other/run.csv"));
}

TEST_F(PipelineTest, PairedSeedsGiveEveryAlgorithmTheSameObstaclesAndNoise) {
  PipelineSpec pof = load_pipeline(kConfigs + "/short_crossing.yaml");
  PipelineSpec baseline = pof;
  baseline.predictors[0].plugin = "hold_last";
  run(pof, 9, "pof");
  run(baseline, 9, "baseline");
  const auto measured = rows_of("pof/run.csv", "measurement");
  ASSERT_FALSE(measured.empty());
  EXPECT_EQ(measured, rows_of("baseline/run.csv", "measurement"));
  EXPECT_EQ(rows_of("pof/run.csv", "obstacle"), rows_of("baseline/run.csv", "obstacle"));
  EXPECT_NE(rows_of("pof/run.csv", "forecast"), rows_of("baseline/run.csv", "forecast"));
}

TEST_F(PipelineTest, ReplayedMeasurementsAreTrackedWithoutAWorld) {
  const RunMetrics metrics = run(load_pipeline(kConfigs + "/replay.yaml"), 1, "replay");
  EXPECT_EQ(metrics.tracking.tracks_created, 1u);
  EXPECT_GT(metrics.tracking.accepted, 50u);
  EXPECT_TRUE(metrics.agents[0].reached_goal);
  EXPECT_TRUE(metrics.forecast.samples.empty() || metrics.forecast.samples[0] == 0u)
      << "without a world there is no truth to score forecasts against";
}

TEST_F(PipelineTest, OracleRefusesReplayedData) {
  try {
    run(load_pipeline(kConfigs + "/replay_with_oracle.yaml"), 1, "oracle");
    FAIL() << "the oracle ran without a world";
  } catch (const ConfigError& error) {
    EXPECT_THAT(error.what(), HasSubstr("replay_with_oracle.yaml:4"));
    EXPECT_THAT(error.what(), HasSubstr("predictors.truth"));
    EXPECT_THAT(error.what(), HasSubstr("simulated world"));
  }
}

TEST_F(PipelineTest, UnknownPluginAndBadParameterNameFileLineKeyAndSuggestion) {
  try {
    run(load_pipeline(kConfigs + "/typo_plugin.yaml"), 1, "typo");
    FAIL() << "a pipeline with a misspelt plugin ran";
  } catch (const ConfigError& error) {
    ASSERT_EQ(error.diagnostics().size(), 2u) << error.what();
    EXPECT_THAT(error.what(), HasSubstr("typo_plugin.yaml:5"));
    EXPECT_THAT(error.what(), HasSubstr("predictors.pof.plugin"));
    EXPECT_THAT(error.what(), HasSubstr("did you mean 'kf_cv'?"));
    EXPECT_THAT(error.what(), HasSubstr("typo_plugin.yaml:6"));
    EXPECT_THAT(error.what(), HasSubstr("predictors.hold.horizn"));
    EXPECT_THAT(error.what(), HasSubstr("did you mean 'horizon'?"));
  }
}

/// Keeps every plan record the host emits.
class PlanRecorder final : public Output {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  void on_plan(const PlanRecord& plan) override { plans.push_back(plan); }
  std::vector<PlanRecord> plans;
};

TEST_F(PipelineTest, RealTimeClockNeverRunsAheadOfTheWallClock) {
  PipelineSpec spec = with_planner("direct");
  spec.clock.mode = ClockSpec::Mode::realtime;
  spec.clock.max_duration = 0.3;
  spec.planning.latency = PlanningSpec::Latency::measured;
  const auto start = std::chrono::steady_clock::now();
  const RunMetrics metrics = run(spec, 1, "realtime");
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // A lower bound only: sleeping never ends early, whatever the machine's load.
  EXPECT_GE(wall, metrics.duration);
  EXPECT_NEAR(metrics.duration, 0.3, 1e-9);
  EXPECT_EQ(metrics.agents[0].replan_failures, 0) << "a microsecond plan was refused as late";
  EXPECT_GT(metrics.agents[0].commits, 0);
}

TEST_F(PipelineTest, EveryShippedConfigRuns) {
  std::vector<fs::path> configs;
  for (const char* folder : {"configs", "configs/scenarios"})
    for (const auto& entry : fs::directory_iterator(fs::path(FORESIGHT_SOURCE_DIR) / folder))
      if (entry.path().extension() == ".yaml") configs.push_back(entry.path());
  ASSERT_GE(configs.size(), 3u);
  for (const fs::path& config : configs) {
    SCOPED_TRACE(config.string());
    const RunMetrics metrics = run(load_pipeline(config.string()), 1, config.stem().string());
    EXPECT_FALSE(metrics.agents.empty());
    EXPECT_GT(metrics.tracking.tracks_created, 0u);
  }
}

struct Misbehaviour {
  const char* planner;
  const char* reason;
  friend void PrintTo(const Misbehaviour& m, std::ostream* out) { *out << m.planner; }
};

class HostRefusesTest : public PipelineTest, public ::testing::WithParamInterface<Misbehaviour> {};

TEST_P(HostRefusesTest, TheCommittedTrajectoryStaysAndEveryReplanCountsAsFailed) {
  auto recorder = std::make_shared<PlanRecorder>();
  const RunMetrics metrics = run(with_planner(GetParam().planner), 1, GetParam().planner, recorder);
  const AgentMetrics& agent = metrics.agents[0];
  EXPECT_GT(agent.replans, 5);
  EXPECT_EQ(agent.replan_failures, agent.replans);
  EXPECT_EQ(agent.commits, 0);
  EXPECT_DOUBLE_EQ(agent.path_length, 0.0) << "the agent moved on a refused candidate";
  EXPECT_TRUE(metrics.timed_out);
  ASSERT_EQ(recorder->plans.size(), static_cast<std::size_t>(agent.replans));
  for (const PlanRecord& plan : recorder->plans) {
    EXPECT_FALSE(plan.committed);
    EXPECT_THAT(plan.reason, HasSubstr(GetParam().reason));
  }
}

INSTANTIATE_TEST_SUITE_P(Misbehaving, HostRefusesTest,
                         ::testing::Values(Misbehaviour{"teleporting_planner", "discontinuous"},
                                           Misbehaviour{"late_planner", "late"},
                                           Misbehaviour{"second_thoughts_planner",
                                                        "changed its mind"},
                                           Misbehaviour{"throwing_planner", "solver exploded"}),
                         [](const auto& test) { return std::string(test.param.planner); });

}  // namespace
}  // namespace foresight
