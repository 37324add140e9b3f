#include "bench/bench_summary.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <limits>

#include "bench/bench_error.hpp"

namespace foresight {
namespace {

BenchAxes two_by_two() {
  BenchAxes axes;
  axes.algorithms = {"A", "B"};
  axes.motions = {"straight"};
  axes.speeds = {1.0, 5.0};
  axes.noises = {"none"};
  axes.first_seed = 1;
  axes.seed_count = 4;
  axes.pairs = {{"A", "B"}};
  return axes;
}

RunRecord run(const std::string& algorithm, double speed, std::uint64_t seed, bool success,
              double navigation = 10.0) {
  RunRecord record;
  record.algorithm = algorithm;
  record.motion = "straight";
  record.speed = speed;
  record.noise = "none";
  record.seed = seed;
  record.outcome.success = success;
  record.outcome.reached_goal = true;
  record.outcome.navigation_duration = navigation;
  record.outcome.mean_velocity = 90.0 / navigation;
  record.outcome.min_obstacle_separation = success ? 1.0 : 0.2;
  record.outcome.obstacle_collisions = success ? 0 : 1;
  return record;
}

std::vector<RunRecord> sample_runs() {
  std::vector<RunRecord> records;
  // At 1 m/s: A succeeds on seeds 1-4, B on 1-2. At 5 m/s: A on 1-3 (seed 4 crashed), B on none.
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    records.push_back(run("A", 1.0, seed, true, 11.0));
    records.push_back(run("B", 1.0, seed, seed <= 2));
    records.push_back(run("B", 5.0, seed, false));
  }
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    records.push_back(run("A", 5.0, seed, true, 11.0));
  RunRecord crashed = run("A", 5.0, 4, false);
  crashed.status = RunStatus::crashed;
  crashed.detail = "killed by signal 11";
  records.push_back(crashed);
  return records;
}

TEST(BenchSummary, CellsCountEveryRecordedRunAndAverageTheCompletedOnes) {
  const BenchSummary summary = summarise_bench(two_by_two(), sample_runs());
  ASSERT_EQ(summary.cells.size(), 4U);  // straight/none x {A, B} x {1, 5}
  const CellSummary& a5 = summary.cells[1];
  EXPECT_EQ(a5.algorithm, "A");
  EXPECT_DOUBLE_EQ(a5.speed, 5.0);
  EXPECT_EQ(a5.runs, 4);
  EXPECT_EQ(a5.completed, 3);
  EXPECT_EQ(a5.crashed, 1);
  EXPECT_DOUBLE_EQ(a5.success_rate, 0.75);  // the crash is a failure
  EXPECT_DOUBLE_EQ(a5.navigation_duration, 11.0);
  const Interval expected = wilson_interval(3, 4);
  EXPECT_DOUBLE_EQ(a5.success_interval.low, expected.low);
  const CellSummary& b1 = summary.cells[2];
  EXPECT_EQ(b1.algorithm, "B");
  EXPECT_DOUBLE_EQ(b1.success_rate, 0.5);
  EXPECT_DOUBLE_EQ(b1.min_obstacle_separation, 0.6);
  EXPECT_DOUBLE_EQ(b1.collisions_per_10_runs, 5.0);
  EXPECT_DOUBLE_EQ(b1.agent_collision_free_rate, 1.0) << "obstacle collisions do not count";
  std::vector<RunRecord> with_agents = sample_runs();
  for (RunRecord& record : with_agents)
    if (record.algorithm == "B" && record.speed == 1.0 && record.seed == 3)
      record.outcome.agent_collisions = 2;
  // B at 1 m/s: seeds 1, 2, 4 without agent collisions, seed 3 with.
  EXPECT_DOUBLE_EQ(summarise_bench(two_by_two(), with_agents).cells[2].agent_collision_free_rate,
                   0.75);
  ASSERT_EQ(summary.unfinished.size(), 1U);
  EXPECT_EQ(summary.unfinished[0].detail, "killed by signal 11");
}

TEST(BenchSummary, PairsAreComparedSeedBySeed) {
  const BenchSummary summary = summarise_bench(two_by_two(), sample_runs());
  ASSERT_EQ(summary.pairs.size(), 3U);  // all, then each of the two cells
  const PairComparison& all = summary.pairs[0];
  EXPECT_EQ(all.scope, "all");
  EXPECT_EQ(all.paired_seeds, 8);
  EXPECT_EQ(all.a_successes, 7);
  EXPECT_EQ(all.b_successes, 2);
  EXPECT_EQ(all.only_a, 5);
  EXPECT_EQ(all.only_b, 0);
  EXPECT_DOUBLE_EQ(all.difference, 5.0 / 8.0);
  EXPECT_DOUBLE_EQ(all.p_value, mcnemar_exact_p(5, 0));
  EXPECT_NEAR(all.navigation_change, 11.0 / 10.0 - 1.0,
              1e-12);  // A's mean over its 7 completed runs
  EXPECT_EQ(summary.pairs[1].scope, "straight / none / 1 m/s");
  EXPECT_EQ(summary.pairs[1].only_a, 2);
  EXPECT_EQ(summary.totals[0].successes, 7);
  EXPECT_EQ(summary.totals[1].runs, 8);
}

TEST(BenchSummary, MissingRunsLeaveCellsShortAndTheSummarySaysSo) {
  std::vector<RunRecord> records = sample_runs();
  records.resize(3);
  const BenchSummary summary = summarise_bench(two_by_two(), records);
  EXPECT_EQ(summary.recorded_runs, 3U);
  EXPECT_EQ(summary.expected_runs, 16U);
  EXPECT_EQ(summary.cells[3].runs, 1);
  EXPECT_TRUE(std::isnan(summary.cells[1].success_rate));  // A at 5 m/s: nothing recorded
  EXPECT_NE(summary_markdown(summary).find("Incomplete"), std::string::npos);
}

TEST(BenchSummary, ARecordOutsideTheBenchOrTwiceIsAnError) {
  std::vector<RunRecord> records = sample_runs();
  records.push_back(run("C", 1.0, 1, true));
  EXPECT_THROW(summarise_bench(two_by_two(), records), BenchError);
  records.back() = run("A", 1.0, 9, true);
  EXPECT_THROW(summarise_bench(two_by_two(), records), BenchError);
  records.back() = run("A", 1.0, 1, true);
  EXPECT_THROW(summarise_bench(two_by_two(), records), BenchError);
}

TEST(BenchSummary, TheMarkdownHasThePapersColumnsForEverySpeed) {
  const std::string markdown = summary_markdown(summarise_bench(two_by_two(), sample_runs()));
  for (const char* column :
       {"Success (%) 1 m/s", "Success (%) 5 m/s", "Min. obstacle separation (m) 5 m/s",
        "Time within collision (s) 1 m/s", "Avg navigation duration (s) 1 m/s",
        "Avg velocity (m/s) 5 m/s", "Collisions per 10 runs 5 m/s"})
    EXPECT_NE(markdown.find(column), std::string::npos) << column;
  EXPECT_NE(markdown.find("| straight | A | 100 | 75 |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("75 [30, 95] (3/4)"), std::string::npos) << markdown;
}

TEST(BenchSummary, TheTotalsGiveSuccessToATenthOfAPercentAsTheTerminalDoes) {
  const BenchSummary summary = summarise_bench(two_by_two(), sample_runs());
  const std::string markdown = summary_markdown(summary);
  const AlgorithmTotal& a = summary.totals[0];
  EXPECT_NE(markdown.find(fmt::format("| A | {} | {} | {:.1f} |", a.runs, a.successes,
                                      100.0 * a.success_rate)),
            std::string::npos)
      << markdown;
}

TEST(BenchSummary, CoverageIsTheMeanOfTheRunsSharesPerLookaheadSkippingRunsWithoutSamples) {
  std::vector<RunRecord> records;
  const auto with_coverage = [](RunRecord r, std::vector<double> one, std::vector<double> two) {
    r.outcome.forecast_lookahead = {0.5, 1.0};
    r.outcome.forecast_coverage_1sigma = std::move(one);
    r.outcome.forecast_coverage_2sigma = std::move(two);
    return r;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  records.push_back(with_coverage(run("A", 1.0, 1, true), {0.1, 0.3}, {0.6, 0.9}));
  records.push_back(with_coverage(run("A", 1.0, 2, true), {0.3, nan}, {0.8, nan}));
  records.push_back(run("B", 1.0, 1, true));  // no forecasts scored
  const BenchSummary summary = summarise_bench(two_by_two(), records);
  const std::vector<CoverageAt>& a = summary.totals[0].coverage;
  ASSERT_EQ(a.size(), 2u);
  EXPECT_DOUBLE_EQ(a[0].lookahead, 0.5);
  EXPECT_DOUBLE_EQ(a[0].one_sigma, 0.2);
  EXPECT_DOUBLE_EQ(a[0].two_sigma, 0.7);
  EXPECT_EQ(a[0].runs, 2);
  EXPECT_DOUBLE_EQ(a[1].one_sigma, 0.3);
  EXPECT_EQ(a[1].runs, 1);
  EXPECT_TRUE(summary.totals[1].coverage.empty());
  const std::string markdown = summary_markdown(summary);
  EXPECT_NE(markdown.find("| A | 20.0 / 70.0 | 30.0 / 90.0 |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| B | - | - |"), std::string::npos) << markdown;
}

TEST(BenchSummary, TheRefereesCausesAreCountedApart) {
  std::vector<RunRecord> records = sample_runs();
  records[0].outcome.success = false;
  records[0].outcome.bounds_exits = 2;
  records[0].outcome.agent_collisions = 1;
  records[0].outcome.reached_goal = false;
  const BenchSummary summary = summarise_bench(two_by_two(), records);
  const CellSummary& a1 = summary.cells[0];
  EXPECT_EQ(a1.runs_with_bounds_exit, 1);
  EXPECT_EQ(a1.runs_with_agent_collision, 1);
  EXPECT_EQ(a1.runs_with_obstacle_collision, 0);
  EXPECT_EQ(a1.runs_not_arrived, 1);
  EXPECT_DOUBLE_EQ(a1.bounds_exits_per_10_runs, 10.0 * 2 / 4);
  EXPECT_DOUBLE_EQ(summary.cells[2].obstacle_collisions_per_10_runs, 10.0 * 2 / 4);  // B at 1 m/s
  EXPECT_NE(summary_markdown(summary).find("| straight | A | 0/1/1/1 |"), std::string::npos)
      << summary_markdown(summary);
}

TEST(BenchSummary, SeedsGivenTheSameWorldAndSensingAreReportedAsOneSample) {
  std::vector<RunRecord> records = sample_runs();
  for (RunRecord& record : records)
    record.input_digest =
        record.speed == 1.0 && record.seed <= 3 ? "aaaa" : std::to_string(record.seed);
  const BenchSummary summary = summarise_bench(two_by_two(), records);
  ASSERT_EQ(summary.warnings.size(), 1u);
  EXPECT_NE(summary.warnings[0].find("straight / none / 1 m/s: seeds 1, 2, 3 were given the same "
                                     "world and the same sensing (input digest aaaa)"),
            std::string::npos)
      << summary.warnings[0];
  EXPECT_NE(summary_markdown(summary).find("## Warnings: fake replicates"), std::string::npos);
  for (RunRecord& record : records) record.input_digest = std::to_string(record.seed);
  EXPECT_TRUE(summarise_bench(two_by_two(), records).warnings.empty());
}

TEST(BenchSummary, ASweptBenchHasACellPerPointAndAColumnPerKey) {
  BenchAxes axes = two_by_two();
  axes.sweep_keys = {"agents.count"};
  axes.sweep_points = {{"4"}, {"8"}};
  std::vector<RunRecord> records;
  for (const char* count : {"4", "8"})
    for (RunRecord record : sample_runs()) {
      record.sweep = {count};
      record.outcome.success = record.outcome.success && std::string(count) == "4";
      records.push_back(record);
    }
  const BenchSummary summary = summarise_bench(axes, records);
  ASSERT_EQ(summary.cells.size(), 8u);
  EXPECT_EQ(summary.cells[0].sweep, std::vector<std::string>{"4"});
  EXPECT_EQ(summary.cells[0].successes, 4);
  EXPECT_EQ(summary.cells[4].sweep, std::vector<std::string>{"8"});
  EXPECT_EQ(summary.cells[4].successes, 0);
  const std::string csv = summary_csv(summary);
  EXPECT_EQ(csv.find("motion,noise,algorithm,speed,agents.count,runs,"), 0u) << csv;
  EXPECT_NE(csv.find("straight,none,A,1,8,4,4,0,"), std::string::npos) << csv;
  const std::string markdown = summary_markdown(summary);
  EXPECT_NE(markdown.find("## agents.count=8 / Noise: none"), std::string::npos) << markdown;
  bool scoped = false;
  for (const PairComparison& pair : summary.pairs)
    scoped = scoped || pair.scope == "straight / none / 1 m/s / agents.count=8";
  EXPECT_TRUE(scoped);
}

}  // namespace
}  // namespace foresight
