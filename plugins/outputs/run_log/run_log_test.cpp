#include "run_log.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "foresight/errors.hpp"
#include "foresight/testing/output_conformance.hpp"
#include "run_log_rows.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kColumns = {
    "record", "t",  "agent",  "object", "k",      "x",      "y",      "z",      "vx",
    "vy",     "vz", "cov_xx", "cov_xy", "cov_xz", "cov_yy", "cov_yz", "cov_zz", "extra"};

/// One CSV line split into fields, with RFC 4180 quotes undone. Written apart from the plugin's
/// writer so that the test checks the format, not the writer against itself.
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back().push_back('"');
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back().push_back(c);
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back().push_back(c);
    }
  }
  return fields;
}

using CsvRow = std::map<std::string, std::string>;

struct Csv {
  std::vector<std::string> header;
  std::vector<CsvRow> rows;

  std::vector<CsvRow> of(const std::string& record) const {
    std::vector<CsvRow> selected;
    for (const CsvRow& row : rows)
      if (row.at("record") == record) selected.push_back(row);
    return selected;
  }
};

Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  Csv csv;
  std::string line;
  EXPECT_TRUE(std::getline(in, line)) << path;
  csv.header = split_csv_line(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = split_csv_line(line);
    EXPECT_EQ(fields.size(), csv.header.size()) << line;
    CsvRow row;
    for (std::size_t i = 0; i < fields.size() && i < csv.header.size(); ++i)
      row[csv.header[i]] = fields[i];
    csv.rows.push_back(row);
  }
  return csv;
}

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

double number(const CsvRow& row, const std::string& column) { return std::stod(row.at(column)); }

// A two-agent run: three steps with two obstacles, a measurement and a forecast of 4 points.
struct SyntheticRun {
  RunInfo info;
  std::vector<StepRecord> steps;
  Forecast forecast;
  PlanRecord plan;
  RunMetrics metrics;

  SyntheticRun() {
    info.seed = 1234;
    info.step = 0.1;
    info.agents = {{"alpha", 0.15, Vec3::Zero(), Vec3(90, 0, 0), "kf", "direct"},
                   {"beta, \"the second\"", 0.15, Vec3::Zero(), Vec3(0, 90, 0), "kf", "direct"}};
    for (int i = 0; i < 3; ++i) {
      StepRecord step;
      step.time = 0.1 * i;
      for (AgentIndex a = 0; a < 2; ++a) {
        AgentState s;
        s.agent = a;
        s.time = step.time;
        s.position = Vec3(1.0 * i, 2.0 * a, 1.0 / 3.0);
        s.velocity = Vec3(10.0, 0.0, -0.1);
        step.agents.push_back(s);
      }
      for (ObstacleId id : {7, 8}) {
        ObstacleTruth o;
        o.id = id;
        o.position = Vec3(5.0, static_cast<double>(id), 1.0);
        o.velocity = Vec3(0.0, -1.0, 0.0);
        o.half_extent = Vec3(0.15, 0.2, 0.25 * static_cast<double>(id));
        step.obstacles.push_back(o);
      }
      Measurement m;
      m.obstacle = 7;
      m.time = step.time - 0.005;
      m.position = Vec3(5.01, 7.02, 0.99);
      m.covariance << 0.04, 0.001, 0.002, 0.001, 0.05, 0.003, 0.002, 0.003, 0.06;
      step.measurements.push_back(m);
      if (i == 2) {  // agent 1's track of obstacle 7 rejects this one as an outlier
        TrackUpdate update;
        update.agent = 1;
        update.obstacle = 7;
        update.time = m.time;
        update.outcome = {UpdateResult::rejected_outlier, 31.5};
        update.estimate.time = 0.095;
        update.estimate.state << 5.0, 7.0, 1.0, 0.0, -1.0, 0.25;
        update.estimate.covariance.diagonal() << 0.02, 0.03, 0.04, 1.0, 1.0, 1.0;
        step.updates.push_back(update);
      }
      steps.push_back(step);
    }
    forecast.obstacle = 7;
    forecast.start_time = 0.2;
    forecast.step = 0.1;
    forecast.margin = 0.05;
    for (int k = 0; k < 4; ++k) {
      forecast.means.push_back(Vec3(5.0, 7.0 - 0.1 * k, 1.0));
      forecast.covariances.push_back((0.01 + 0.01 * k) * Mat3::Identity());
    }
    plan.time = 0.2;
    plan.agent = 1;
    plan.status = PlanStatus::infeasible;
    plan.committed = false;
    plan.reason = "no solution (infeasible): boxed in";

    metrics.seed = 1234;
    metrics.duration = 0.3;
    metrics.success = false;
    metrics.timed_out = true;
    AgentMetrics a;
    a.name = "alpha";
    a.reached_goal = true;
    a.navigation_duration = 9.5;
    a.path_length = 90.25;
    a.mean_velocity = 90.25 / 9.5;
    a.min_obstacle_separation = 0.7;
    a.replans = 12;
    a.replan_latency = {12, 0.01, 0.01, 0.01, 0.01};
    a.compute_latency = {12, 1e-5, 9e-6, 3e-5, 4e-5};
    a.compute_cpu_latency = {12, 8e-6, 7e-6, 2e-5, 3e-5};
    a.bounds_exits = 1;
    AgentMetrics b;
    b.name = "beta, \"the second\"";  // never arrived: NaN duration and velocity
    metrics.agents = {a, b};
    metrics.forecast.lookahead = {0.5, 1.0};
    metrics.forecast.rmse = {0.1, std::numeric_limits<double>::quiet_NaN()};
    metrics.forecast.samples = {3, 0};
    metrics.tracking.measurements = 3;
    metrics.tracking.accepted = 3;
  }

  void feed(RunLog& log) const {
    log.begin_run(info);
    for (const StepRecord& step : steps) log.on_step(step);
    log.on_forecasts(0.2, 0, {forecast});
    log.on_plan(plan);
    log.end_run(metrics);
  }
};

class RunLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ = fs::temp_directory_path() /
            ("foresight_run_log_test_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  std::unique_ptr<RunLog> configured(const std::string& directory,
                                     const std::map<std::string, ParamValue>& given = {},
                                     const RunBounds& run = {}) const {
    auto log = std::make_unique<RunLog>();
    std::vector<ParamIssue> issues;
    const std::optional<Params> params = resolve(log->parameters(), given, &issues);
    if (!params) throw std::logic_error(issues.front().message);
    PluginContext context;
    context.output_directory = directory;
    context.run = run;
    log->configure(*params, context);
    return log;
  }

  std::string dir(const std::string& name) const { return (root_ / name).string(); }

  fs::path root_;
};

TEST_F(RunLogTest, WritesEveryRecordOfTheRun) {
  const SyntheticRun run;
  const auto log = configured(dir("out/run0"));  // nested: created on configure
  run.feed(*log);
  EXPECT_EQ(log->csv_path(), dir("out/run0") + "/run.csv");
  const Csv csv = read_csv(log->csv_path());
  EXPECT_EQ(csv.header, kColumns);
  EXPECT_EQ(csv.of("agent").size(), 6u);
  EXPECT_EQ(csv.of("obstacle").size(), 6u);
  EXPECT_EQ(csv.of("measurement").size(), 3u);
  EXPECT_EQ(csv.of("forecast").size(), 4u);
  EXPECT_EQ(csv.of("plan").size(), 1u);
  EXPECT_EQ(csv.of("estimate").size(), 1u);
  EXPECT_EQ(csv.rows.size(), 21u);

  const CsvRow agent = csv.of("agent")[3];  // step 1, agent 1
  EXPECT_EQ(agent.at("t"), "0.1");
  EXPECT_EQ(agent.at("agent"), "beta, \"the second\"");
  EXPECT_EQ(agent.at("object"), "");
  EXPECT_EQ(number(agent, "x"), 1.0);
  EXPECT_EQ(number(agent, "y"), 2.0);
  EXPECT_EQ(number(agent, "z"), 1.0 / 3.0);  // round-trip precision
  EXPECT_EQ(number(agent, "vz"), -0.1);
  EXPECT_EQ(agent.at("cov_xx"), "");

  const CsvRow obstacle = csv.of("obstacle")[1];
  EXPECT_EQ(obstacle.at("object"), "8");
  EXPECT_EQ(obstacle.at("agent"), "");
  EXPECT_EQ(number(obstacle, "y"), 8.0);
  EXPECT_EQ(number(obstacle, "vy"), -1.0);

  const CsvRow measurement = csv.of("measurement")[2];
  EXPECT_EQ(number(measurement, "t"), 0.2 - 0.005);
  EXPECT_EQ(measurement.at("object"), "7");
  EXPECT_EQ(number(measurement, "x"), 5.01);
  EXPECT_EQ(measurement.at("vx"), "");
  EXPECT_EQ(number(measurement, "cov_xx"), 0.04);
  EXPECT_EQ(number(measurement, "cov_xy"), 0.001);
  EXPECT_EQ(number(measurement, "cov_xz"), 0.002);
  EXPECT_EQ(number(measurement, "cov_yy"), 0.05);
  EXPECT_EQ(number(measurement, "cov_yz"), 0.003);
  EXPECT_EQ(number(measurement, "cov_zz"), 0.06);

  const CsvRow estimate = csv.of("estimate")[0];
  EXPECT_EQ(number(estimate, "t"), 0.2 - 0.005) << "the measurement's time";
  EXPECT_EQ(estimate.at("agent"), "beta, \"the second\"");
  EXPECT_EQ(estimate.at("object"), "7");
  EXPECT_EQ(number(estimate, "y"), 7.0);
  EXPECT_EQ(number(estimate, "vy"), -1.0);
  EXPECT_EQ(number(estimate, "vz"), 0.25);
  EXPECT_EQ(number(estimate, "cov_zz"), 0.04);
  EXPECT_EQ(estimate.at("extra"), "rejected_outlier:31.5");

  const std::vector<CsvRow> forecast = csv.of("forecast");
  for (std::size_t k = 0; k < forecast.size(); ++k) {
    EXPECT_EQ(number(forecast[k], "t"), run.forecast.time_at(k));
    EXPECT_EQ(forecast[k].at("agent"), "alpha");
    EXPECT_EQ(forecast[k].at("object"), "7");
    EXPECT_EQ(forecast[k].at("k"), std::to_string(k));
    EXPECT_EQ(number(forecast[k], "y"), run.forecast.means[k].y());
    EXPECT_EQ(number(forecast[k], "cov_yy"), 0.01 + 0.01 * static_cast<double>(k));
    // Inflation radius = margin + sqrt(largest eigenvalue).
    EXPECT_NEAR(number(forecast[k], "extra"),
                0.05 + std::sqrt(0.01 + 0.01 * static_cast<double>(k)), 1e-15);
  }

  const CsvRow plan = csv.of("plan")[0];
  EXPECT_EQ(plan.at("t"), "0.2");
  EXPECT_EQ(plan.at("agent"), "beta, \"the second\"");
  EXPECT_EQ(plan.at("extra"), "infeasible:kept: no solution (infeasible): boxed in");
  EXPECT_EQ(plan.at("x"), "");
}

TEST_F(RunLogTest, SummaryHoldsTheMetricsWithNullForNonFinite) {
  const SyntheticRun run;
  const auto log = configured(dir("out"));
  run.feed(*log);
  const nlohmann::json summary = nlohmann::json::parse(contents(log->summary_path()));
  EXPECT_EQ(summary["seed"], 1234);
  EXPECT_EQ(summary["duration"], 0.3);
  EXPECT_EQ(summary["success"], false);
  EXPECT_EQ(summary["timed_out"], true);
  ASSERT_EQ(summary["agents"].size(), 2u);
  const nlohmann::json& alpha = summary["agents"][0];
  EXPECT_EQ(alpha["name"], "alpha");
  EXPECT_EQ(alpha["reached_goal"], true);
  EXPECT_EQ(alpha["navigation_duration"], 9.5);
  EXPECT_EQ(alpha["mean_velocity"], 90.25 / 9.5);
  EXPECT_EQ(alpha["min_obstacle_separation"], 0.7);
  EXPECT_TRUE(alpha["min_obstacle_clearance"].is_null());  // infinity
  EXPECT_EQ(alpha["replans"], 12);
  EXPECT_EQ(alpha["replan_latency"]["count"], 12);
  EXPECT_EQ(alpha["replan_latency"]["p99"], 0.01);
  EXPECT_EQ(alpha["bounds_exits"], 1);
  EXPECT_FALSE(alpha.contains("compute_latency"));
  EXPECT_FALSE(alpha.contains("compute_cpu_latency"));
  EXPECT_EQ(alpha.size(), 17u);  // every AgentMetrics field but the two compute latencies
  const nlohmann::json& beta = summary["agents"][1];
  EXPECT_EQ(beta["name"], "beta, \"the second\"");
  EXPECT_TRUE(beta["navigation_duration"].is_null());
  EXPECT_TRUE(beta["mean_velocity"].is_null());
  EXPECT_EQ(summary["forecast"]["lookahead"], nlohmann::json({0.5, 1.0}));
  EXPECT_EQ(summary["forecast"]["rmse"][0], 0.1);
  EXPECT_TRUE(summary["forecast"]["rmse"][1].is_null());
  EXPECT_EQ(summary["forecast"]["samples"], nlohmann::json({3, 0}));
  EXPECT_EQ(summary["tracking"]["measurements"], 3);
  EXPECT_EQ(summary["tracking"].size(), 8u);

  const nlohmann::json timing = nlohmann::json::parse(contents(log->timing_path()));
  EXPECT_EQ(timing["agents"][0]["name"], "alpha");
  EXPECT_EQ(timing["agents"][0]["compute_latency"]["max"], 4e-5);
  EXPECT_EQ(timing["agents"][0]["compute_cpu_latency"]["max"], 3e-5);
  EXPECT_EQ(timing["agents"][1]["compute_latency"]["count"], 0);
}

/// x(t) = 1 + 2 (t - 1), y = 3, z = (t - 1)^2 on [1, 1.25].
PlanRecord plan_with_candidate(bool committed) {
  TrajectoryPiece piece;
  piece.start_time = 1.0;
  piece.duration = 0.25;
  piece.position.col(0) = Vec3(1.0, 3.0, 0.0);
  piece.position(0, 1) = 2.0;
  piece.position(2, 2) = 1.0;
  PlanRecord plan;
  plan.time = 0.9;
  plan.agent = 0;
  plan.status = PlanStatus::exact;
  plan.committed = committed;
  plan.commit_time = 0.95;
  plan.reason = committed ? "" : "rejected by the planner's validation: too close";
  plan.trajectory = Trajectory({piece});
  return plan;
}

TEST_F(RunLogTest, CandidateRowsSampleTheTrajectoryToItsEnd) {
  const SyntheticRun run;
  const auto log = configured(dir("out"), {{"candidate_points", std::int64_t{6}}});
  log->begin_run(run.info);
  log->on_plan(plan_with_candidate(true));
  log->end_run(run.metrics);
  const Csv csv = read_csv(log->csv_path());
  ASSERT_EQ(csv.rows.size(), 7u);
  EXPECT_EQ(csv.rows[0].at("record"), "plan");  // the candidate follows its plan row
  const std::vector<CsvRow> samples = csv.of("candidate");
  ASSERT_EQ(samples.size(), 6u);  // evenly over [1, 1.25], ends included
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double t = number(samples[k], "t");
    EXPECT_NEAR(t, 1.0 + 0.05 * static_cast<double>(k), 1e-12);
    EXPECT_EQ(samples[k].at("agent"), "alpha");
    EXPECT_EQ(samples[k].at("k"), std::to_string(k));
    EXPECT_NEAR(number(samples[k], "x"), 1.0 + 2.0 * (t - 1.0), 1e-12);
    EXPECT_EQ(number(samples[k], "y"), 3.0);
    EXPECT_NEAR(number(samples[k], "z"), (t - 1.0) * (t - 1.0), 1e-12);
    EXPECT_EQ(samples[k].at("vx"), "");
    EXPECT_EQ(samples[k].at("extra"), k == 0 ? "0.95" : "");  // the decision time, once
  }
  EXPECT_EQ(number(samples.front(), "t"), 1.0);
  EXPECT_EQ(number(samples.back(), "t"), 1.25);  // exactly the end
}

TEST_F(RunLogTest, CandidatesParameterSelectsThePlans) {
  const SyntheticRun run;
  const std::map<std::string, std::size_t> expected = {{"all", 32}, {"committed", 16}, {"none", 0}};
  for (const auto& [choice, rows] : expected) {
    const auto log = configured(dir(choice), {{"candidates", choice}});
    log->begin_run(run.info);
    log->on_plan(plan_with_candidate(true));
    log->on_plan(plan_with_candidate(false));
    log->on_plan(run.plan);  // no trajectory: no candidate rows under any choice
    log->end_run(run.metrics);
    const Csv csv = read_csv(log->csv_path());
    EXPECT_EQ(csv.of("candidate").size(), rows) << choice;  // 16 samples by default
    EXPECT_EQ(csv.of("plan").size(), 3u) << choice;
  }
}

/// The candidate of plan_with_candidate with two hulls (a triangle, a tetrahedron) and a plane
/// from obstacle 4 for the second.
PlanRecord plan_with_geometry() {
  PlanRecord plan = plan_with_candidate(true);
  plan.geometry.hulls.push_back({1.0, 1.125, {Vec3(1, 3, 0), Vec3(1.25, 3, 0), Vec3(1.5, 3, 0.1)}});
  plan.geometry.hulls.push_back(
      {1.125, 1.25, {Vec3(1.25, 3, 0), Vec3(1.5, 3, 0), Vec3(1.5, 3.1, 0), Vec3(1.5, 3, 0.1)}});
  plan.geometry.planes.push_back({1, SeparatedFrom::obstacle, 4, Vec3(0, 1, 0), -3.5});
  plan.geometry.planes.push_back({0, SeparatedFrom::agent, 2, Vec3(0, 0, 1), -0.5});
  return plan;
}

TEST_F(RunLogTest, HullAndPlaneRowsFollowTheCandidateOfAPlanWithGeometry) {
  const SyntheticRun run;
  const auto log = configured(dir("out"), {{"candidate_points", std::int64_t{2}}});
  log->begin_run(run.info);
  log->on_plan(plan_with_geometry());
  log->on_plan(plan_with_candidate(false));  // no geometry: no rows
  log->end_run(run.metrics);
  const Csv csv = read_csv(log->csv_path());
  // plan, 2 candidate samples, 3 + 4 hull vertices, 2 planes; then the second plan's 3 rows.
  ASSERT_EQ(csv.rows.size(), 1u + 2u + 7u + 2u + 3u);
  EXPECT_EQ(csv.rows[2].at("record"), "candidate");
  EXPECT_EQ(csv.rows[3].at("record"), "hull");
  EXPECT_EQ(csv.rows[10].at("record"), "plane");
  EXPECT_EQ(csv.rows[12].at("record"), "plan");
  const std::vector<CsvRow> hulls = csv.of("hull");
  ASSERT_EQ(hulls.size(), 7u);
  EXPECT_EQ(hulls[0].at("t"), "1");
  EXPECT_EQ(hulls[0].at("agent"), "alpha");
  EXPECT_EQ(hulls[0].at("object"), "0");
  EXPECT_EQ(hulls[0].at("k"), "0");
  EXPECT_EQ(hulls[0].at("extra"), "1.125");
  EXPECT_EQ(hulls[2].at("z"), "0.1");
  EXPECT_EQ(hulls[5].at("t"), "1.125");
  EXPECT_EQ(hulls[5].at("object"), "1");
  EXPECT_EQ(hulls[5].at("k"), "2");
  EXPECT_EQ(number(hulls[5], "y"), 3.1);
  EXPECT_EQ(hulls[5].at("extra"), "1.25");
  EXPECT_EQ(hulls[5].at("vx"), "");
  const std::vector<CsvRow> planes = csv.of("plane");
  ASSERT_EQ(planes.size(), 2u);
  EXPECT_EQ(planes[0].at("t"), "1.125");
  EXPECT_EQ(planes[0].at("object"), "4");
  EXPECT_EQ(planes[0].at("k"), "1");
  EXPECT_EQ(planes[0].at("x"), "0");
  EXPECT_EQ(planes[0].at("y"), "1");
  // The point on the plane (y = 3.5) nearest the centroid of hull 1, (1.4375, 3.025, 0.025).
  EXPECT_EQ(number(planes[0], "vx"), 1.4375);
  EXPECT_NEAR(number(planes[0], "vy"), 3.5, 1e-12);
  EXPECT_EQ(number(planes[0], "vz"), 0.025);
  EXPECT_EQ(planes[0].at("cov_xx"), "");
  EXPECT_EQ(planes[0].at("extra"), "obstacle:1.25");
  EXPECT_EQ(planes[1].at("t"), "1");
  EXPECT_EQ(planes[1].at("extra"), "agent:1.125");
}

TEST_F(RunLogTest, APlaneNamingNoHullIsWrittenWithItsIntervalUnknown) {
  const SyntheticRun run;
  const auto log = configured(dir("out"));
  log->begin_run(run.info);
  PlanRecord plan = plan_with_geometry();
  plan.geometry.planes[0].hull = 5;
  log->on_plan(plan);
  log->end_run(run.metrics);
  const std::vector<CsvRow> planes = read_csv(log->csv_path()).of("plane");
  ASSERT_EQ(planes.size(), 2u);
  EXPECT_EQ(planes[0].at("t"), "nan");
  EXPECT_EQ(planes[0].at("k"), "");
  EXPECT_EQ(planes[0].at("extra"), "obstacle:nan");
  EXPECT_EQ(number(planes[0], "vy"), 3.5);  // the plane's point nearest the origin
  EXPECT_EQ(number(planes[0], "vx"), 0.0);
}

TEST_F(RunLogTest, AHoldIsOneSample) {
  const SyntheticRun run;
  const auto log = configured(dir("out"));
  log->begin_run(run.info);
  PlanRecord hold = plan_with_candidate(true);
  hold.trajectory = Trajectory::hold(2.0, Vec3(4.0, 5.0, 6.0));
  log->on_plan(hold);
  log->end_run(run.metrics);
  const std::vector<CsvRow> samples = read_csv(log->csv_path()).of("candidate");
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].at("k"), "0");
  EXPECT_EQ(number(samples[0], "t"), 2.0);
  EXPECT_EQ(number(samples[0], "z"), 6.0);
}

TEST_F(RunLogTest, RunInfoDescribesTheAgentsAndTheObstacleSizes) {
  SyntheticRun run;
  run.info.config_path = "configs/some.yaml";
  const auto log = configured(dir("out"));
  run.feed(*log);
  EXPECT_EQ(log->info_path(), dir("out") + "/run_info.json");
  const nlohmann::ordered_json info = nlohmann::ordered_json::parse(contents(log->info_path()));
  std::vector<std::string> keys;
  for (const auto& item : info.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"seed", "config", "step", "agents", "obstacles"}));
  EXPECT_EQ(info["seed"], 1234);
  EXPECT_EQ(info["config"], "configs/some.yaml");
  EXPECT_EQ(info["step"], 0.1);
  ASSERT_EQ(info["agents"].size(), 2u);
  EXPECT_EQ(info["agents"][1]["name"], "beta, \"the second\"");
  EXPECT_EQ(info["agents"][1]["radius"], 0.15);
  EXPECT_EQ(info["agents"][1]["goal"], nlohmann::ordered_json({0.0, 90.0, 0.0}));
  EXPECT_EQ(info["agents"][1]["predictor"], "kf");
  EXPECT_EQ(info["agents"][1]["planner"], "direct");
  ASSERT_EQ(info["obstacles"].size(), 2u);  // listed once, not once per step
  EXPECT_EQ(info["obstacles"][0]["id"], 7);
  EXPECT_EQ(info["obstacles"][1]["id"], 8);
  EXPECT_EQ(info["obstacles"][1]["half_extent"], nlohmann::ordered_json({0.15, 0.2, 2.0}));
}

TEST_F(RunLogTest, SummaryKeysAreInAFixedOrder) {
  const SyntheticRun run;
  const auto log = configured(dir("out"));
  run.feed(*log);
  const nlohmann::ordered_json summary =
      nlohmann::ordered_json::parse(contents(log->summary_path()));
  std::vector<std::string> keys;
  for (const auto& item : summary.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"seed", "completed", "failure", "duration", "success",
                                            "timed_out", "agents", "forecast", "tracking"}));
  EXPECT_EQ(summary["completed"], true);
  EXPECT_TRUE(summary["failure"].is_null());
}

TEST_F(RunLogTest, IdenticalRunsGiveByteIdenticalFiles) {
  const SyntheticRun run;
  const auto first = configured(dir("a"));
  run.feed(*first);
  const auto second = configured(dir("b"));
  run.feed(*second);
  EXPECT_EQ(contents(first->csv_path()), contents(second->csv_path()));
  EXPECT_EQ(contents(first->summary_path()), contents(second->summary_path()));
  EXPECT_EQ(contents(first->timing_path()), contents(second->timing_path()));
  EXPECT_EQ(contents(first->info_path()), contents(second->info_path()));
  // The same instance, configured again for a second run, starts its files afresh.
  first->configure(*resolve(first->parameters(), {}, nullptr), [&] {
    PluginContext context;
    context.output_directory = dir("a");
    return context;
  }());
  run.feed(*first);
  EXPECT_EQ(contents(first->csv_path()), contents(second->csv_path()));
}

TEST_F(RunLogTest, AnAbortedRunKeepsEveryRowAndItsSummarySaysWhy) {
  const SyntheticRun run;
  const auto log = configured(dir("out"));
  log->begin_run(run.info);
  for (const StepRecord& step : run.steps) log->on_step(step);
  log->on_plan(run.plan);
  RunMetrics so_far = run.metrics;
  so_far.duration = 0.2;
  log->abort_run(so_far, "predictor 'pof' (kf_cv) of agent alpha failed in forecast(): boom");
  log->cleanup();  // as the host does after: nothing is lost to it
  const Csv csv = read_csv(log->csv_path());
  EXPECT_EQ(csv.of("agent").size(), 6u);
  EXPECT_EQ(csv.of("plan").size(), 1u);
  const nlohmann::json summary = nlohmann::json::parse(contents(log->summary_path()));
  EXPECT_EQ(summary["completed"], false);
  EXPECT_EQ(summary["failure"],
            "predictor 'pof' (kf_cv) of agent alpha failed in forecast(): boom");
  EXPECT_EQ(summary["duration"], 0.2);
  EXPECT_TRUE(fs::exists(log->timing_path()));
}

TEST_F(RunLogTest, ARunAbortedBeforeItBeganStillGetsASummary) {
  const auto log = configured(dir("out"));
  RunMetrics nothing;
  nothing.seed = 9;
  log->abort_run(nothing, "sensing 's' (udp_mocap) failed in activate(): address in use");
  const nlohmann::json summary = nlohmann::json::parse(contents(log->summary_path()));
  EXPECT_EQ(summary["completed"], false);
  EXPECT_EQ(summary["seed"], 9);
  EXPECT_FALSE(fs::exists(log->csv_path()));
}

TEST_F(RunLogTest, AFileNameThatIsEmptyOrHasAFolderIsRefusedAtConfiguration) {
  for (const std::string& name : {std::string(), std::string("missing/run.csv"),
                                  std::string("/tmp/run.csv"), std::string("..")}) {
    try {
      configured(dir("out"), {{"csv_file", name}});
      ADD_FAILURE() << "csv_file \"" << name << "\" was accepted";
    } catch (const ConfigurationError& error) {
      EXPECT_NE(std::string(error.what()).find("csv_file must be a file name"), std::string::npos)
          << error.what();
    }
  }
  EXPECT_THROW(configured(dir("out"), {{"timing_file", std::string("summary.json")}}),
               ConfigurationError);
}

TEST_F(RunLogTest, TruthEveryThinsOnlyTheTruth) {
  const SyntheticRun run;
  const auto log = configured(dir("out"), {{"truth_every", std::int64_t{2}}});
  run.feed(*log);
  const Csv csv = read_csv(log->csv_path());
  EXPECT_EQ(csv.of("agent").size(), 4u);  // steps 0 and 2
  EXPECT_EQ(csv.of("obstacle").size(), 4u);
  EXPECT_EQ(csv.of("measurement").size(), 3u);
  EXPECT_EQ(number(csv.of("agent")[2], "t"), 0.2);
}

TEST_F(RunLogTest, MeasurementsCanBeLeftOut) {
  const SyntheticRun run;
  const auto log = configured(dir("out"), {{"measurements", false}});
  run.feed(*log);
  const Csv csv = read_csv(log->csv_path());
  EXPECT_TRUE(csv.of("measurement").empty());
  EXPECT_EQ(csv.of("agent").size(), 6u);  // the rest as before
  EXPECT_EQ(csv.of("forecast").size(), 4u);
}

TEST_F(RunLogTest, ForecastEndsKeepsTheFirstAndLastPoint) {
  const SyntheticRun run;
  const auto log = configured(dir("out"), {{"forecast_points", std::string("ends")}});
  run.feed(*log);
  const std::vector<CsvRow> forecast = read_csv(log->csv_path()).of("forecast");
  ASSERT_EQ(forecast.size(), 2u);
  EXPECT_EQ(forecast[0].at("k"), "0");
  EXPECT_EQ(forecast[1].at("k"), "3");
}

TEST_F(RunLogTest, CustomFileNames) {
  const SyntheticRun run;
  const auto log = configured(dir("out"), {{"csv_file", std::string("log.csv")},
                                           {"summary_file", std::string("s.json")},
                                           {"timing_file", std::string("t.json")},
                                           {"info_file", std::string("i.json")}});
  run.feed(*log);
  EXPECT_TRUE(fs::exists(dir("out/i.json")));
  EXPECT_TRUE(fs::exists(dir("out/log.csv")));
  EXPECT_TRUE(fs::exists(dir("out/s.json")));
  EXPECT_TRUE(fs::exists(dir("out/t.json")));
}

// A regular file where the directory should be: no permission trick, so it fails as root too.
TEST_F(RunLogTest, UnusableDirectoryIsAConfigurationErrorNamingIt) {
  fs::create_directories(root_);
  std::ofstream(root_ / "blocker") << "not a directory";
  for (const std::string& directory : {dir("blocker"), dir("blocker/run0")}) {
    try {
      configured(directory);
      ADD_FAILURE() << "expected a ConfigurationError for " << directory;
    } catch (const ConfigurationError& error) {
      EXPECT_NE(std::string(error.what()).find(directory), std::string::npos) << error.what();
    }
  }
}

// Issue 15, point 4: a step of 1e-9 s or 100000 obstacles wrote gigabytes within a minute.
TEST_F(RunLogTest, RefusesARunWhoseTruthRowsWouldExceedTheOutputLimit) {
  RunBounds run;
  run.steps = 999;
  run.agents = 4;
  // (999 + 1) steps x 4 agents x 160 bytes = 640000 bytes of truth rows.
  EXPECT_DOUBLE_EQ(detail::estimated_truth_bytes(run, 0, 1), 640000.0);
  EXPECT_DOUBLE_EQ(detail::estimated_truth_bytes(run, 0, 10), 100 * 4 * 160.0);
  run.limits.max_output_bytes = 640000;
  EXPECT_NO_THROW(configured(dir("out"), {}, run));
  run.limits.max_output_bytes = 639999;
  try {
    configured(dir("out"), {}, run);
    FAIL() << "expected a ConfigurationError";
  } catch (const ConfigurationError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("999 steps of 4 agent(s) and 0 obstacle(s), every 1 step(s), would write "
                        "about 6.4e+05 bytes of truth rows, more than limits.max_output_bytes "
                        "(639999)"),
              std::string::npos)
        << error.what();
  }
  EXPECT_NO_THROW(configured(dir("out"), {{"truth_every", std::int64_t{2}}}, run));
}

TEST_F(RunLogTest, UnwritableFileIsAnErrorNamingIt) {
  const auto log = configured(dir("out"));
  fs::create_directories(dir("out/run.csv"));  // a directory where the file should go
  try {
    log->begin_run(SyntheticRun().info);
    FAIL() << "expected a runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(dir("out/run.csv")), std::string::npos)
        << error.what();
  }
}

TEST_F(RunLogTest, AgentOutsideTheRunIsAnError) {
  const SyntheticRun run;
  const auto log = configured(dir("out"));
  log->begin_run(run.info);
  PlanRecord plan;
  plan.agent = 5;
  EXPECT_THROW(log->on_plan(plan), std::invalid_argument);
}

TEST_F(RunLogTest, CallsOutsideARunAreProgrammingErrors) {
  const auto log = configured(dir("out"));
  EXPECT_THROW(log->on_step(StepRecord{}), std::logic_error);
  EXPECT_THROW(log->end_run(RunMetrics{}), std::logic_error);
}

TEST(RunLog, ConformsToTheOutputContract) {
  RunLog log;
  testing::expect_output_conforms(log);
}

}  // namespace
}  // namespace foresight
