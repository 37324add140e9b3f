// The Crazyflie arena (configs/arena_crazyflie.yaml) as it would be flown, over its seeds: every
// exported flight ends at the goal at rest (the final approach); the obstacle drones' CSVs follow
// the world's truth; every Crazyflie's segments, flown through the firmware mirror (float32 time
// and evaluation) with every start late or early by up to the handover bound, fly the plan
// delayed by that start's offset; and a refused run leaves no upload plan behind, not even an
// earlier run's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bridge_test_support.hpp"
#include "config/pipeline_spec.hpp"
#include "crazyswarm_test_support.hpp"
#include "firmware_mirror_test_support.hpp"
#include "loader/boundary.hpp"
#include "loader/plugin_registry.hpp"
#include "runtime/pipeline.hpp"
#include "runtime/run_loop.hpp"

namespace foresight {
namespace {

namespace cs = crazyswarm::testing;
using ::testing::HasSubstr;

constexpr int kSeeds = 10;
#if defined(__SANITIZE_ADDRESS__)
constexpr int kSeedsRun = 3;  // the sanitizer pass looks for memory errors on the same paths
#else
constexpr int kSeedsRun = kSeeds;
#endif

const char* const kArena = FORESIGHT_SOURCE_DIR "/configs/arena_crazyflie.yaml";

class ArenaFlight : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry();
    registry_->scan(plugin_search_path({}));
  }
  static void TearDownTestSuite() {
    delete registry_;
    registry_ = nullptr;
  }

  /// Runs `spec` with `seed` into `directory`; the pipeline stays (its world) for the checks.
  static Pipeline run(const PipelineSpec& spec, std::uint64_t seed,
                      const std::filesystem::path& directory, RunMetrics* metrics = nullptr) {
    RunOptions options;
    options.seed = seed;
    options.output_directory = directory.string();
    Pipeline pipeline = build_pipeline(spec, *registry_, options);
    const RunMetrics result = run_pipeline(pipeline);
    if (metrics) *metrics = result;
    return pipeline;
  }

  static nlohmann::json plan_in(const std::filesystem::path& directory) {
    return nlohmann::json::parse(cs::read_text(directory / "crazyswarm/upload_plan.json"));
  }

  static PluginRegistry* registry_;
};

PluginRegistry* ArenaFlight::registry_ = nullptr;

/// A Crazyflie's uploaded flight in double precision: segment k's CSV from its start time on.
struct CsvFlight {
  std::vector<cs::CsvFile> segments;
  std::vector<double> starts;
  double end = 0.0;
  /// The order-th derivative at run time t of the segment flown then, delayed by `delay`.
  Vec3 at(double t, int order, std::size_t segment) const {
    const double local = std::clamp(t - starts[segment], 0.0, segments[segment].duration());
    Vec3 v;
    for (int axis = 0; axis < 3; ++axis) v(axis) = segments[segment].value(local, axis, order);
    return v;
  }
};

CsvFlight csv_flight(const nlohmann::json& entry, const std::filesystem::path& directory) {
  CsvFlight flight;
  for (const nlohmann::json& segment : entry["segments"]) {
    flight.segments.push_back(
        cs::read_uav_trajectory_csv(cs::read_text(directory / segment["file"].get<std::string>())));
    flight.starts.push_back(segment["start_time"].get<double>());
    flight.end = segment["start_time"].get<double>() + segment["duration"].get<double>();
  }
  return flight;
}

TEST_F(ArenaFlight, EverySeedsFlightEndsWithin1CmOfTheGoalAtRestAndIsFlyableIffTheRunSucceeded) {
  const PipelineSpec spec = load_pipeline(kArena);
  const Vec3 goal = spec.agents[0].goal;
  cs::ScratchDirectory scratch;
  for (int seed = 1; seed <= kSeedsRun; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const std::filesystem::path directory = scratch.path() / std::to_string(seed);
    RunMetrics metrics;
    run(spec, static_cast<std::uint64_t>(seed), directory, &metrics);
    const nlohmann::json plan = plan_in(directory);
    const nlohmann::json& agent = plan["agents"][0];
    const CsvFlight flight = csv_flight(agent, directory / "crazyswarm");
    const std::size_t last = flight.segments.size() - 1;
    const double end = flight.starts[last] + flight.segments[last].duration();
    EXPECT_LT((flight.at(end, 0, last) - goal).norm(), 0.01);
    EXPECT_LT(flight.at(end, 1, last).norm(), 1e-3);
    EXPECT_LT(flight.at(end, 2, last).norm(), 1e-2);
    EXPECT_TRUE(plan["verdict"]["ends_at_goal"]);
    EXPECT_EQ(plan["verdict"]["success"], metrics.success);
    EXPECT_EQ(plan["verdict"]["flyable"], metrics.success) << plan["verdict"].dump(2);
  }
}

TEST_F(ArenaFlight, TheObstacleDronesCsvsFollowTheWorldsTruthWithin1Micrometre) {
  const PipelineSpec spec = load_pipeline(kArena);
  cs::ScratchDirectory scratch;
  const Pipeline pipeline = run(spec, 1, scratch.path());
  const nlohmann::json plan = plan_in(scratch.path());
  ASSERT_EQ(plan["obstacles"].size(), pipeline.world->obstacle_count());
  for (std::size_t j = 0; j < pipeline.world->obstacle_count(); ++j) {
    const nlohmann::json& drone = plan["obstacles"][j];
    ASSERT_TRUE(drone.contains("segments")) << drone.dump(2);
    const CsvFlight flight = csv_flight(drone, scratch.path() / "crazyswarm");
    const double from = drone["truth_from"].get<double>();
    const double until = drone["truth_until"].get<double>();
    EXPECT_LT(from, 1.0) << "the trefoil is inside the arena from t = 0";
    EXPECT_GT(until, 5.0);
    for (std::size_t k = 0; k < flight.segments.size(); ++k) {
      const double segment_end = k + 1 < flight.segments.size() ? flight.starts[k + 1] : flight.end;
      for (double t = std::max(from, flight.starts[k]); t <= std::min(until, segment_end);
           t += 0.004) {
        const Vec3 truth = pipeline.world->obstacle(j, t).position;
        EXPECT_LT((flight.at(t, 0, k) - truth).cwiseAbs().maxCoeff(), 1e-6)
            << "obstacle " << j << " t " << t;
      }
    }
  }
}

/// How far the firmware's float32 evaluation may put a Crazyflie flying at up to `speed` per axis
/// at `uptime`: its clock resolves one float32 step there (2^-14 s from 512 s of uptime, 2^-13 s
/// from 1024 s), and t = now - t_begin is rounded to half a step twice; the pieces' float32
/// coefficients add less than 1e-5 m.
double float32_position_tolerance(double uptime, double speed) {
  const auto at = static_cast<float>(uptime);
  const double step = static_cast<double>(std::nextafter(at, 2.0f * at) - at);
  return speed * step + 1e-5;
}

TEST_F(ArenaFlight, LateAndEarlyStartsWithinTheBoundFlyEveryCrazyfliesPlanInFloat32) {
  constexpr double kUptime = 1000.0;  // s: the Crazyflies have been on for a while
  constexpr double kFastest = 1.5;    // m/s: the arena's fastest obstacle (agents fly at 1)
  constexpr double kVelocity = 1e-3;
  constexpr double kAcceleration = 1e-2;
  const PipelineSpec spec = load_pipeline(kArena);
  cs::ScratchDirectory scratch;
  std::mt19937_64 random(18);
  for (int seed = 1; seed <= kSeedsRun; ++seed) {
    const std::filesystem::path directory = scratch.path() / std::to_string(seed);
    run(spec, static_cast<std::uint64_t>(seed), directory);
    const nlohmann::json plan = plan_in(directory);
    const double bound = plan["handover"]["max_start_offset"].get<double>();
    std::uniform_real_distribution<double> offset(-bound, bound);
    std::vector<nlohmann::json> entries(plan["agents"].begin(), plan["agents"].end());
    entries.insert(entries.end(), plan["obstacles"].begin(), plan["obstacles"].end());
    for (const nlohmann::json& entry : entries) {
      SCOPED_TRACE(::testing::Message()
                   << "seed " << seed << ", Crazyflie " << entry["crazyflie_id"].get<int>());
      const CsvFlight flight = csv_flight(entry, directory / "crazyswarm");
      std::vector<double> lateness;
      for (std::size_t k = 0; k < flight.segments.size(); ++k)
        lateness.push_back(k % 2 == 0 ? offset(random) : (seed % 2 ? bound : -bound));
      const auto samples =
          cs::fly_segments(entry, directory / "crazyswarm", lateness, kUptime, flight.end + 0.3);
      for (const cs::FlownSample& sample : samples) {
        const double planned = sample.time - sample.lateness;
        if (planned < flight.end - 1e-3) {
          ASSERT_FALSE(sample.state.ended) << "held mid-flight at t = " << sample.time;
        }
        const std::size_t k = sample.segment;
        ASSERT_LT((sample.state.position - flight.at(planned, 0, k)).cwiseAbs().maxCoeff(),
                  float32_position_tolerance(kUptime + sample.time, kFastest))
            << "t " << sample.time;
        ASSERT_LT((sample.state.velocity - flight.at(planned, 1, k)).cwiseAbs().maxCoeff(),
                  kVelocity)
            << "t " << sample.time;
        ASSERT_LT((sample.state.acceleration - flight.at(planned, 2, k)).cwiseAbs().maxCoeff(),
                  kAcceleration)
            << "t " << sample.time;
      }
    }
  }
}

TEST_F(ArenaFlight, TheBridgeFliesTheObstacleDronesOfTheGeneratedSwarmFileInStepWithTheAgent) {
  if (!std::filesystem::exists(bridge_testing::kPython)) GTEST_SKIP() << "no python3";
  cs::ScratchDirectory scratch;
  run(load_pipeline(kArena), 1, scratch.path());  // seed 1 collides: flown with --force
  const std::filesystem::path files = scratch.path() / "crazyswarm";
  const bridge_testing::BridgeRun run =
      bridge_testing::run_bridge("upload --agent-id 1 --obstacle-ids 2 3 --force --plan '" +
                                     (files / "upload_plan.json").string() + "' --sim --dt 0.01",
                                 files / "crazyflies.yaml", scratch.path());
  ASSERT_EQ(run.status, 0) << run.output;
  const nlohmann::json plan = plan_in(scratch.path());
  std::map<int, std::vector<double>> starts;  // per Crazyflie, its segments' start times
  for (const nlohmann::json& call : run.of("startTrajectory"))
    starts[call["id"].get<int>()].push_back(call["t"].get<double>());
  ASSERT_EQ(starts.size(), 3u) << run.output;
  const double t0 = starts[1].front();
  std::vector<nlohmann::json> entries(plan["agents"].begin(), plan["agents"].end());
  entries.insert(entries.end(), plan["obstacles"].begin(), plan["obstacles"].end());
  for (const nlohmann::json& entry : entries) {
    const int id = entry["crazyflie_id"].get<int>();
    const nlohmann::json& segments = entry["segments"];
    ASSERT_EQ(starts[id].size(), segments.size()) << "Crazyflie " << id;
    for (std::size_t k = 0; k < segments.size(); ++k)
      EXPECT_NEAR(starts[id][k] - t0, segments[k]["start_time"].get<double>(), 0.01 + 1e-9)
          << "Crazyflie " << id << " segment " << k << ": on one clock, at its planned instant";
  }
  EXPECT_EQ(run.of("takeoff").size(), 3u);
  EXPECT_EQ(run.of("land").size(), 3u);
  EXPECT_THAT(run.output, HasSubstr("obstacle 2: segment 0 started"));
}

/// The lowest |y| - y_max of the agent's run-log positions: how close it flew to a side wall.
double closest_to_a_side_wall(const std::filesystem::path& run_csv, double y_max) {
  std::istringstream lines(cs::read_text(run_csv));
  double closest = std::numeric_limits<double>::infinity();
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("agent,", 0) != 0) continue;
    std::vector<std::string> fields;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    closest = std::min(closest, y_max - std::abs(std::stod(fields.at(6))));
  }
  return closest;
}

TEST_F(ArenaFlight, AFlightAlongASideWallIsNotRefusedByTheArenaCheck) {
  // The arena with a sinusoid at 1 m/s and kf_cv's default q and sigma_v0, seed 9: the agent
  // dodges along the wall at y = -1.75 (the arena shrunk by its radius). Its planner kept the
  // plan inside at its check's samples, yet between them the plan went 1.8 micrometres out, and
  // the crazyswarm output refused the run. The planner now keeps a millimetre inside and bounds
  // the plan between its samples.
  std::string text = cs::read_text(kArena);
  const auto replace = [&](const std::string& from, const std::string& to) {
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
  };
  replace("motion: trefoil\n    speed: 1.5", "motion: sinusoid\n    speed: 1.0");
  replace("initial_velocity_sigma: 2.0, accel_noise_density: 1.0", "initial_velocity_sigma: 10.0");
  const PipelineSpec along_the_wall =
      parse_pipeline(text, "along_the_wall.yaml", FORESIGHT_SOURCE_DIR "/configs");
  cs::ScratchDirectory scratch;
  EXPECT_NO_THROW(run(along_the_wall, 9, scratch.path()));
  EXPECT_TRUE(std::filesystem::exists(scratch.path() / "crazyswarm/upload_plan.json"));
  EXPECT_LT(closest_to_a_side_wall(scratch.path() / "run.csv", 1.75), 0.005)
      << "the flight no longer passes along the wall: the test needs another seed";
}

TEST_F(ArenaFlight, ARefusedRunLeavesNoUploadPlanWhereAnEarlierRunLeftOne) {
  cs::ScratchDirectory scratch;
  run(load_pipeline(kArena), 1, scratch.path());
  ASSERT_TRUE(std::filesystem::exists(scratch.path() / "crazyswarm/upload_plan.json"));
  // The same pipeline with a ceiling at 1.0 m: the start (z = 1.1) is outside the arena, the
  // crazyswarm output refuses the first setpoint and the run fails (exit 4 from `foresight run`).
  std::string text = cs::read_text(kArena);
  const std::string arena = "arena_max: [3.115, 1.8, 2.2]";
  text.replace(text.find(arena), arena.size(), "arena_max: [3.115, 1.8, 1.0]");
  const PipelineSpec low_ceiling =
      parse_pipeline(text, "low_ceiling.yaml", FORESIGHT_SOURCE_DIR "/configs");
  EXPECT_THROW(run(low_ceiling, 1, scratch.path()), PluginError);
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "crazyswarm/upload_plan.json"));
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "crazyswarm"));
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / ".crazyswarm.partial"));
}

}  // namespace
}  // namespace foresight
