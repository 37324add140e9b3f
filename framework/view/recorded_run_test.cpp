#include "view/recorded_run.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "view/view_error.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

constexpr const char* kRunLogHeader =
    "record,t,agent,object,k,x,y,z,vx,vy,vz,cov_xx,cov_xy,cov_xz,cov_yy,cov_yz,cov_zz,extra\n";

constexpr const char* kRunInfo = R"({
  "seed": 7, "config": "configs/x.yaml", "step": 0.01,
  "agents": [
    {"name": "uav0", "radius": 0.15, "start": [0, 0, 1], "goal": [10, 0, 1], "predictor": "pof", "planner": "mader"},
    {"name": "uav1", "radius": 0.2, "start": [0, 5, 1], "goal": [10, 5, 1], "predictor": "pof", "planner": "mader"}
  ],
  "obstacles": [{"id": 3, "half_extent": [0.15, 0.15, 0.15]}, {"id": 9, "half_extent": [0.5, 0.5, 1]}]
})";

/// A forecast of 3 points (k = 0, 1, 2) of `object` by `agent`, made at t.
std::string forecast_rows(const std::string& agent, int object, double t) {
  std::string rows;
  for (int k = 0; k < 3; ++k)
    rows += "forecast," + std::to_string(t + 0.1 * k) + "," + agent + "," + std::to_string(object) +
            "," + std::to_string(k) + ",5," + std::to_string(k) +
            ",1,,,,0.01,0,0,0.02,0,0.03,0.3\n";
  return rows;
}

class RecordedRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ = fs::temp_directory_path() /
            ("foresight_recorded_run_test_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  /// A run directory with run.csv = header + `rows` and the other files as given.
  std::string run(const std::string& rows, const std::string& info = kRunInfo,
                  bool with_timing = true) const {
    std::ofstream(root_ / "run.csv") << kRunLogHeader << rows;
    std::ofstream(root_ / "run_info.json") << info;
    std::ofstream(root_ / "summary.json") << R"({"seed": 7, "success": true, "agents": []})";
    if (with_timing) std::ofstream(root_ / "timing.json") << R"({"seed": 7, "agents": []})";
    return root_.string();
  }

  std::string error_of(const std::string& rows, const std::string& info = kRunInfo) const {
    try {
      read_recorded_run(run(rows, info));
    } catch (const ViewError& error) {
      return error.what();
    }
    return "no error";
  }

  std::string csv() const { return (root_ / "run.csv").string(); }

  fs::path root_;
};

TEST_F(RecordedRunTest, ReadsWhatTheRunLogHolds) {
  const std::string rows =
      "agent,0,uav0,,,0,0,1,1,0,0,,,,,,,\n"
      "agent,0,uav1,,,0,5,1,0,0,0,,,,,,,\n"
      "obstacle,0,,3,,5,1,1,0,-1,0,,,,,,,\n"
      "obstacle,0,,9,,8,8,1,0,0,0,,,,,,,\n"
      "measurement,0,,3,,5.1,1,1,,,,0.04,0,0,0.04,0,0.04,\n"
      "estimate,0,uav0,3,,5,1,1,,,,,,,,,,a record kind this reader does not know\n" +
      forecast_rows("uav0", 3, 0.0) +
      "plan,0,uav0,,,,,,,,,,,,,,,exact:committed\n"
      "candidate,0.05,uav0,,0,0.05,0,1,,,,,,,,,,0.05\n"
      "candidate,0.15,uav0,,1,0.15,0,1,,,,,,,,,,\n"
      "plan,0,uav1,,,,,,,,,,,,,,,\"infeasible:kept: no solution (infeasible): boxed in, x\"\n"
      "agent,0.01,uav0,,,0.01,0,1,1,0,0,,,,,,,\n"
      "agent,0.01,uav1,,,0,5,1,0,0,0,,,,,,,\n"
      "obstacle,0.01,,3,,5,0.99,1,0,-1,0,,,,,,,\n"
      "obstacle,0.01,,9,,8,8,1,0,0,0,,,,,,,\n";
  const RecordedRun r = read_recorded_run(run(rows));
  EXPECT_EQ(r.seed, 7u);
  EXPECT_EQ(r.config, "configs/x.yaml");
  EXPECT_EQ(r.step, 0.01);
  ASSERT_EQ(r.agents.size(), 2u);
  EXPECT_EQ(r.agents[1].name, "uav1");
  EXPECT_EQ(r.agents[1].radius, 0.2);
  EXPECT_EQ(r.agents[1].goal, Vec3(10, 5, 1));
  EXPECT_EQ(r.agents[0].predictor, "pof");
  EXPECT_EQ(r.agents[0].truth.times, (std::vector<double>{0.0, 0.01}));
  EXPECT_EQ(r.agents[0].truth.positions[1], Vec3(0.01, 0, 1));
  EXPECT_EQ(r.agents[0].truth.velocities[1], Vec3(1, 0, 0));
  ASSERT_EQ(r.obstacles.size(), 2u);
  EXPECT_EQ(r.obstacles[1].half_extent, Vec3(0.5, 0.5, 1));
  EXPECT_EQ(r.obstacles[0].truth.positions[1], Vec3(5, 0.99, 1));
  ASSERT_EQ(r.forecasts.size(), 1u);
  const RecordedForecast& f = r.forecasts[0];
  EXPECT_EQ(f.agent, 0u);
  EXPECT_EQ(f.obstacle, 3);
  EXPECT_EQ(f.start_time, 0.0);
  ASSERT_EQ(f.hypotheses.size(), 1u);  // today's run logs hold one hypothesis
  EXPECT_EQ(f.hypotheses[0].weight, 1.0);
  EXPECT_EQ(f.hypotheses[0].means[2], Vec3(5, 2, 1));
  EXPECT_NEAR(f.hypotheses[0].times[2], 0.2, 1e-12);
  EXPECT_EQ(f.hypotheses[0].covariances[1](1, 1), 0.02);
  ASSERT_EQ(r.plans.size(), 2u);
  EXPECT_EQ(r.plans[0].status, "exact");
  EXPECT_TRUE(r.plans[0].committed);
  EXPECT_EQ(r.plans[0].decided, 0.05);
  EXPECT_EQ(r.plans[0].samples.size(), 2u);
  EXPECT_EQ(r.plans[0].sample_times[1], 0.15);
  EXPECT_EQ(r.plans[1].agent, 1u);
  EXPECT_EQ(r.plans[1].status, "infeasible");
  EXPECT_FALSE(r.plans[1].committed);
  EXPECT_EQ(r.plans[1].reason, "no solution (infeasible): boxed in, x");
  EXPECT_FALSE(r.plans[1].decided);
  EXPECT_TRUE(r.plans[1].samples.empty());
  EXPECT_EQ(r.summary["success"], true);
  EXPECT_EQ(r.timing["seed"], 7);
  EXPECT_EQ(r.agent_index("uav1"), 1u);
  EXPECT_EQ(r.obstacle_index(9), 1u);
  EXPECT_FALSE(r.obstacle_index(4));
}

TEST_F(RecordedRunTest, WithoutAWorldObstaclesAreKnownByTheirForecasts) {
  const std::string no_world = R"({"seed": 7, "config": "c.yaml", "step": 0.01, "agents": [
    {"name": "uav0", "radius": 0.15, "start": [0, 0, 1], "goal": [10, 0, 1], "predictor": "pof", "planner": "mader"}],
    "obstacles": []})";
  const RecordedRun r = read_recorded_run(run(forecast_rows("uav0", 42, 0.0), no_world));
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_EQ(r.obstacles[0].id, 42);
  EXPECT_TRUE(r.obstacles[0].truth.times.empty());
  ASSERT_EQ(r.forecasts.size(), 1u);
  EXPECT_EQ(error_of("obstacle,0,,42,,5,1,1,0,-1,0,,,,,,,\n", no_world),
            csv() + ":2: obstacle 42 is not one of the run's obstacles in run_info.json");
}

TEST_F(RecordedRunTest, TimingIsOptional) {
  const RecordedRun r = read_recorded_run(run("", kRunInfo, false));
  EXPECT_TRUE(r.timing.is_null());
}

TEST_F(RecordedRunTest, ForecastIntervalKeepsOneForecastAPairPerInterval) {
  std::string rows;
  for (int i = 0; i < 10; ++i) {
    rows += forecast_rows("uav0", 3, 0.1 * i);
    rows += forecast_rows("uav0", 9, 0.1 * i);
  }
  ReadOptions every_third;
  every_third.forecast_interval = 0.3;
  const RecordedRun r = read_recorded_run(run(rows), every_third);
  ASSERT_EQ(r.forecasts.size(), 8u);  // t = 0, 0.3, 0.6, 0.9 for each obstacle
  EXPECT_NEAR(r.forecasts[2].start_time, 0.3, 1e-12);
  EXPECT_EQ(r.forecasts[2].obstacle, 3);
  EXPECT_EQ(r.forecasts[2].hypotheses[0].means.size(), 3u);  // a kept forecast keeps its points
  EXPECT_EQ(read_recorded_run(run(rows)).forecasts.size(), 20u);
}

TEST_F(RecordedRunTest, RowsThatDoNotFitTheRunAreErrorsWithTheirLine) {
  EXPECT_EQ(error_of("agent,0,uav7,,,0,0,1,1,0,0,,,,,,,\n"),
            csv() + ":2: agent 'uav7' is not one of the run's agents in run_info.json");
  EXPECT_EQ(error_of("obstacle,0,,4,,5,1,1,0,-1,0,,,,,,,\n"),
            csv() + ":2: obstacle 4 is not one of the run's obstacles in run_info.json");
  EXPECT_EQ(error_of("agent,0.1,uav0,,,0,0,1,1,0,0,,,,,,,\nagent,0.1,uav0,,,0,0,1,1,0,0,,,,,,,\n"),
            csv() + ":3: t = 0.1 is not after the previous row's t = 0.1 of the same agent");
  EXPECT_EQ(error_of("agent,0.1,uav0,,,0,0,1,,,,,,,,,,\n"),
            csv() + ":2: a truth row needs x..z and vx..vz");
  EXPECT_EQ(error_of("forecast,0.1,uav0,3,1,5,0,1,,,,0.01,0,0,0.02,0,0.03,0.3\n"),
            csv() + ":2: forecast row with k = 1 before any k = 0 row of agent uav0, obstacle 3");
  EXPECT_EQ(error_of("candidate,0.1,uav0,,0,0,0,1,,,,,,,,,,0.1\n"),
            csv() + ":2: a candidate row before any plan row of its agent");
  EXPECT_EQ(error_of("plan,0,uav0,,,,,,,,,,,,,,,exact:committed\n"
                     "candidate,0.1,uav0,,0,0,0,1,,,,,,,,,,soon\n"),
            csv() + ":3: the first candidate row's extra is 'soon', not a time");
  EXPECT_EQ(error_of("plan,0,uav0,,,,,,,,,,,,,,,exact:committed\n"
                     "candidate,0.1,uav0,,0,0,0,1,,,,,,,,,,0.1\n"
                     "candidate,0.3,uav0,,2,0,0,1,,,,,,,,,,\n"),
            csv() + ":4: candidate sample k = 2 follows 1 samples");
  EXPECT_EQ(error_of("plan,0,uav0,,,,,,,,,,,,,,,exact\n"),
            csv() + ":2: a plan row's extra is not status:outcome");
  EXPECT_EQ(error_of("plan,0,uav0,,,,,,,,,,,,,,,exact:maybe\n"),
            csv() + ":2: a plan row's outcome is 'maybe', not committed or kept: ...");
}

TEST_F(RecordedRunTest, MissingOrMalformedFilesAreNamed) {
  EXPECT_EQ(error_of("", R"({"seed": 7, "step": 0.01, "agents": [], "obstacles": []})"),
            (root_ / "run_info.json").string() + ": 'config' is missing or not a string");
  EXPECT_EQ(error_of("", R"({"seed": 7,)")
                .find((root_ / "run_info.json").string() + " is not valid JSON"),
            0u);
  fs::remove(root_ / "run_info.json");
  try {
    read_recorded_run(root_.string());
    FAIL();
  } catch (const ViewError& error) {
    EXPECT_NE(std::string(error.what()).find("no run_info.json"), std::string::npos);
  }
  const std::string empty = (root_ / "empty").string();
  fs::create_directories(empty);
  try {
    read_recorded_run(empty);
    FAIL();
  } catch (const ViewError& error) {
    EXPECT_EQ(std::string(error.what()), empty +
                                             " holds no run.csv: it is not the output "
                                             "directory of a run with a run_log output");
  }
  EXPECT_THROW(read_recorded_run((root_ / "nowhere").string()), ViewError);
}

}  // namespace
}  // namespace foresight
