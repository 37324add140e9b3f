// The `crazyswarm` plugin end to end over a scripted run: it exports what the host's splicing
// flies, its stream keeps the rate with no gap, and it refuses flights that cannot be flown.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "crazyswarm_test_support.hpp"
#include "foresight/errors.hpp"
#include "foresight/septic_hermite.hpp"
#include "foresight/testing/output_conformance.hpp"

namespace foresight::crazyswarm {
namespace {

using testing::Cubic;
using ::testing::HasSubstr;

std::vector<std::vector<double>> setpoint_rows(const std::filesystem::path& csv) {
  std::vector<std::vector<double>> rows;
  std::istringstream lines(testing::read_text(csv));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "t,x,y,z,vx,vy,vz,ax,ay,az,yaw,wx,wy,wz");
  while (std::getline(lines, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(CrazyswarmOutput, TheFlownTrajectoryIsTheHostsSplice) {
  testing::ScratchDirectory scratch;
  auto output = testing::configured_output(scratch.path(), {});
  const Cubic cubic = Cubic::from_rest(0.05);
  const Vec3 start = cubic.position(0.05);
  output->begin_run(testing::one_agent_run(start));
  const Trajectory first = testing::cubic_in_pieces(cubic, 0.05, 3, 0.5);
  Cubic other = cubic;
  other.c3 = Vec3(0.01, 0.0, 0.0);
  PlanRecord record;
  record.committed = true;
  record.trajectory = first;
  output->on_plan(record);
  record.committed = false;  // a refused candidate changes nothing
  record.trajectory = testing::cubic_in_pieces(other, 0.3, 2, 0.5);
  output->on_plan(record);
  const Trajectory expected = Trajectory::hold(0.0, start).spliced(0.05, first);
  ASSERT_EQ(output->flown(0).pieces().size(), expected.pieces().size());
  for (double t = 0.0; t < 1.6; t += 0.05)
    EXPECT_EQ(output->flown(0).position(t), expected.position(t));
}

TEST(CrazyswarmOutput, StreamsAtTheConfiguredRateWithoutGapsAndWritesTheUploadFiles) {
  testing::ScratchDirectory scratch;
  auto output = testing::configured_output(scratch.path(), {{"stream_rate", 25.0}});
  const Cubic cubic = Cubic::from_rest(0.05);
  const Trajectory plan = testing::cubic_in_pieces(cubic, 0.05, 4, 0.5);
  testing::fly(*output, cubic.position(0.05), plan, 3.0);
  const std::filesystem::path directory = scratch.path() / "crazyswarm";

  const auto rows = setpoint_rows(directory / "cf1/setpoints.csv");
  ASSERT_EQ(rows.size(), 76u) << "25 Hz over [0, 3] s";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_DOUBLE_EQ(rows[i][0], static_cast<double>(i) / 25.0)
        << "on the grid k / rate: no gap, no drift";
    const double t = rows[i][0];
    const Vec3 expected = t < 0.05   ? cubic.position(0.05)
                          : t > 2.05 ? cubic.position(2.05)
                                     : cubic.position(t);
    EXPECT_NEAR(rows[i][1], expected.x(), 1e-12);
    EXPECT_NEAR(rows[i][2], expected.y(), 1e-12);
    if (t > 0.05 && t < 2.05) {
      EXPECT_NEAR(rows[i][4], cubic.velocity(t).x(), 1e-12);
    }
  }

  const nlohmann::json plan_json =
      nlohmann::json::parse(testing::read_text(directory / "upload_plan.json"));
  EXPECT_EQ(plan_json["firmware"]["memory_bytes"], 4096);
  const auto& agent = plan_json["agents"].at(0);
  EXPECT_EQ(agent["agent"], "cf1");
  EXPECT_EQ(agent["crazyflie_id"], 1);
  const auto& segment = agent["segments"].at(0);
  EXPECT_EQ(segment["trajectory_id"], 0);
  EXPECT_EQ(segment["piece_offset"], 0);
  EXPECT_EQ(segment["relative"], false);
  EXPECT_EQ(segment["pieces"], 5) << "the rest until 0.05 s, then the plan's 4 pieces";
  const testing::CsvFile csv = testing::read_uav_trajectory_csv(
      testing::read_text(directory / segment["file"].get<std::string>()));
  EXPECT_EQ(csv.pieces.size(), 5u);
  EXPECT_NEAR(csv.duration(), segment["duration"].get<double>(), 1e-12);

  const std::string swarm = testing::read_text(directory / "crazyflies.yaml");
  EXPECT_THAT(swarm, HasSubstr("- id: 1"));
  EXPECT_THAT(swarm, HasSubstr("channel: 80"));
  const std::string swarm2 = testing::read_text(directory / "crazyflies_crazyswarm2.yaml");
  EXPECT_THAT(swarm2, HasSubstr("fileversion: 3"));
  EXPECT_THAT(swarm2, HasSubstr("uri: radio://0/80/2M/E7E7E7E701"));
}

TEST(CrazyswarmOutput, ALongFlightIsSegmentedUnderTheConfiguredLimits) {
  testing::ScratchDirectory scratch;
  auto output = testing::configured_output(scratch.path(), {{"mode", std::string("upload")},
                                                            {"max_pieces", std::int64_t{10}},
                                                            {"trajectory_ids", std::int64_t{10}}});
  const Cubic cubic = Cubic::from_rest(0.05);
  testing::fly(*output, cubic.position(0.05), testing::cubic_in_pieces(cubic, 0.05, 20, 0.1), 2.1);
  const nlohmann::json plan =
      nlohmann::json::parse(testing::read_text(scratch.path() / "crazyswarm/upload_plan.json"));
  const auto& segments = plan["agents"][0]["segments"];
  // 21 pieces of 0.1 s in halves of 5, each segment with 0.2 s (2 pieces) of the next one's path
  // past its handover: 7 segments of 3 pieces (the last without a continuation).
  ASSERT_EQ(segments.size(), 7u);
  int pieces = 0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const auto& segment = segments[k];
    EXPECT_LE(segment["pieces"].get<int>(), 5) << "a segment and its continuation fit a half";
    EXPECT_LT(segment["trajectory_id"].get<int>(), 10);
    pieces += segment["pieces"].get<int>() - (k + 1 < segments.size() ? 2 : 0);
  }
  EXPECT_EQ(pieces, 21);
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "crazyswarm/cf1/setpoints.csv"))
      << "mode upload";
}

TEST(CrazyswarmOutput, AFlightLeavingTheArenaIsRefused) {
  testing::ScratchDirectory scratch;
  auto output = testing::configured_output(scratch.path(),
                                           {{"mode", std::string("upload")},
                                            {"arena_min", std::vector<double>{-1.0, -1.0, 0.0}},
                                            {"arena_max", std::vector<double>{1.2, 1.0, 2.0}}});
  // x = 0.5 + 0.08 (t - 0.05)^3 reaches 1.15 = 1.2 - radius at t = 2.060 s: the 0.01 s check
  // finds it at 2.070 s.
  const Cubic cubic = Cubic::from_rest(0.05);
  EXPECT_THAT(
      [&] {
        testing::fly(*output, cubic.position(0.05), testing::cubic_in_pieces(cubic, 0.05, 4, 0.6),
                     2.5);
      },
      ::testing::ThrowsMessage<std::runtime_error>(
          HasSubstr("cf1 leaves the arena at t = 2.070 s: x = 1.15")));
}

TEST(CrazyswarmOutput, ASetpointOutsideTheInt16RangeStopsTheStream) {
  testing::ScratchDirectory scratch;
  auto output = testing::configured_output(scratch.path(), {{"mode", std::string("stream")}});
  Cubic fast;
  fast.c1 = Vec3(40.0, 0.0, 0.0);
  EXPECT_THAT(
      [&] {
        testing::fly(*output, fast.position(0.05), testing::cubic_in_pieces(fast, 0.05, 2, 0.5),
                     1.0);
      },
      ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("velocity x = 39.99")));
}

/// From rest at `from` to rest 1 m further along x in 2 s, from t = 0.05.
Trajectory metre_at_rest(const Vec3& from) {
  TrajectoryPoint a;
  a.position = from;
  TrajectoryPoint b;
  b.position = from + Vec3::UnitX();
  return Trajectory({septic_hermite_piece(a, b, 0.05, 2.0)});
}

nlohmann::json verdict_in(const std::filesystem::path& scratch) {
  return nlohmann::json::parse(
      testing::read_text(scratch / "crazyswarm/upload_plan.json"))["verdict"];
}

TEST(CrazyswarmOutput, AFlightEndingAtItsGoalAtRestAfterASuccessfulRunIsFlyable) {
  testing::ScratchDirectory scratch;
  auto output =
      testing::configured_output(scratch.path(), {{"v_max", std::vector<double>{1.2, 1, 1}},
                                                  {"a_max", std::vector<double>{2, 2, 2}},
                                                  {"j_max", std::vector<double>{7, 7, 7}}});
  testing::fly(*output, Vec3(0, 0, 1), metre_at_rest(Vec3(0, 0, 1)), 2.5);
  const nlohmann::json verdict = verdict_in(scratch.path());
  EXPECT_TRUE(verdict["flyable"]) << verdict.dump(2);
  EXPECT_TRUE(verdict["ends_at_goal"]);
  EXPECT_EQ(verdict["limits_respected"], true);
  // The septic rest-to-rest metre in 2 s peaks at 35/16 x 0.5 = 1.09 m/s (2.19 x 0.5), 1.88 m/s^2
  // and 6.56 m/s^3.
  testing::ScratchDirectory strict;
  auto slow = testing::configured_output(strict.path(), {{"v_max", std::vector<double>{0.5, 1, 1}},
                                                         {"a_max", std::vector<double>{2, 2, 2}},
                                                         {"j_max", std::vector<double>{7, 7, 7}}});
  testing::fly(*slow, Vec3(0, 0, 1), metre_at_rest(Vec3(0, 0, 1)), 2.5);
  const nlohmann::json broken = verdict_in(strict.path());
  EXPECT_FALSE(broken["flyable"]);
  EXPECT_EQ(broken["limits_respected"], false);
  EXPECT_THAT(broken["reasons"].dump(), HasSubstr("exceeds its limits by a factor 2.18"));
}

TEST(CrazyswarmOutput, ACollidingRunOrAFlightShortOfItsGoalIsMarkedNotFlyable) {
  testing::ScratchDirectory scratch;
  auto output = testing::configured_output(scratch.path(), {{"mode", std::string("upload")}});
  RunMetrics collided = testing::succeeded();
  collided.success = false;
  collided.agents[0].success = false;
  collided.agents[0].obstacle_collisions = 2;
  collided.agents[0].min_obstacle_clearance = -0.04;
  testing::fly(*output, Vec3(0, 0, 1), metre_at_rest(Vec3(0, 0, 1)), 2.5, collided);
  const nlohmann::json verdict = verdict_in(scratch.path());
  EXPECT_FALSE(verdict["flyable"]);
  EXPECT_FALSE(verdict["success"]);
  EXPECT_EQ(verdict["obstacle_collisions"], 2);
  EXPECT_EQ(verdict["min_obstacle_clearance"], -0.04);
  EXPECT_EQ(verdict["limits_respected"], nullptr) << "no limits given";
  EXPECT_THAT(verdict["reasons"][0].get<std::string>(),
              HasSubstr("the run failed: 1 of 1 agents reached the goal, 2 obstacle"));
  // A flight that stops 5 cm short of the goal.
  testing::ScratchDirectory short_of;
  auto second = testing::configured_output(short_of.path(), {{"mode", std::string("upload")}});
  RunInfo info = testing::one_agent_run(Vec3(0, 0, 1), Vec3(1.05, 0, 1));
  second->begin_run(info);
  PlanRecord record;
  record.committed = true;
  record.trajectory = metre_at_rest(Vec3(0, 0, 1));
  second->on_plan(record);
  second->end_run(testing::succeeded());
  EXPECT_THAT(verdict_in(short_of.path())["reasons"].dump(),
              HasSubstr("cf1's flight ends 0.050 m from its goal at 0.000 m/s"));
}

TEST(CrazyswarmOutput, ARefusedRunLeavesNoPlanBehindNotEvenAnEarlierRunsFiles) {
  testing::ScratchDirectory scratch;
  const std::filesystem::path directory = scratch.path() / "crazyswarm";
  {
    auto good = testing::configured_output(scratch.path(), {});
    testing::fly(*good, Vec3(0, 0, 1), metre_at_rest(Vec3(0, 0, 1)), 2.5);
    good->deactivate();
  }
  ASSERT_TRUE(std::filesystem::exists(directory / "upload_plan.json"));
  ASSERT_TRUE(std::filesystem::exists(directory / "cf1/segment_0.csv"));
  // The same folder, a flight that leaves the arena: refused in the stream at t = 1.2 s.
  auto refused = testing::configured_output(scratch.path(),
                                            {{"arena_min", std::vector<double>{-1.0, -1.0, 0.0}},
                                             {"arena_max", std::vector<double>{0.6, 1.0, 2.0}}});
  EXPECT_THROW(testing::fly(*refused, Vec3(0, 0, 1), metre_at_rest(Vec3(0, 0, 1)), 2.5),
               std::runtime_error);
  refused->deactivate();  // what the host does after a failed run
  EXPECT_FALSE(std::filesystem::exists(directory)) << "the earlier run's plan is gone";
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / ".crazyswarm.partial"))
      << "and no half-written folder stays";
}

TEST(CrazyswarmOutput, TheRawPiecesBesideEachCsvAreThePackedPieces) {
  testing::ScratchDirectory scratch;
  auto output = testing::configured_output(scratch.path(), {{"mode", std::string("upload")}});
  testing::fly(*output, Vec3(0, 0, 1), metre_at_rest(Vec3(0, 0, 1)), 2.5);
  const nlohmann::json segment = nlohmann::json::parse(testing::read_text(
      scratch.path() / "crazyswarm/upload_plan.json"))["agents"][0]["segments"][0];
  const std::string raw =
      testing::read_text(scratch.path() / "crazyswarm" / segment["raw"].get<std::string>());
  EXPECT_EQ(raw.size(), segment["bytes"].get<std::size_t>());
  EXPECT_EQ(raw.size(), 132u * segment["pieces"].get<std::size_t>());
}

TEST(CrazyswarmOutput, InconsistentParametersAreConfigurationErrors) {
  testing::ScratchDirectory scratch;
  EXPECT_THAT(
      [&] {
        testing::configured_output(scratch.path(), {{"arena_min", std::vector<double>{0, 0, 0}}});
      },
      ::testing::ThrowsMessage<ConfigurationError>(
          HasSubstr("arena_min and arena_max must be given together")));
  EXPECT_THAT(
      [&] {
        testing::configured_output(scratch.path(), {{"arena_min", std::vector<double>{0, 0, 0}},
                                                    {"arena_max", std::vector<double>{1, 0, 1}}});
      },
      ::testing::ThrowsMessage<ConfigurationError>(HasSubstr("axis y")));
  EXPECT_THAT(
      [&] {
        testing::configured_output(scratch.path(), {{"mode", std::string("upload")},
                                                    {"bridge_host", std::string("localhost")}});
      },
      ::testing::ThrowsMessage<ConfigurationError>(HasSubstr("mode upload")));
  for (const char* directory : {".", "../elsewhere", "/tmp/crazyswarm", "a/../.."})
    EXPECT_THAT(
        [&] {
          testing::configured_output(scratch.path(), {{"directory", std::string(directory)}});
        },
        ::testing::ThrowsMessage<ConfigurationError>(
            HasSubstr("directory must be a folder inside the run's output directory")))
        << directory;
  EXPECT_THAT(
      [&] {
        testing::configured_output(scratch.path(), {{"v_max", std::vector<double>{1, 1, 1}}});
      },
      ::testing::ThrowsMessage<ConfigurationError>(
          HasSubstr("v_max, a_max and j_max must be given together")));
  std::vector<ParamIssue> issues;
  EXPECT_FALSE(resolve(CrazyswarmOutput().parameters(), {{"stream_rate", 5.0}}, &issues));
}

// Issue 15: the setpoint stream of a long run is held and written whole; it is bounded by the
// run's limits.max_output_bytes.
TEST(CrazyswarmOutput, AStreamLargerThanTheOutputLimitIsRefused) {
  testing::ScratchDirectory scratch;
  RunBounds run;  // 60 s, 1 agent: 6001 setpoints at 100 Hz, at most 350 bytes each
  run.limits.max_output_bytes = 6001 * 350;
  EXPECT_NO_THROW(testing::configured_output(scratch.path(), {}, nullptr, run));
  run.limits.max_output_bytes = 6001 * 350 - 1;
  EXPECT_THAT([&] { testing::configured_output(scratch.path(), {}, nullptr, run); },
              ::testing::ThrowsMessage<ConfigurationError>(
                  HasSubstr("more than limits.max_output_bytes (2100349)")));
  EXPECT_NO_THROW(
      testing::configured_output(scratch.path(), {{"mode", std::string("upload")}}, nullptr, run));
}

TEST(CrazyswarmOutput, ConformsToTheOutputContract) {
  CrazyswarmOutput output;
  foresight::testing::expect_output_conforms(output);
}

}  // namespace
}  // namespace foresight::crazyswarm
