// Each kind of mistake in a pipeline file gets a diagnostic naming the file, the line, the key and
// what is allowed; all mistakes in a file are reported together.
#include <gtest/gtest.h>

#include <algorithm>

#include "config/config_test_support.hpp"
#include "config/pipeline_spec.hpp"

namespace foresight {
namespace {

using config_testing::all_messages;
using config_testing::diagnostics_of;
using config_testing::expect_diagnostic;
using config_testing::expect_only_diagnostic;
using config_testing::kMinimalPipeline;
using config_testing::TempDirectory;

// kMinimalPipeline has 5 lines: lines appended to it start at line 6.
constexpr int kAfterMinimal = 6;

TEST(PipelineFile, MalformedYamlReportsTheParsersLineAndColumn) {
  const auto diagnostics = diagnostics_of("seed: 1\nagents: [1, 2\n");
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].where.line, 3);
  EXPECT_EQ(diagnostics[0].where.column, 1);
  EXPECT_NE(diagnostics[0].message.find("invalid YAML: end of sequence flow not found"),
            std::string::npos);
}

TEST(PipelineFile, DeepNestingIsInvalidYamlNotACrash) {
  const std::string deep = "seed: " + std::string(5000, '[') + std::string(5000, ']') + "\n";
  const auto diagnostics = diagnostics_of(deep);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_NE(diagnostics[0].message.find("invalid YAML: nested too deeply (yaml-cpp reads about "
                                        "500 levels of lists and mappings"),
            std::string::npos)
      << diagnostics[0].message;
}

// The limit the message and docs/config-reference.md state: 498 levels under the top-level
// mapping read (and are refused as the wrong type), 500 do not, whatever the style.
TEST(PipelineFile, NestingLimitIsAbout500LevelsAsDocumented) {
  using Nested = std::string (*)(std::size_t);
  const Nested flow = [](std::size_t levels) {
    return "seed: " + std::string(levels, '[') + std::string(levels, ']') + "\n";
  };
  const Nested block = [](std::size_t levels) {
    std::string text = "seed:\n";
    for (std::size_t i = 1; i < levels; ++i) text += std::string(i, ' ') + "-\n";
    return text + std::string(levels, ' ') + "- 1\n";
  };
  for (const Nested nested : {flow, block}) {
    EXPECT_EQ(all_messages(diagnostics_of(nested(496))).find("nested too deeply"),
              std::string::npos)
        << nested(3);
    EXPECT_NE(all_messages(diagnostics_of(nested(500))).find("nested too deeply"),
              std::string::npos)
        << nested(3);
  }
}

TEST(PipelineFile, ASecondDocumentIsAnErrorNotIgnored) {
  expect_only_diagnostic(kMinimalPipeline + "---\nseed: 2\n", "", kAfterMinimal + 1,
                         {"holds one YAML document", "would be ignored"});
}

TEST(PipelineFile, EmptyOrCommentOnly) {
  for (const char* text : {"", "# nothing here\n"})
    expect_only_diagnostic(text, "", 0, {"test.yaml: the file is empty", "`agents`"});
}

TEST(PipelineFile, TopLevelMustBeAMapping) {
  expect_only_diagnostic("- seed\n- agents\n", "", 1,
                         {"top level must be a mapping", "seed, plugin_paths", "got a list"});
}

TEST(PipelineFile, NotFound) {
  try {
    load_pipeline("/nonexistent/dir/pipeline.yaml");
    FAIL() << "no ConfigError";
  } catch (const ConfigError& error) {
    ASSERT_EQ(error.diagnostics().size(), 1u);
    EXPECT_EQ(std::string(error.what()),
              "/nonexistent/dir/pipeline.yaml: cannot open the pipeline file: "
              "No such file or directory");
  }
}

TEST(PipelineFile, ADirectoryIsNotAPipeline) {
  const TempDirectory directory;
  try {
    load_pipeline(directory.path().string());
    FAIL() << "no ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("is a directory"), std::string::npos);
  }
}

TEST(PipelineFile, LoadedFilesAreNamedByTheirPath) {
  const TempDirectory directory;
  const std::string path = directory.write("bad.yaml", kMinimalPipeline + "seed: -1\n");
  try {
    load_pipeline(path);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()),
              path + ":6:7: seed: out of range: expected integer in [0, inf), got -1");
  }
}

TEST(UnknownKeys, TopLevelSuggestsTheClosestKey) {
  expect_only_diagnostic(kMinimalPipeline + "seeed: 3\n", "seeed", kAfterMinimal,
                         {"test.yaml:6:1: seeed: unknown key 'seeed' (did you mean 'seed'?)",
                          "known keys: seed, plugin_paths, clock, planning, world, sensing"});
}

TEST(UnknownKeys, NestedKeysNameTheirPath) {
  expect_only_diagnostic(
      kMinimalPipeline + "clock: {mode: sim, stepp: 0.1}\n", "clock.stepp", kAfterMinimal,
      {":6:20:", "(did you mean 'step'?)", "known keys: mode, step, max_duration"});
}

TEST(UnknownKeys, NoSuggestionWhenNothingIsClose) {
  const auto diagnostics = diagnostics_of(kMinimalPipeline + "comm: {xyzzy_quux: 1}\n");
  expect_diagnostic(
      diagnostics, "comm.xyzzy_quux", kAfterMinimal,
      {"unknown key 'xyzzy_quux'; known keys: delay, delay_jitter, drop_rate, clock_offsets"});
}

TEST(UnknownKeys, InAnAgent) {
  expect_only_diagnostic(
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - name: uav0\n"
      "    start: [0, 0, 1]\n"
      "    goal: [90, 0, 1]\n"
      "    predictor: pof\n"
      "    planner: straight\n"
      "    perception_rnage: 5\n",
      "agents[0].perception_rnage", 10, {"did you mean 'perception_range'?"});
}

TEST(WrongType, TextWhereARealBelongs) {
  expect_only_diagnostic(kMinimalPipeline + "clock: {step: fast}\n", "clock.step", kAfterMinimal,
                         {"expected real in [1e-06, 1] (s), got \"fast\""});
}

TEST(WrongType, ScalarWhereAPointBelongs) {
  expect_only_diagnostic(
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - {name: uav0, start: 3, goal: [90, 0, 1], predictor: pof, planner: straight}\n",
      "agents[0].start", 5,
      {"expected list of reals, each in [-1000000, 1000000], of length 3 (m), got the single value "
       "3"});
}

TEST(WrongType, PointOfTheWrongLength) {
  expect_only_diagnostic(
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - name: uav0\n"
      "    start: [0, 0, 1]\n"
      "    goal: [1, 2]\n"
      "    predictor: pof\n"
      "    planner: straight\n",
      "agents[0].goal", 7,
      {"wrong length: expected list of reals, each in [-1000000, 1000000], of length 3 (m), got 2 "
       "elements"});
}

TEST(WrongType, NegativeSeed) {
  expect_only_diagnostic(
      "seed: -1\n" + kMinimalPipeline, "seed", 1,
      {"test.yaml:1:7: seed: out of range: expected integer in [0, inf), got -1"});
}

TEST(WrongType, FractionalSeed) {
  expect_only_diagnostic("seed: 1.5\n" + kMinimalPipeline, "seed", 1,
                         {"expected integer in [0, inf), got 1.5", "without a decimal point"});
}

TEST(WrongType, MappingWhereAScalarBelongs) {
  expect_only_diagnostic(kMinimalPipeline + "planning: {budget: {value: 1}}\n", "planning.budget",
                         kAfterMinimal, {"expected real in (0, inf) (s), got a mapping"});
}

TEST(WrongType, AFinalApproachNeedsAllThreePositiveLimits) {
  expect_only_diagnostic(
      kMinimalPipeline + "planning: {final_approach: {v_max: [1, 1, 1], a_max: [2, 2, 2]}}\n",
      "planning.final_approach.j_max", kAfterMinimal,
      {"missing required key 'j_max' ([x, y, z] in m/s^3, each > 0)"});
  expect_only_diagnostic(
      kMinimalPipeline +
          "planning: {final_approach: {v_max: [1, 0, 1], a_max: [2, 2, 2], j_max: [5, 5, 5]}}\n",
      "planning.final_approach.v_max", kAfterMinimal, {"out of range", "(0, inf)"});
}

TEST(WrongType, ScalarWhereAMappingBelongs) {
  expect_only_diagnostic(kMinimalPipeline + "clock: sim\n", "clock", kAfterMinimal,
                         {"expected a mapping (keys: mode, step, max_duration), got \"sim\""});
}

TEST(WrongType, KeyWithoutValueIsReportedAtTheKey) {
  expect_only_diagnostic(kMinimalPipeline + "seed:\nclock: {}\n", "seed", kAfterMinimal,
                         {":6:1:", "expected integer in [0, inf), got nothing"});
}

TEST(WrongType, NonFiniteReal) {
  expect_only_diagnostic(kMinimalPipeline + "clock: {max_duration: .inf}\n", "clock.max_duration",
                         kAfterMinimal, {"(numbers must be finite)"});
}

TEST(OutOfRange, ZeroStep) {
  expect_only_diagnostic(kMinimalPipeline + "clock: {step: 0}\n", "clock.step", kAfterMinimal,
                         {"out of range: expected real in [1e-06, 1] (s), got 0"});
}

TEST(OutOfRange, DropRateAboveOne) {
  expect_only_diagnostic(kMinimalPipeline + "comm: {drop_rate: 1.5}\n", "comm.drop_rate",
                         kAfterMinimal, {"out of range: expected real in [0, 1], got 1.5"});
}

TEST(OutOfRange, CommRangeNotPositive) {
  expect_only_diagnostic(kMinimalPipeline + "comm: {range: 0}\n", "comm.range", kAfterMinimal,
                         {"out of range: expected real in (0, 10000] (m), got 0"});
}

TEST(OutOfRange, ClockOffsetsNotOnePerAgent) {
  // kMinimalPipeline has one agent.
  expect_only_diagnostic(
      kMinimalPipeline + "comm: {clock_offsets: [0.1, 0.2]}\n", "comm.clock_offsets", kAfterMinimal,
      {"expected one clock offset (s) per agent, in the order of agents (1), got 2"});
}

TEST(OutOfRange, ClockOffsetNotANumber) {
  expect_only_diagnostic(kMinimalPipeline + "comm: {clock_offsets: [fast]}\n", "comm.clock_offsets",
                         kAfterMinimal, {"fast"});
}

TEST(OutOfRange, EmptyLookaheads) {
  expect_only_diagnostic(kMinimalPipeline + "metrics: {lookaheads: []}\n", "metrics.lookaheads",
                         kAfterMinimal, {"at least one lookahead"});
}

TEST(OutOfRange, NegativeLookahead) {
  expect_only_diagnostic(kMinimalPipeline + "metrics: {lookaheads: [1, -2]}\n",
                         "metrics.lookaheads", kAfterMinimal, {"each in (0, 10000000]"});
}

TEST(Choices, UnknownClockModeListsTheChoices) {
  expect_only_diagnostic(kMinimalPipeline + "clock: {mode: turbo}\n", "clock.mode", kAfterMinimal,
                         {"one of: sim, realtime", "got \"turbo\""});
}

TEST(Choices, CloseMisspellingIsSuggested) {
  expect_only_diagnostic(kMinimalPipeline + "planning: {latency: mesured}\n", "planning.latency",
                         kAfterMinimal, {"one of: fixed, measured", "(did you mean 'measured'?)"});
}

TEST(MissingKeys, AgentsAtTheTopLevel) {
  expect_only_diagnostic(
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n",
      "agents", 1, {"missing required key 'agents'"});
}

TEST(MissingKeys, Sensing) {
  expect_only_diagnostic(
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - {name: uav0, start: [0, 0, 1], goal: [90, 0, 1], predictor: pof, planner: straight}\n",
      "sensing", 1, {"missing required key 'sensing'", "{plugin: sim_mocap}"});
}

TEST(MissingKeys, EveryRequiredKeyOfAnAgentAtItsMapping) {
  const auto diagnostics = diagnostics_of(
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - radius: 0.2\n");
  EXPECT_EQ(diagnostics.size(), 5u) << config_testing::all_messages(diagnostics);
  for (const char* key : {"name", "start", "goal", "predictor", "planner"})
    expect_diagnostic(diagnostics, std::string("agents[0].") + key, 5,
                      {"missing required key '" + std::string(key) + "'"});
}

TEST(MissingKeys, EmptyAgentList) {
  expect_only_diagnostic(
      "sensing: {plugin: sim_mocap}\n"
      "agents: []\n",
      "agents", 2, {"at least one agent"});
}

TEST(MissingKeys, InstanceWithoutPlugin) {
  expect_only_diagnostic(
      "sensing: {plugin: sim_mocap}\n"
      "predictors:\n"
      "  pof: {accel_noise_density: 2.0}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - {name: uav0, start: [0, 0, 1], goal: [90, 0, 1], predictor: pof, planner: straight}\n",
      "predictors.pof.plugin", 3, {"missing required key 'plugin'"});
}

TEST(Instances, PluginNamesAreLowerSnake) {
  expect_only_diagnostic(kMinimalPipeline + "outputs: {log: {plugin: RunLog}}\n",
                         "outputs.log.plugin", kAfterMinimal, {"lower_snake", "got \"RunLog\""});
}

TEST(Instances, InstanceNamesAreIdentifiers) {
  expect_only_diagnostic(kMinimalPipeline + "outputs: {\"my log\": {plugin: run_log}}\n",
                         "outputs.my log", kAfterMinimal, {"identifiers", "got \"my log\""});
}

TEST(Instances, ParametersAreScalarsOrListsOfScalars) {
  expect_only_diagnostic(kMinimalPipeline + "outputs: {log: {plugin: run_log, opts: {a: 1}}}\n",
                         "outputs.log.opts", kAfterMinimal,
                         {"a plugin parameter is a scalar or a list of scalars, got a mapping"});
}

TEST(Instances, InstanceMustBeAMapping) {
  expect_only_diagnostic(kMinimalPipeline + "outputs: {log: run_log}\n", "outputs.log",
                         kAfterMinimal, {"expected a plugin instance mapping", "got \"run_log\""});
}

TEST(Instances, LibraryMustExist) {
  expect_only_diagnostic(kMinimalPipeline + "outputs: {log: {plugin: run_log, library: l.so}}\n",
                         "outputs.log.library", kAfterMinimal,
                         {"no such file: /configs/l.so", "directory of the pipeline file"});
}

TEST(CrossReferences, UndefinedPredictorSuggestsTheClosest) {
  expect_only_diagnostic(
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}, baseline: {plugin: hold_last}}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - name: uav0\n"
      "    start: [0, 0, 1]\n"
      "    goal: [90, 0, 1]\n"
      "    predictor: poff\n"
      "    planner: straight\n",
      "agents[0].predictor", 8,
      {"'poff' is not a defined predictor instance (did you mean 'pof'?)",
       "defined in `predictors`: pof, baseline"});
}

TEST(CrossReferences, UndefinedPlannerWhenNoneAreDefined) {
  expect_only_diagnostic(
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "agents:\n"
      "  - {name: uav0, start: [0, 0, 1], goal: [90, 0, 1], predictor: pof, planner: mader}\n",
      "agents[0].planner", 4, {"'mader' is not a defined planner instance", "no `planners`"});
}

TEST(CrossReferences, DuplicateAgentNames) {
  expect_only_diagnostic(kMinimalPipeline +
                             "  - {name: uav0, start: [0, 5, 1], goal: [9, 5, 1], predictor: pof, "
                             "planner: straight}\n",
                         "agents[1].name", kAfterMinimal,
                         {"duplicate agent name 'uav0' (first given at line 5)"});
}

TEST(CrossReferences, AgentNamesAreIdentifiers) {
  expect_only_diagnostic(
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - {name: 0uav, start: [0, 0, 1], goal: [90, 0, 1], predictor: pof, planner: straight}\n",
      "agents[0].name", 5, {"identifiers", "got \"0uav\""});
}

TEST(DuplicateKeys, AreReportedAtTheRepeat) {
  // yaml-cpp 0.7 keeps both entries of a repeated key; the reader reports the second.
  expect_only_diagnostic(kMinimalPipeline + "clock: {step: 0.1}\nclock: {step: 0.2}\n", "clock",
                         kAfterMinimal + 1, {"duplicate key 'clock' (first given at line 6)"});
}

TEST(DuplicateKeys, InsideAFlowMapping) {
  expect_only_diagnostic(kMinimalPipeline + "comm: {delay: 0.1, delay: 0.2}\n", "comm.delay",
                         kAfterMinimal, {":6:20:", "duplicate key 'delay'"});
}

TEST(DuplicateKeys, DuplicateInstanceNames) {
  expect_only_diagnostic(kMinimalPipeline +
                             "outputs:\n  log: {plugin: run_log}\n"
                             "  log: {plugin: crazyswarm}\n",
                         "outputs.log", kAfterMinimal + 2,
                         {"duplicate key 'log' (first given at line 7)"});
}

TEST(SeveralProblems, AreAllReportedInFileOrder) {
  const std::string yaml =
      "seed: x\n"                                 // 1: wrong type
      "clock: {mode: turbo, step: 2}\n"           // 2: two problems
      "sensing: {plugin: sim_mocap}\n"            // 3
      "predictors: {pof: {plugin: kf_cv}}\n"      // 4
      "planners: {straight: {plugin: direct}}\n"  // 5
      "comm: {drop_rate: -1}\n"                   // 6
      "agents:\n"                                 // 7
      "  - {name: uav0, start: [0, 0], goal: [90, 0, 1], predictor: pf, planner: straight}\n"
      "metrix: {}\n";  // 9
  const auto diagnostics = diagnostics_of(yaml);
  ASSERT_EQ(diagnostics.size(), 7u) << config_testing::all_messages(diagnostics);
  const std::vector<std::string> keys = {"seed",           "clock.mode",      "clock.step",
                                         "comm.drop_rate", "agents[0].start", "agents[0].predictor",
                                         "metrix"};
  for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(diagnostics[i].where.key, keys[i]);
  expect_diagnostic(diagnostics, "metrix", 9, {"did you mean 'metrics'?"});
  try {
    config_testing::parse(yaml);
  } catch (const ConfigError& error) {
    const std::string what = error.what();
    EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), 6) << what;
  }
}

}  // namespace
}  // namespace foresight
