// The bench command end to end, with the real plugins: what CI checks of configs/bench/smoke.yaml,
// that results do not depend on --jobs or on sharding (nor on --threads: thread_count_test.cpp),
// that a bench resumes and stops cleanly, and that runs which crash, hang or fail are recorded as
// such.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <streambuf>
#include <vector>

#include "bench/bench_directory.hpp"
#include "bench/bench_error.hpp"
#include "bench/bench_runner.hpp"
#include "bench/bench_summary.hpp"
#include "bench_test_support.hpp"
#include "config/bench_spec.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

const std::string kPaperPipeline =
    std::string(FORESIGHT_SOURCE_DIR) + "/configs/scenarios/paper_crossing.yaml";
/// MADER on a 30 m route: the machinery tests need real runs, not the paper's 90 m ones.
const std::string kShortPipeline =
    std::string(FORESIGHT_SOURCE_DIR) + "/tests/bench/configs/short_route.yaml";

/// 6 runs: two algorithms, one motion, one speed, three seeds.
const std::string kTinyBench =
    "pipeline: " + kShortPipeline +
    "\n"
    "algorithms: {MADER: {predictor: hold}, POF+MADER: {predictor: pof}}\n"
    "motions: [straight]\n"
    "speeds: [5]\n"
    "seeds: 3\n"
    "pairs: [[POF+MADER, MADER]]\n";

using bench_testing::read_csv;
using bench_testing::read_file;

class BenchCommand : public bench_testing::BenchFolder {
 protected:
  BenchCommand() : BenchFolder({FORESIGHT_BENCH_FIXTURES}) {}
};

TEST_F(BenchCommand, SmokeBenchTablesAgreeWithItsRuns) {
  const BenchPlan plan(load_bench(std::string(FORESIGHT_SOURCE_DIR) + "/configs/bench/smoke.yaml"));
  const BenchRunSummary summary = run(plan, "smoke", 2);
  EXPECT_FALSE(summary.interrupted);
  EXPECT_EQ(summary.ran, plan.axes().run_count());
  EXPECT_EQ(summary.not_completed, 0U);

  const auto runs = read_csv(root_ / "smoke" / "runs.csv");
  const auto cells = read_csv(root_ / "smoke" / "summary.csv");
  ASSERT_EQ(runs.size(), plan.axes().run_count());
  const BenchAxes& axes = plan.axes();
  ASSERT_EQ(cells.size(),
            axes.motions.size() * axes.noises.size() * axes.algorithms.size() * axes.speeds.size());
  std::map<std::string, std::pair<int, int>> counted;  // cell -> (runs, successes), from runs.csv
  for (const auto& row : runs) {
    auto& [count, successes] = counted[row.at("motion") + "|" + row.at("noise") + "|" +
                                       row.at("algorithm") + "|" + row.at("speed")];
    ++count;
    successes += row.at("success") == "1" ? 1 : 0;
  }
  for (const auto& cell : cells) {
    const std::string key = cell.at("motion") + "|" + cell.at("noise") + "|" +
                            cell.at("algorithm") + "|" + cell.at("speed");
    ASSERT_EQ(counted.count(key), 1U) << "a summary cell without runs: " << key;
    EXPECT_EQ(std::stoi(cell.at("runs")), counted[key].first) << key;
    EXPECT_EQ(std::stoi(cell.at("successes")), counted[key].second) << key;
    const double rate = std::stod(cell.at("success_rate"));
    EXPECT_GE(rate, 0.0) << key;
    EXPECT_LE(rate, 1.0) << key;
    EXPECT_LE(std::stod(cell.at("success_low")), rate) << key;
    EXPECT_GE(std::stod(cell.at("success_high")), rate) << key;
  }
  EXPECT_EQ(counted.size(), cells.size());
  const std::string markdown = read_file(root_ / "smoke" / "summary.md");
  EXPECT_NE(markdown.find("| POF+MADER | MADER | all | " + std::to_string(runs.size() / 2) + " |"),
            std::string::npos)
      << markdown;
}

TEST_F(BenchCommand, ABenchOverACustomMotionNeedsOnlyItsPipelineAndItsSeedsAreSamples) {
  const BenchPlan plan = plan_of("pipeline: " + std::string(FORESIGHT_SOURCE_DIR) +
                                 "/tests/bench/configs/custom_motion.yaml\n"
                                 "algorithms: {MADER: {predictor: hold}, POF+MADER: {predictor: "
                                 "pof}}\nmotions: [weave]\nspeeds: [3]\nseeds: 3\n");
  const BenchRunSummary summary = run(plan, "custom", 2);
  EXPECT_EQ(summary.not_completed, 0U);
  const std::vector<RunRecord> records =
      BenchDirectory::existing((root_ / "custom").string()).records(nullptr);
  ASSERT_EQ(records.size(), 6U);
  std::map<std::uint64_t, std::set<std::string>> digests_of_seed;
  std::set<std::string> digests;
  for (const RunRecord& record : records) {
    EXPECT_EQ(record.motion, "weave");
    digests_of_seed[record.seed].insert(record.input_digest);
    digests.insert(record.input_digest);
  }
  for (const auto& [seed, seen] : digests_of_seed)
    EXPECT_EQ(seen.size(), 1U) << "both algorithms of seed " << seed << " see one world";
  EXPECT_EQ(digests.size(), 3U) << "each seed is a sample of its own";
  EXPECT_TRUE(summarise_bench(plan.axes(), records).warnings.empty());
  EXPECT_EQ(read_file(root_ / "custom" / "summary.md").find("fake replicates"), std::string::npos);
}

TEST_F(BenchCommand, SeedsThatAreNotSamplesAreReported) {
  // An expression of t alone: every seed flies the same world; with noise-free sensing the seeds
  // are one sample, with noise they are not.
  std::ofstream(root_ / "fixed_world.yaml")
      << "clock: {step: 0.01, max_duration: 3}\n"
         "planning: {latency: fixed, fixed_latency: 0.05, budget: 60}\n"
         "world: {obstacles: [{id: 1, motion: expression, x: \"8\", y: \"2*sin(t)\", z: \"1\"}]}\n"
         "sensing: {plugin: sim_mocap, noise: none}\n"
         "predictors: {hold: {plugin: hold_last}}\n"
         "planners: {mader: {plugin: mader}}\n"
         "agents: [{name: uav0, start: [0, 0, 1], goal: [12, 0, 1], predictor: hold, planner: "
         "mader}]\n";
  const BenchPlan plan = plan_of(
      "pipeline: fixed_world.yaml\nalgorithms: {MADER: }\nseeds: 3\n"
      "noise: [{name: none, noise: none}, {name: noisy, noise: isotropic, sigma: 0.1}]\n");
  run(plan, "fixed", 2);
  const BenchSummary summary = summarise_bench(
      plan.axes(), BenchDirectory::existing((root_ / "fixed").string()).records(nullptr));
  ASSERT_EQ(summary.warnings.size(), 1U);
  EXPECT_NE(summary.warnings[0].find("configured / none / configured: seeds 1, 2, 3 were given "
                                     "the same world and the same sensing"),
            std::string::npos)
      << summary.warnings[0];
  EXPECT_NE(read_file(root_ / "fixed" / "summary.md").find("## Warnings: fake replicates"),
            std::string::npos);
}

TEST_F(BenchCommand, RunsCsvIsTheSameWithOneOrTwoJobs) {
  const BenchPlan plan = plan_of(kTinyBench);
  run(plan, "one", 1);
  run(plan, "two", 2);
  const std::string one = read_file(root_ / "one" / "runs.csv");
  EXPECT_EQ(one, read_file(root_ / "two" / "runs.csv"));
  EXPECT_EQ(read_file(root_ / "one" / "summary.csv"), read_file(root_ / "two" / "summary.csv"));
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 7);
}

TEST_F(BenchCommand, TwoNamesForOneAlgorithmSeeTheSameWorldAndNoiseOnEachSeed) {
  // Pairing: a run's random streams come from its seed alone, so the same pipeline under two
  // names gives the same metrics, seed by seed, while different seeds differ.
  const BenchPlan plan =
      plan_of("pipeline: " + kShortPipeline +
              "\nalgorithms: {A: {predictor: pof}, B: {predictor: pof}}\n"
              "motions: [sinusoid]\nspeeds: [5]\n"
              "noise: [{name: noisy, noise: isotropic, sigma: 0.3}]\nseeds: 3\n");
  run(plan, "paired", 2);
  const auto runs = read_csv(root_ / "paired" / "runs.csv");
  ASSERT_EQ(runs.size(), 6U);
  for (std::size_t i = 0; i < runs.size(); i += 2) {
    auto a = runs[i];
    auto b = runs[i + 1];
    EXPECT_EQ(a.at("algorithm"), "A");
    EXPECT_EQ(b.at("algorithm"), "B");
    a.erase("algorithm");
    b.erase("algorithm");
    EXPECT_EQ(a, b) << "seed " << runs[i].at("seed");
  }
  EXPECT_NE(runs[0].at("min_obstacle_separation"), runs[2].at("min_obstacle_separation"));
}

TEST_F(BenchCommand, TwoShardsMergedEqualTheWholeBench) {
  const BenchPlan plan = plan_of(kTinyBench);
  run(plan, "whole", 2);
  EXPECT_EQ(run(plan, "first", 1, Shard{1, 2}).ran, 3U);
  EXPECT_EQ(run(plan, "second", 1, Shard{2, 2}).ran, 3U);
  const std::string shard_runs = read_file(root_ / "first" / "runs.csv");
  EXPECT_EQ(std::count(shard_runs.begin(), shard_runs.end(), '\n'), 4);
  std::vector<std::string> warnings;
  const std::uint64_t merged =
      merge_benches({(root_ / "first").string(), (root_ / "second").string()},
                    (root_ / "merged").string(), &warnings);
  EXPECT_EQ(merged, 6U);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(read_file(root_ / "merged" / "runs.csv"), read_file(root_ / "whole" / "runs.csv"));
  EXPECT_EQ(read_file(root_ / "merged" / "summary.md"), read_file(root_ / "whole" / "summary.md"));
}

TEST_F(BenchCommand, ShardsOfDifferentBenchesDoNotMerge) {
  run(plan_of(kTinyBench, "a.yaml"), "a", 2, Shard{1, 2});
  run(plan_of(kTinyBench + "run_time_limit: 100\n", "b.yaml"), "b", 2, Shard{2, 2});
  EXPECT_THROW(merge_benches({(root_ / "a").string(), (root_ / "b").string()},
                             (root_ / "m").string(), nullptr),
               BenchError);
}

TEST_F(BenchCommand, ARerunSkipsFinishedRunsAndRedoesACutOffOne) {
  const BenchPlan plan = plan_of(kTinyBench);
  run(plan, "full", 2);
  const std::string expected = read_file(root_ / "full" / "runs.csv");
  // Keep three records and half of the fourth, as a bench killed while writing would leave them.
  std::istringstream journal(read_file(root_ / "full" / "journal.jsonl"));
  std::string kept, line;
  for (int i = 0; i < 3 && std::getline(journal, line); ++i) kept += line + "\n";
  std::getline(journal, line);
  kept += line.substr(0, line.size() / 2);
  std::ofstream(root_ / "full" / "journal.jsonl", std::ios::trunc) << kept;

  const BenchRunSummary resumed = run(plan, "full", 2);
  EXPECT_EQ(resumed.already_done, 3U);
  EXPECT_EQ(resumed.ran, 3U);
  ASSERT_EQ(resumed.warnings.size(), 1U);
  EXPECT_NE(resumed.warnings[0].find("journal.jsonl:4: not a whole run record"), std::string::npos)
      << resumed.warnings[0];
  EXPECT_EQ(read_file(root_ / "full" / "runs.csv"), expected);
  EXPECT_EQ(run(plan, "full", 2).ran, 0U);
}

TEST_F(BenchCommand, ADirectoryOfAnotherBenchIsRefused) {
  run(plan_of(kTinyBench), "results", 2);
  try {
    run(plan_of(kTinyBench + "run_time_limit: 100\n"), "results", 2);
    FAIL() << "a changed bench wrote into the old bench's directory";
  } catch (const BenchError& error) {
    EXPECT_NE(std::string(error.what()).find("holds the results of another bench"),
              std::string::npos)
        << error.what();
  }
}

/// Stands in for Ctrl-C: sets the stop flag when the bench reports progress for the second time.
class StopAfterProgress : public std::streambuf {
 public:
  explicit StopAfterProgress(std::atomic<bool>& stop) : stop_(stop) {}

 protected:
  int overflow(int c) override {
    if (c == '\n' && ++lines_ == 2) stop_ = true;
    return c;
  }

 private:
  std::atomic<bool>& stop_;
  int lines_ = 0;
};

TEST_F(BenchCommand, StoppingKeepsTheFinishedRunsAndTheRerunCompletesTheBench) {
  const BenchPlan plan = plan_of(kTinyBench);
  std::atomic<bool> stop{false};
  StopAfterProgress buffer(stop);
  std::ostream progress(&buffer);
  const BenchRunSummary stopped = run(plan, "stopped", 1, {}, &progress, &stop);
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_GT(stopped.ran, 0U);
  EXPECT_LT(stopped.ran, 6U);
  const auto kept = read_csv(root_ / "stopped" / "runs.csv");
  EXPECT_EQ(kept.size(), stopped.ran);
  const BenchRunSummary rest = run(plan, "stopped", 2);
  EXPECT_EQ(rest.already_done, stopped.ran);
  EXPECT_EQ(rest.ran, 6U - stopped.ran);
  run(plan, "straight_through", 2);
  EXPECT_EQ(read_file(root_ / "stopped" / "runs.csv"),
            read_file(root_ / "straight_through" / "runs.csv"));
}

TEST_F(BenchCommand, RunsThatCrashHangOrFailAreRecordedAsSuch) {
  std::ofstream(root_ / "unruly.yaml")
      << "plugin_paths: [" FORESIGHT_BENCH_FIXTURES
         "]\n"
         "clock: {mode: sim, step: 0.01, max_duration: 5}\n"
         "world: {layout: {count: 1, motion: straight, speed: 1.0}}\n"
         "sensing: {plugin: sim_mocap, noise: none}\n"
         "predictors: {hold: {plugin: hold_last}}\n"
         "planners: {crash: {plugin: crashing_planner}, hang: {plugin: hanging_planner},\n"
         "           fail: {plugin: failing_activation_planner}, segv: {plugin: "
         "segfaulting_planner}}\n"
         "agents: [{name: uav0, start: [0, 0, 1], goal: [10, 0, 1], predictor: hold, planner: "
         "crash}]\n";
  const BenchPlan plan = plan_of(
      "pipeline: unruly.yaml\n"
      "algorithms: {CRASH: {planner: crash}, HANG: {planner: hang}, FAIL: {planner: fail},\n"
      "             SEGV: {planner: segv}}\n"
      "seeds: 1\n"
      "run_time_limit: 1\n");
  const BenchRunSummary summary = run(plan, "unruly", 3);
  EXPECT_EQ(summary.ran, 4U);
  EXPECT_EQ(summary.not_completed, 4U);
  const auto runs = read_csv(root_ / "unruly" / "runs.csv");
  ASSERT_EQ(runs.size(), 4U);
  EXPECT_EQ(runs[0].at("status"), "crashed");
  EXPECT_NE(runs[0].at("detail").find("killed by signal 9"), std::string::npos)
      << runs[0].at("detail");
  EXPECT_EQ(runs[1].at("status"), "overran");
  EXPECT_EQ(runs[2].at("status"), "error");
  EXPECT_NE(runs[2].at("detail").find("the solver licence has expired"), std::string::npos)
      << runs[2].at("detail");
  EXPECT_EQ(runs[3].at("status"), "crashed");
  EXPECT_NE(runs[3].at("detail").find(
                "planner 'segv' (segfaulting_planner) of agent uav0 crashed in plan(): signal 11"),
            std::string::npos)
      << runs[3].at("detail");
  const auto cells = read_csv(root_ / "unruly" / "summary.csv");
  for (const auto& cell : cells) {
    EXPECT_EQ(cell.at("runs"), "1");
    EXPECT_EQ(cell.at("successes"), "0");
  }
  EXPECT_NE(read_file(root_ / "unruly" / "summary.md")
                .find("| HANG | straight | 1 m/s | configured | 1 | overran |"),
            std::string::npos);
}

TEST_F(BenchCommand, APipelineThatCannotBeBuiltIsReportedBeforeAnyRun) {
  const BenchPlan plan = plan_of(
      "pipeline: " + kPaperPipeline +
      "\nalgorithms: {MADER: {predictor: hold}}\nnoise: [{name: odd, sigma: -1}]\nseeds: 1\n");
  try {
    run(plan, "bad", 1);
    FAIL() << "a sensing parameter out of range was accepted";
  } catch (const ConfigError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("the pipeline of MADER / sinusoid / 5 m/s / odd cannot be built"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("sigma"), std::string::npos) << text;
  }
  EXPECT_FALSE(fs::exists(root_ / "bad" / "runs.csv"));
}

TEST_F(BenchCommand, ARunRecordedTwiceInTheJournalIsRefusedNamingBothLines) {
  const BenchPlan plan = plan_of(kTinyBench);
  run(plan, "twice", 2);
  std::istringstream journal(read_file(root_ / "twice" / "journal.jsonl"));
  std::string first;
  std::getline(journal, first);
  std::ofstream(root_ / "twice" / "journal.jsonl", std::ios::app) << first << "\n";
  try {
    run(plan, "twice", 2);
    FAIL() << "a journal with a run recorded twice was read";
  } catch (const BenchError& error) {
    EXPECT_NE(std::string(error.what()).find("journal.jsonl:7: run "), std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("is recorded twice (first on line 1)"),
              std::string::npos)
        << error.what();
  }
}

// configs/bench/forest.yaml ran all its runs, then refused its own journal: two runs that differ
// only in their sweep point were taken for one run recorded twice.
TEST_F(BenchCommand, RunsThatDifferOnlyInTheirSweepPointAreTwoRuns) {
  const BenchPlan plan = plan_of("pipeline: " + kShortPipeline +
                                 "\n"
                                 "algorithms: {MADER: {predictor: hold}}\n"
                                 "motions: [straight]\n"
                                 "speeds: [5]\n"
                                 "sweep: {planning.fixed_latency: [0.05, 0.1]}\n"
                                 "seeds: 1\n");
  run(plan, "swept", 2);
  EXPECT_EQ(read_csv(root_ / "swept" / "runs.csv").size(), 2u);
  const std::string first_tables = read_file(root_ / "swept" / "summary.csv");
  run(plan, "swept", 2);  // the journal is read back: both runs are done
  EXPECT_EQ(read_file(root_ / "swept" / "summary.csv"), first_tables);
}

TEST_F(BenchCommand, ADirectoryOfAnotherShardIsRefused) {
  const BenchPlan plan = plan_of(kTinyBench);
  run(plan, "shard", 1, Shard{2, 3});
  try {
    run(plan, "shard", 1, Shard{1, 1});
    FAIL() << "the whole bench ran into the folder of one of its shards";
  } catch (const BenchError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("holds shard 2/3 of this bench, and this is shard "
                        "1/1"),
              std::string::npos)
        << error.what();
  }
}

TEST_F(BenchCommand, AMergeMissingAShardIsRefusedNamingIt) {
  const BenchPlan plan = plan_of(kTinyBench);
  run(plan, "first", 1, Shard{1, 2});
  try {
    merge_benches({(root_ / "first").string()}, (root_ / "merged").string(), nullptr);
    FAIL() << "half a bench was merged";
  } catch (const BenchError& error) {
    EXPECT_NE(std::string(error.what()).find("shard 2 of 2 is missing"), std::string::npos)
        << error.what();
  }
}

/// Puts the planner library of `version` where the bench's pipeline finds it, as a rebuild
/// would: a new file renamed over the old one (so a library still mapped keeps its file).
void install_versioned_planner(const fs::path& folder, const std::string& version) {
  fs::create_directories(folder);
  const fs::path built =
      fs::path(FORESIGHT_BENCH_FIXTURES) / ("version-" + version) / "libversioned_planner.so";
  fs::copy_file(built, folder / "incoming.so", fs::copy_options::overwrite_existing);
  fs::rename(folder / "incoming.so", folder / "libversioned_planner.so");
}

TEST_F(BenchCommand, APluginRebuiltSinceTheResultsIsRefusedInTheirDirectory) {
  const fs::path plugins = root_ / "plugins";
  install_versioned_planner(plugins, "1.0.0");
  std::ofstream(root_ / "held.yaml")
      << "clock: {mode: sim, step: 0.01, max_duration: 1}\n"
         "world: {layout: {count: 1, motion: straight, speed: 1.0}}\n"
         "sensing: {plugin: sim_mocap, noise: none}\n"
         "predictors: {hold: {plugin: hold_last}}\n"
         "planners: {held: {plugin: versioned_planner}}\n"
         "agents: [{name: uav0, start: [0, 0, 1], goal: [10, 0, 1], predictor: hold, planner: "
         "held}]\n";
  const std::string bench = "pipeline: held.yaml\nalgorithms: {HELD: {}}\nseeds: 2\n";
  const auto run_with_plugins = [&] {
    PluginRegistry registry;  // a fresh process would scan afresh
    registry.scan(plugin_search_path({plugins.string()}));
    BenchRunOptions options;
    options.directory = (root_ / "results").string();
    return run_bench(plan_of(bench), registry, options);
  };
  EXPECT_EQ(run_with_plugins().ran, 2U);
  EXPECT_EQ(run_with_plugins().already_done, 2U);  // the same build: resumed
  install_versioned_planner(plugins, "1.1.0");
  try {
    run_with_plugins();
    FAIL() << "results of the old build were reused for the rebuilt plugin";
  } catch (const BenchError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("holds results made with other plugins"), std::string::npos) << message;
    EXPECT_NE(message.find("plugin versioned_planner 1.0.0"), std::string::npos) << message;
    EXPECT_NE(message.find("is now versioned_planner 1.1.0"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace foresight
