// Pipelines end to end, in process: the built-in plugins loaded through the loader, a run through
// the run loop, the run log written; determinism; paired seeds; the host's side of the commit.
#include "runtime/pipeline.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/filesystem.hpp>
#include <chrono>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "config/pipeline_spec.hpp"
#include "loader/boundary.hpp"
#include "loader/plugin_registry.hpp"
#include "runtime/run_loop.hpp"
#include "world/world.hpp"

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

  /// What building `spec` throws, or nothing when it builds (the test then fails on it).
  std::optional<ConfigError> refusal(const PipelineSpec& spec) {
    RunOptions options;
    options.output_directory = (scratch_ / "refused").string();
    try {
      build_pipeline(spec, registry_, options);
    } catch (const ConfigError& error) {
      return error;
    }
    return std::nullopt;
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

  /// A one-agent pipeline flying 10 m with `planner` from the fixture libraries.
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

/// Two MADER agents swapping ends of a 10 m line head-on, with `comm` as given.
PipelineSpec head_on_swap(const std::string& comm, const std::string& directory) {
  const std::string text =
      "clock: {step: 0.01, max_duration: 20}\n"
      "world: {obstacles: [{id: 9, motion: expression, x: \"50\", y: \"50\", z: \"1\"}]}\n"
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {m: {plugin: mader}}\n"
      "comm: " +
      comm +
      "\n"
      "agents:\n"
      "  - {name: uav0, start: [0, 0, 1], goal: [10, 0, 1], predictor: pof, planner: m}\n"
      "  - {name: uav1, start: [10, 0, 1], goal: [0, 0, 1], predictor: pof, planner: m}\n";
  return parse_pipeline(text, "inline.yaml", directory);
}

// Issue 20: a broadcast reaches the agents within comm.range only; what an agent does not hear
// of, it does not avoid.
TEST_F(PipelineTest, AgentsOutOfCommRangeDoNotKnowEachOthersPlans) {
  const RunMetrics all_to_all = run(head_on_swap("{}", scratch_.string()), 1, "all");
  const RunMetrics within_reach = run(head_on_swap("{range: 50}", scratch_.string()), 1, "50");
  const RunMetrics deaf = run(head_on_swap("{range: 0.2}", scratch_.string()), 1, "deaf");
  EXPECT_TRUE(all_to_all.agents[0].reached_goal && all_to_all.agents[1].reached_goal);
  EXPECT_EQ(all_to_all.agents[0].agent_collisions, 0);
  EXPECT_EQ(read("all/run.csv"), read("50/run.csv")) << "every agent within range: all-to-all";
  EXPECT_GT(deaf.agents[0].agent_collisions, 0) << "they fly into each other unawares";
  EXPECT_LT(deaf.agents[0].min_agent_separation, 0.3);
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

TEST_F(PipelineTest, RandomMotionsAreANewWorldEverySeedAndTheSameBytesOnTheSameSeed) {
  PipelineSpec spec =
      load_pipeline(std::string(FORESIGHT_SOURCE_DIR) + "/configs/scenarios/paper_crossing.yaml");
  set_layout_motion(*spec.world, "random_fourier");
  spec.world->layout->layout.speed = 3.0;
  spec.clock.max_duration = 2.0;
  PluginInstanceSpec log;
  log.instance = "log";
  log.plugin = "run_log";
  spec.outputs.push_back(log);
  run(spec, 1, "first");
  run(spec, 1, "again");
  run(spec, 2, "other");
  ASSERT_FALSE(read("first/run.csv").empty());
  EXPECT_EQ(read("first/run.csv"), read("again/run.csv"));
  EXPECT_EQ(read("first/summary.json"), read("again/summary.json"));
  EXPECT_NE(rows_of("first/run.csv", "obstacle"), rows_of("other/run.csv", "obstacle"));
  // Not only placed elsewhere: each obstacle of each seed flies a path of its own.
  RunOptions options;
  options.output_directory = (scratch_ / "worlds").string();
  options.seed = 1;
  Pipeline one = build_pipeline(spec, registry_, options);
  options.seed = 2;
  Pipeline two = build_pipeline(spec, registry_, options);
  ASSERT_EQ(one.world->obstacle_count(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const Vec3 v1 = one.world->obstacle(i, 6.0).velocity;
    EXPECT_NE(v1, two.world->obstacle(i, 6.0).velocity) << "obstacle " << i;
    if (i > 0) {
      EXPECT_NE(v1, one.world->obstacle(i - 1, 6.0).velocity) << "obstacle " << i;
    }
  }
  one.cleanup();
  two.cleanup();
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

#if defined(__SANITIZE_ADDRESS__)
// Under the sanitizers every config flies its first 10 s only (swarm_32.yaml's 60 s took 346 s of
// the pass, and the test 75 s with every other config whole): enough for every plugin's code
// paths, with tracks and replans; the whole flight is the normal pass's.
constexpr double kSecondsFlown = 10.0;
#else
constexpr double kSecondsFlown = std::numeric_limits<double>::infinity();
#endif

TEST_F(PipelineTest, EveryShippedConfigRuns) {
  std::vector<fs::path> configs;
  for (const char* folder : {"configs", "configs/scenarios"})
    for (const auto& entry : fs::directory_iterator(fs::path(FORESIGHT_SOURCE_DIR) / folder))
      if (entry.path().extension() == ".yaml") configs.push_back(entry.path());
  ASSERT_GE(configs.size(), 3u);
  for (const fs::path& config : configs) {
    SCOPED_TRACE(config.string());
    PipelineSpec spec = load_pipeline(config.string());
    spec.clock.max_duration = std::min(spec.clock.max_duration, kSecondsFlown);
    const RunMetrics metrics = run(spec, 1, config.stem().string());
    EXPECT_FALSE(metrics.agents.empty());
    EXPECT_GT(metrics.tracking.tracks_created, 0u);
  }
}

/// A one-agent pipeline of 2 s with one expression obstacle (x given) and `sensing` options.
PipelineSpec with_expression(const std::string& x, const std::string& sensing,
                             const std::string& directory) {
  const std::string text =
      "clock: {step: 0.01, max_duration: 2}\n"
      "world:\n"
      "  obstacles:\n"
      "    - id: 7\n"
      "      motion: expression\n"
      "      x: \"" +
      x +
      "\"\n"
      "      y: \"0\"\n"
      "      z: \"1\"\n"
      "sensing: {plugin: sim_mocap" +
      sensing +
      "}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {p: {plugin: direct}}\n"
      "agents:\n  - {name: uav0, start: [0, 0, 1], goal: [10, 0, 1], predictor: pof, planner: p}\n";
  return parse_pipeline(text, "inline.yaml", directory);
}

// Issue 15: a world the run cannot evaluate is refused at validation, at the obstacle's key.
TEST_F(PipelineTest, AWorldThatLeavesItsDomainDuringTheRunIsRefusedAtItsKey) {
  const auto error = refusal(with_expression("40+sqrt(1-t)", "", scratch_.string()));
  ASSERT_TRUE(error) << "the world was not checked over the run";
  ASSERT_EQ(error->diagnostics().size(), 1u) << error->what();
  const Diagnostic& problem = error->diagnostics()[0];
  EXPECT_EQ(problem.where.key, "world.obstacles[0].x");
  EXPECT_EQ(problem.where.line, 6);
  // The check evaluates positions: sqrt(1 - t) is 0 at t = 1 and undefined from the next step on.
  EXPECT_THAT(problem.message,
              HasSubstr("the world cannot be evaluated at t = 1.01 s of the run (obstacle 7)"));
  EXPECT_THAT(problem.message, HasSubstr("position"));
}

// Issue 15, point 3: `speed: 1e308` was "internal error: RunMetricsRecorder: ... non-finite
// position", without a key. A failure the validation's check misses (sqrt(|t - 0.505| - 0.001)
// is undefined only between the step instants 0.50 and 0.51, where sim_mocap at 1 kHz measures)
// ends the run naming the key, though the plugin that asked is the one that failed.
TEST_F(PipelineTest, AWorldFailureDuringTheRunNamesTheKeyNotThePlugin) {
  const PipelineSpec spec =
      with_expression("sqrt(abs(t - 0.505) - 0.001)", ", rate: 1000", scratch_.string());
  try {
    run(spec, 1, "failing");
    FAIL() << "the run went on with an undefined world";
  } catch (const RunError& error) {
    EXPECT_THAT(error.what(), HasSubstr("inline.yaml:6:"));
    // The velocity's five-point stencil reaches the gap from t = 0.503 s on.
    EXPECT_THAT(error.what(), HasSubstr("world.obstacles[0].x: the world cannot be evaluated at "
                                        "t = 0.503 s of the run (obstacle 7)"));
    EXPECT_THAT(error.what(), HasSubstr("\"sqrt(abs(t - 0.505) - 0.001)\" is not finite"));
  }
}

// Issue 15, point 3: an obstacle at 1e200 m/s never let a run finish (the contact scan halved
// every step's interval 2^23 times).
TEST_F(PipelineTest, AnObstacleAt1e200MetresASecondDoesNotStopTheRun) {
  // Within the world's coordinates (+-1e6 m), crossing the agent's route back and forth.
  const RunMetrics metrics =
      run(with_expression("1e6*sin(1e194*t)", "", scratch_.string()), 1, "fast");
  EXPECT_FALSE(metrics.agents.empty());
}

// A motion far outside the coordinates the file may write made the forecast RMSE inf.
TEST_F(PipelineTest, AWorldThatLeavesTheCoordinateRangeIsRefusedAtItsKey) {
  const auto error = refusal(with_expression("1e300*t*t*t", "", scratch_.string()));
  ASSERT_TRUE(error) << "a motion reaching 1e300 m was not refused";
  ASSERT_EQ(error->diagnostics().size(), 1u) << error->what();
  const Diagnostic& problem = error->diagnostics()[0];
  EXPECT_EQ(problem.where.key, "world.obstacles[0].x");
  EXPECT_EQ(problem.where.line, 6);
  EXPECT_THAT(problem.message, HasSubstr("(obstacle 7): the position's x = 1e+294 m at t = 0.01"));
  EXPECT_THAT(problem.message, HasSubstr("outside the world (each coordinate within +-1000000 m)"));
}

// Issue 15, point 2: a sensing rate of 1e308 filled memory; it is refused at the sensing key.
TEST_F(PipelineTest, ASensingRateBeyondItsRangeIsRefusedAtTheKey) {
  const auto error = refusal(with_expression("t", ", rate: 1e308", scratch_.string()));
  ASSERT_TRUE(error) << "the rate was not checked";
  EXPECT_THAT(error->what(), HasSubstr("inline.yaml:9:"));
  EXPECT_THAT(error->what(), HasSubstr("sensing.rate"));
  EXPECT_THAT(error->what(), HasSubstr("expected real in (0, 10000] (Hz)"));
}

// Issue 15, point 4: the documented maximum layout.count validated, then wrote gigabytes.
TEST_F(PipelineTest, TheDocumentedMostObstaclesAreRefusedForWhatTheyWouldCost) {
  PipelineSpec spec = load_pipeline(kConfigs + "/short_crossing.yaml");
  spec.world->layout->layout.count = 100000;
  const auto error = refusal(spec);
  ASSERT_TRUE(error) << "100000 obstacles were not refused";
  EXPECT_THAT(error->what(), HasSubstr("short_crossing.yaml:7:"));
  EXPECT_THAT(error->what(), HasSubstr("more than limits.max_measurements"));
  EXPECT_THAT(error->what(), HasSubstr("short_crossing.yaml:13:"));
  EXPECT_THAT(error->what(), HasSubstr("more than limits.max_output_bytes"));
}

/// A one-agent run toward a far goal among `world` and with these plugins (sensing, predictor,
/// planner), logged by a run_log.
PipelineSpec failing_spec(const fs::path& scratch, const std::string& world,
                          const std::string& sensing, const std::string& predictor,
                          double max_duration = 12.0) {
  const std::string text = "clock: {step: 0.01, max_duration: " + std::to_string(max_duration) +
                           "}\n" + world + "sensing: {" + sensing +
                           "}\n"
                           "predictors:\n  pof: {" +
                           predictor +
                           "}\n"
                           "planners:\n  p: {plugin: direct, v_max: 2.0}\n"
                           "outputs:\n  log: {plugin: run_log}\n"
                           "agents:\n  - {name: uav0, start: [0, 0, 1], goal: [100, 0, 1], "
                           "predictor: pof, planner: p}\n";
  return parse_pipeline(text, "failing.yaml", scratch.string());
}

/// The times of the agent rows of a run.csv.
std::vector<double> agent_times(const std::vector<std::string>& rows) {
  std::vector<double> times;
  for (const std::string& row : rows) times.push_back(std::stod(row.substr(row.find(',') + 1)));
  return times;
}

TEST_F(PipelineTest, AWorldThatFailsPartWayKeepsEveryRowAndTheSummarySaysWhy) {
  // The motion is undefined only for t in (9.994, 9.996), between two step instants, so the
  // validation's check on the step grid passes; sim_mocap at 1 kHz measures there, at 9.995 s,
  // in the step at t = 10 s. The world fails after 1000 steps of rows, all still in the run log's
  // buffer (it writes in blocks of 1 MiB).
  const PipelineSpec spec = failing_spec(
      scratch_,
      "world:\n  obstacles:\n    - {id: 7, motion: expression, x: \"40+sqrt(abs(t-9.995)-0.001)\", "
      "y: \"3\", z: \"1\"}\n",
      "plugin: sim_mocap, rate: 1000, noise: none", "plugin: kf_cv");
  EXPECT_THROW(run(spec, 1, "world_fails"), RunError);
  const std::vector<double> times = agent_times(rows_of("world_fails/run.csv", "agent"));
  ASSERT_EQ(times.size(), 1000u) << "a row per step from t = 0 to the failure";
  EXPECT_NEAR(times.back(), 9.99, 1e-9);
  const auto summary = nlohmann::json::parse(read("world_fails/summary.json"));
  EXPECT_EQ(summary["completed"], false);
  EXPECT_EQ(summary["success"], false);
  EXPECT_THAT(summary["failure"].get<std::string>(),
              HasSubstr("world.obstacles[0].x: the world cannot be evaluated at t = 9.995 s"));
  EXPECT_THAT(summary["failure"].get<std::string>(), HasSubstr("40+sqrt(abs(t-9.995)-0.001)"));
  EXPECT_NEAR(summary["duration"].get<double>(), 9.99, 1e-9) << "the last step completed";
}

TEST_F(PipelineTest, APluginThatThrowsPartWayKeepsEveryRowAndTheSummarySaysWhy) {
  const PipelineSpec spec =
      failing_spec(scratch_, "", "plugin: throwing_sensing, fail_at: 3.0", "plugin: kf_cv");
  EXPECT_THROW(run(spec, 1, "sensing_fails"), PluginError);
  const std::vector<double> times = agent_times(rows_of("sensing_fails/run.csv", "agent"));
  ASSERT_EQ(times.size(), 300u);
  EXPECT_NEAR(times.back(), 2.99, 1e-9);
  const auto summary = nlohmann::json::parse(read("sensing_fails/summary.json"));
  EXPECT_EQ(summary["completed"], false);
  EXPECT_THAT(summary["failure"].get<std::string>(),
              HasSubstr("sensing 'sensing' (throwing_sensing) failed in poll(): the "
                        "motion-capture link dropped"));
  EXPECT_TRUE(fs::exists(scratch_ / "sensing_fails/timing.json"));
}

TEST_F(PipelineTest, ACompletedRunsSummarySaysItCompleted) {
  run(load_pipeline(kConfigs + "/short_crossing.yaml"), 2, "completed");
  const auto summary = nlohmann::json::parse(read("completed/summary.json"));
  EXPECT_EQ(summary["completed"], true);
  EXPECT_TRUE(summary["failure"].is_null());
}

TEST_F(PipelineTest, ALibraryWithoutTheNamedPluginIsAConfigurationErrorNamingWhatItHolds) {
  const std::string mader = std::string(FORESIGHT_PLUGIN_BUILD_DIR) + "/libforesight_mader.so";
  try {
    run(failing_spec(scratch_, "", "plugin: sim_mocap", "plugin: kf_cv, library: " + mader), 1,
        "wrong_library");
    FAIL() << "the built-in kf_cv was used in place of the named library's";
  } catch (const ConfigError& error) {
    EXPECT_THAT(error.what(), HasSubstr("predictors.pof.library"));
    EXPECT_THAT(error.what(), HasSubstr("holds no plugin 'kf_cv'"));
    EXPECT_THAT(error.what(), HasSubstr(mader));
    EXPECT_THAT(error.what(), HasSubstr("mader (planner), rmader (planner)"));
  }
}

TEST_F(PipelineTest, ALibraryThatIsADirectoryIsSaidToBeOne) {
  try {
    run(failing_spec(scratch_, "", "plugin: sim_mocap",
                     "plugin: kf_cv, library: " FORESIGHT_PIPELINE_FIXTURES),
        1, "directory_library");
    FAIL() << "a directory was taken for a library";
  } catch (const ConfigError& error) {
    EXPECT_THAT(error.what(), HasSubstr("predictors.pof.library"));
    EXPECT_THAT(error.what(), HasSubstr("is a directory"));
  }
}

TEST_F(PipelineTest, ASlowMachineDoesNotChangeASimulatedRunWithFixedLatency) {
  // The planner needs 10 s of wall time a plan (an injected slow clock) or almost none; the
  // pipeline keeps the default 0.5 s budget. On the simulated clock with fixed latency plan()
  // gets no wall-clock deadline, so both runs are the same.
  const RunMetrics slow =
      run(with_planner("slow_machine_planner, seconds_per_plan: 10"), 1, "slow");
  const RunMetrics fast =
      run(with_planner("slow_machine_planner, seconds_per_plan: 1e-9"), 1, "fast");
  EXPECT_GT(slow.agents[0].replans, 5);
  EXPECT_EQ(slow.agents[0].replan_failures, 0) << "the wall-clock budget cut a simulated run short";
  EXPECT_EQ(slow.agents[0].commits, fast.agents[0].commits);
  EXPECT_EQ(read("slow/run.csv"), read("fast/run.csv"));
  // Asked for explicitly, the budget applies, and the slow machine runs out of it.
  PipelineSpec asked = with_planner("slow_machine_planner, seconds_per_plan: 10");
  asked.planning.budget_in_sim = true;
  const RunMetrics bound = run(asked, 1, "bound");
  EXPECT_EQ(bound.agents[0].replan_failures, bound.agents[0].replans);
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
