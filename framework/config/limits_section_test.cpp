// The bounds on the work of a run (issue 15): every value the host reads has a range, and the
// products of several (the step count, the contact pairs) are checked against `limits:`, each
// refusal naming the file, line, key and the limit.
#include <gtest/gtest.h>

#include <string>

#include "config/config_test_support.hpp"
#include "config/pipeline_spec.hpp"

namespace foresight {
namespace {

using config_testing::all_messages;
using config_testing::diagnostics_of;
using config_testing::expect_only_diagnostic;
using config_testing::kMinimalPipeline;
using config_testing::parse;
using config_testing::TempDirectory;

constexpr int kFirstAddedLine = 6;  // kMinimalPipeline has 5 lines

TEST(Limits, DefaultsAreTheSdksAndTheMainJobIsFarBelowThem) {
  const PipelineSpec spec = parse(kMinimalPipeline);
  EXPECT_EQ(spec.limits.max_steps, RunLimits().max_steps);
  EXPECT_EQ(spec.limits.max_output_bytes, RunLimits().max_output_bytes);
  EXPECT_EQ(run_step_count(spec.clock), 6000);
  const RunBounds bounds = run_bounds(spec);
  EXPECT_EQ(bounds.steps, 6000);
  EXPECT_EQ(bounds.agents, 1);
  EXPECT_DOUBLE_EQ(bounds.duration, 60.0);
  EXPECT_DOUBLE_EQ(bounds.step, 0.01);
}

TEST(Limits, AreSettings) {
  const PipelineSpec spec = parse(kMinimalPipeline +
                                  "limits: {max_steps: 100, max_pair_steps: 7, max_measurements: "
                                  "8, max_forecast_samples: 9, max_output_bytes: 10}\n"
                                  "clock: {max_duration: 1}\n");
  EXPECT_EQ(spec.limits.max_steps, 100);
  EXPECT_EQ(spec.limits.max_measurements, 8);
  EXPECT_EQ(spec.limits.max_forecast_samples, 9);
  EXPECT_EQ(spec.limits.max_output_bytes, 10);
  EXPECT_EQ(run_bounds(spec).limits.max_pair_steps, 7);
}

TEST(Limits, AreWholeNumbersOfAtLeastOne) {
  expect_only_diagnostic(kMinimalPipeline + "limits: {max_steps: 0}\n", "limits.max_steps",
                         kFirstAddedLine,
                         {"out of range: expected integer in [1, 1000000000000000], got 0"});
  expect_only_diagnostic(kMinimalPipeline + "limits: {max_stepz: 3}\n", "limits.max_stepz",
                         kFirstAddedLine, {"unknown key 'max_stepz' (did you mean 'max_steps'?)"});
}

// Point 1: clock.max_duration 1e17 overflowed the run loop's step count ("FAILURE after 0.00 s").
TEST(Limits, TheStepCountIsCheckedAgainstMaxSteps) {
  expect_only_diagnostic(kMinimalPipeline + "clock: {max_duration: 1e7, step: 0.01}\n",
                         "clock.max_duration", kFirstAddedLine,
                         {"a run of 1e+07 s in steps of 0.01 s has 1000000000 steps",
                          "more than limits.max_steps (10000000)", "or raise the limit"});
  expect_only_diagnostic(kMinimalPipeline + "clock: {max_duration: 1e17}\n", "clock.max_duration",
                         kFirstAddedLine, {"out of range: expected real in (0, 10000000] (s)"});
  expect_only_diagnostic(
      kMinimalPipeline + "clock: {max_duration: 20}\nlimits: {max_steps: 1999}\n",
      "clock.max_duration", kFirstAddedLine, {"has 2000 steps, more than limits.max_steps (1999)"});
  EXPECT_EQ(run_step_count(parse(kMinimalPipeline + "clock: {max_duration: 20}\n"
                                                    "limits: {max_steps: 2000}\n")
                               .clock),
            2000);
}

TEST(Limits, ARefusedClockValueIsNotCountedWithItsDefault) {
  // The step is refused; 1e7 s at the default 0.01 s would exceed max_steps, but the file does
  // not ask for that.
  expect_only_diagnostic(kMinimalPipeline + "clock: {step: 1e-9, max_duration: 1e7}\n",
                         "clock.step", kFirstAddedLine, {"expected real in [1e-06, 1] (s)"});
}

TEST(Limits, TheStepCountOfAClockNobodyCheckedIsRefusedNotOverflowed) {
  ClockSpec clock;
  clock.max_duration = 1e17;
  EXPECT_THROW(run_step_count(clock), std::invalid_argument);
  clock.max_duration = 1e308;
  clock.step = 1e-300;
  EXPECT_THROW(run_step_count(clock), std::invalid_argument);
}

// Point 4: a step of 1e-9 s validated and wrote gigabytes.
TEST(Limits, TheStepIsAtLeastAMicrosecond) {
  expect_only_diagnostic(kMinimalPipeline + "clock: {step: 1e-9}\n", "clock.step", kFirstAddedLine,
                         {"expected real in [1e-06, 1] (s), got 1e-09"});
}

TEST(Limits, ContactPairsAreCheckedAgainstMaxPairSteps) {
  // 6000 steps x 1 agent x 100000 obstacles = 6e8 pairs.
  const std::string world = "world: {layout: {count: 100000}}\n";
  EXPECT_NO_THROW(parse(kMinimalPipeline + world));
  expect_only_diagnostic(kMinimalPipeline + world + "limits: {max_pair_steps: 599999999}\n",
                         "world", kFirstAddedLine,
                         {"6000 steps x 1 agent(s) x 100000 obstacles and other agents = "
                          "600000000 pairs",
                          "more than limits.max_pair_steps (599999999)"});
}

// Point 3: speed 1e200 hung the contact scan, 1e308 was an internal error.
TEST(Ranges, ObstacleSpeedsAreAtMost1000MetresASecond) {
  for (const char* speed : {"1e200", "1e308", "1001"})
    expect_only_diagnostic(kMinimalPipeline + "world: {layout: {speed: " + speed + "}}\n",
                           "world.layout.speed", kFirstAddedLine,
                           {"expected real in (0, 1000] (m/s)"});
  expect_only_diagnostic(
      kMinimalPipeline + "world:\n  obstacles:\n    - {id: 1, anchor: [0, 0, 0], speed: 1e200}\n",
      "world.obstacles[0].speed", kFirstAddedLine + 2, {"expected real in (0, 1000] (m/s)"});
}

// Smaller one: goal [1e308, 0, 1] was refused at `world` ("differ only in z"), not at the goal.
TEST(Ranges, AHugeGoalIsRefusedAtTheGoal) {
  const std::string text =
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - {name: uav0, start: [0, 0, 1], goal: [1e308, 0, 1], predictor: pof, planner: "
      "straight}\n"
      "world: {layout: {count: 2}}\n";
  expect_only_diagnostic(text, "agents[0].goal", 5,
                         {"each in [-1000000, 1000000]", "got [1e+308, 0, 1]"});
}

// Smaller one: a NaN start added "start and goal are the same point".
TEST(Ranges, ANanStartSaysOnlyThatItIsNotANumber) {
  const std::string text =
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - {name: uav0, start: [nan, 0, 0], goal: [0, 0, 0], predictor: pof, planner: straight}\n"
      "world: {layout: {count: 2}}\n";
  expect_only_diagnostic(text, "agents[0].start", 5, {"is not a finite number"});
}

TEST(Ranges, EveryHostNumberIsBounded) {
  const struct {
    std::string yaml;
    std::string key;
    std::string allowed;
  } cases[] = {
      {"planning: {fixed_latency: 1e308}\n", "planning.fixed_latency", "[0, 10000000] (s)"},
      {"comm: {delay: 1e308}\n", "comm.delay", "[0, 10000000] (s)"},
      {"comm: {delay_jitter: 1e308}\n", "comm.delay_jitter", "[0, 10000000] (s)"},
      {"comm: {clock_offsets: [-1e308]}\n", "comm.clock_offsets", "[-10000000, 10000000] (s)"},
      {"metrics: {lookaheads: [1e308]}\n", "metrics.lookaheads", "(0, 10000000] (s)"},
      {"world: {layout: {size: [1, 1, 1e308]}}\n", "world.layout.size", "each in (0, 10000]"},
      {"world: {layout: {jitter: 1e308}}\n", "world.layout.jitter", "[0, 10000] (m)"},
      {"world: {layout: {nominal_speed: 1e308}}\n", "world.layout.nominal_speed", "(0, 1000]"},
      {"world: {layout: {nominal_acceleration: 1e308}}\n", "world.layout.nominal_acceleration",
       "(0, 10000]"},
      {"world: {layout: {shape: {sinusoid_wavelength: 1e-300}}}\n",
       "world.layout.shape.sinusoid_wavelength", "[0.001, 10000] (m)"},
      {"world: {layout: {shape: {trefoil_scale: 1e308}}}\n", "world.layout.shape.trefoil_scale",
       "(0, 10000]"},
      {"world: {static_boxes: [{center: [1e308, 0, 0], size: [1, 1, 1]}]}\n",
       "world.static_boxes[0].center", "each in [-1000000, 1000000]"},
  };
  for (const auto& each : cases)
    expect_only_diagnostic(kMinimalPipeline + each.yaml, each.key, kFirstAddedLine, {each.allowed});
}

TEST(Ranges, AnAgentsNumbersAreBounded) {
  const std::string agent =
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - {name: uav0, start: [0, 0, 1], goal: [9, 0, 1], predictor: pof, planner: straight, ";
  for (const char* key : {"radius", "perception_range", "goal_tolerance"})
    expect_only_diagnostic(agent + key + ": 1e308}\n", std::string("agents[0].") + key, 5,
                           {"(0, 10000] (m)"});
  for (const char* key : {"grace_period", "replan_period"})
    expect_only_diagnostic(agent + key + ": 1e308}\n", std::string("agents[0].") + key, 5,
                           {"10000000] (s)"});
}

// Point 4: a 50 MB agent name validated, and its messages would quote all of it.
TEST(Sizes, NamesAreAtMost64CharactersAndMessagesCutThem) {
  const auto messages_for_name = [](std::size_t length) {
    return all_messages(diagnostics_of(
        "sensing: {plugin: sim_mocap}\n"
        "predictors: {pof: {plugin: kf_cv}}\n"
        "planners: {straight: {plugin: direct}}\n"
        "agents:\n"
        "  - {name: " +
        std::string(length, 'a') +
        ", start: [0, 0, 1], goal: [9, 0, 1], predictor: pof, planner: straight}\n"));
  };
  const std::string named = messages_for_name(1000);
  EXPECT_NE(named.find("at most 64 characters"), std::string::npos) << named;
  EXPECT_NE(named.find("...\" (1000 characters)"), std::string::npos) << named;
  EXPECT_LT(named.size(), 400u);
  const std::string huge = messages_for_name(5000);
  EXPECT_NE(huge.find("expected a string of at most 4096 characters, got 5000"), std::string::npos)
      << huge.substr(0, 400);
  EXPECT_LT(huge.size(), 400u);
  expect_only_diagnostic(
      kMinimalPipeline + "outputs: {" + std::string(65, 'o') + ": {plugin: run_log}}\n",
      "outputs." + std::string(64, 'o') + "...", kFirstAddedLine, {"at most 64 characters"});
}

// Point 4: 5 million lookaheads took 25 s to validate.
TEST(Sizes, ListsOfThePipelineAreBounded) {
  std::string lookaheads = "metrics: {lookaheads: [";
  for (int i = 0; i < 101; ++i) lookaheads += (i ? ", " : "") + std::string("0.5");
  expect_only_diagnostic(kMinimalPipeline + lookaheads + "]}\n", "metrics.lookaheads",
                         kFirstAddedLine, {"expected at most 100 lookaheads, got 101"});
  // Beyond the bound of a plugin parameter's list too, the message is the lookaheads' own.
  std::string many = "metrics: {lookaheads: [";
  for (int i = 0; i < 20000; ++i) many += (i ? "," : "") + std::string("0.5");
  expect_only_diagnostic(kMinimalPipeline + many + "]}\n", "metrics.lookaheads", kFirstAddedLine,
                         {"expected at most 100 lookaheads, got 20000"});
  std::string obstacles = "world:\n  obstacles: [";
  for (int i = 0; i < 10001; ++i) obstacles += (i ? ", " : "") + std::string("{}");
  expect_only_diagnostic(kMinimalPipeline + obstacles + "]\n", "world.obstacles",
                         kFirstAddedLine + 1,
                         {"a list of at most 10000 obstacle mappings, got 10001"});
}

TEST(Sizes, APipelineFileIsAtMostOneMebibyte) {
  const TempDirectory directory;
  const std::string padding = "# " + std::string(1 << 20, 'x') + "\n";
  const std::string path = directory.write("big.yaml", kMinimalPipeline + padding);
  try {
    load_pipeline(path);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("is larger than 1048576 bytes (1 MiB), the most a "
                        "pipeline file may hold"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace foresight
