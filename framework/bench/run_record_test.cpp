#include "bench/run_record.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace foresight {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

RunRecord sample_record() {
  RunRecord record;
  record.algorithm = "POF+MADER";
  record.motion = "sinusoid";
  record.speed = 5.0;
  record.noise = "sigma 0.2";
  record.seed = 7;
  record.outcome.agents = 1;
  record.outcome.success = true;
  record.outcome.reached_goal = true;
  record.outcome.duration = 12.34;
  record.outcome.navigation_duration = 12.3;
  record.outcome.min_agent_separation = kInf;
  record.outcome.replan_latency_median = std::nan("");
  record.outcome.forecast_lookahead = {0.5, 1.0};
  record.outcome.forecast_rmse = {0.1, std::nan("")};
  record.outcome.forecast_coverage_1sigma = {0.25, std::nan("")};
  record.outcome.forecast_coverage_2sigma = {0.75, std::nan("")};
  record.timing.wall_seconds = 0.25;
  return record;
}

std::size_t cells(const std::string& line) {
  return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}

TEST(RunRecord, JsonLineRoundTripsNonFiniteNumbers) {
  const RunRecord record = sample_record();
  const std::string line = to_json_line(record);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const RunRecord back = record_from_json_line(line);
  EXPECT_EQ(back.algorithm, record.algorithm);
  EXPECT_EQ(back.seed, record.seed);
  EXPECT_EQ(back.outcome.min_agent_separation, kInf);
  EXPECT_TRUE(std::isnan(back.outcome.replan_latency_median));
  EXPECT_TRUE(std::isnan(back.outcome.forecast_rmse[1]));
  EXPECT_EQ(to_json_line(back), line);
}

TEST(RunRecord, MalformedLinesAreRefusedWithTheReason) {
  EXPECT_THROW(record_from_json_line("{\"algorithm\": \"A\""), std::runtime_error);
  std::string line = to_json_line(sample_record());
  line.replace(line.find("\"completed\""), 11, "\"finished\"");
  try {
    record_from_json_line(line);
    FAIL() << "an unknown status was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("unknown status \"finished\""), std::string::npos)
        << error.what();
  }
}

TEST(RunRecord, EveryRowHasTheHeadersColumns) {
  const std::vector<double> lookaheads = {0.5, 1.0, 2.0};
  const std::size_t columns = cells(runs_csv_header(lookaheads));
  RunRecord record = sample_record();
  EXPECT_EQ(cells(runs_csv_row(record, lookaheads)), columns);
  record.status = RunStatus::crashed;
  record.detail = "killed by signal 11 (Segmentation fault)";
  EXPECT_EQ(cells(runs_csv_row(record, lookaheads)), columns);
  EXPECT_EQ(cells(timing_csv_row(record)), cells(timing_csv_header()));
}

TEST(RunRecord, ASweepPointHasAColumnPerKeyAndTheDigestStaysInTheJournal) {
  RunRecord record = sample_record();
  record.sweep = {"8", "[5, 5, 5]"};
  record.input_digest = "00ff00ff00ff00ff";
  const std::vector<std::string> keys = {"agents.count", "planners.mader.v_max"};
  const std::string header = runs_csv_header({0.5}, keys);
  EXPECT_EQ(header.find("algorithm,motion,speed,noise,seed,agents.count,planners.mader.v_max,"
                        "status,"),
            0u);
  const std::string row = runs_csv_row(record, {0.5});
  EXPECT_EQ(cells(row), cells(header) + 2);  // the quoted "[5, 5, 5]" holds two commas
  EXPECT_NE(row.find("POF+MADER,sinusoid,5,sigma 0.2,7,8,\"[5, 5, 5]\",completed"),
            std::string::npos)
      << row;
  EXPECT_EQ(row.find("00ff00ff"), std::string::npos);
  EXPECT_NE(timing_csv_header(keys).find("seed,agents.count,planners.mader.v_max,status"),
            std::string::npos);
  const RunRecord back = record_from_json_line(to_json_line(record));
  EXPECT_EQ(back.sweep, record.sweep);
  EXPECT_EQ(back.input_digest, record.input_digest);
  // A record without them (a bench without a sweep) writes neither.
  const std::string plain = to_json_line(sample_record());
  EXPECT_EQ(plain.find("\"sweep\""), std::string::npos);
  EXPECT_EQ(plain.find("\"input_digest\""), std::string::npos);
}

TEST(RunRecord, ALookaheadTheRunDidNotScoreIsAnEmptyCell) {
  // RMSE, then 1-sigma and 2-sigma coverage, each at 0.5, 1 and 2 s.
  const std::string row = runs_csv_row(sample_record(), {0.5, 1.0, 2.0});
  EXPECT_EQ(row.substr(row.size() - 30), ",0.1,nan,,0.25,nan,,0.75,nan,\n");
  const std::string header = runs_csv_header({0.5, 1.0, 2.0}, {});
  EXPECT_NE(header.find(",forecast_rmse_2s,forecast_coverage_1sigma_0.5s,"), std::string::npos)
      << header;
  const std::string last = ",forecast_coverage_2sigma_2s\n";
  EXPECT_EQ(header.substr(header.size() - last.size()), last);
}

TEST(CsvCell, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csv_cell("POF+MADER"), "POF+MADER");
  EXPECT_EQ(csv_cell("a, b"), "\"a, b\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_number(0.1), "0.1");
  EXPECT_EQ(csv_number(-kInf), "-inf");
}

TEST(FoldRunMetrics, FoldsAgentsAsDocumented) {
  RunMetrics metrics;
  metrics.success = false;
  AgentMetrics a;
  a.reached_goal = true;
  a.navigation_duration = 10.0;
  a.mean_velocity = 9.0;
  a.path_length = 90.0;
  a.min_obstacle_separation = 0.5;
  a.obstacle_collisions = 1;
  a.replans = 10;
  a.replan_latency.median = 0.05;
  AgentMetrics b = a;
  b.reached_goal = false;
  b.navigation_duration = std::nan("");
  b.mean_velocity = std::nan("");
  b.min_obstacle_separation = 0.2;
  b.replan_latency.median = std::nan("");
  metrics.agents = {a, b};
  const RunOutcome o = fold_run_metrics(metrics);
  EXPECT_EQ(o.agents, 2);
  EXPECT_FALSE(o.reached_goal);
  EXPECT_DOUBLE_EQ(o.navigation_duration, 10.0);  // only the agent that arrived
  EXPECT_DOUBLE_EQ(o.min_obstacle_separation, 0.2);
  EXPECT_EQ(o.obstacle_collisions, 2);
  EXPECT_EQ(o.replans, 20);
  EXPECT_DOUBLE_EQ(o.replan_latency_median, 0.05);
}

}  // namespace
}  // namespace foresight
