// Obstacle drones: an obstacle's flight ramps up from rest onto the world's true path, keeps to it
// within 1e-6 m while it is inside the arena, and stops at rest inside the arena; exported by the
// crazyswarm output as uav_trajectory CSVs (read back by the independent reader) with their own
// Crazyflie ids in the upload plan and the swarm files.
#include "obstacle_flight.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "crazyswarm_test_support.hpp"

namespace foresight::crazyswarm {
namespace {

using ::testing::HasSubstr;

/// A world of obstacles with closed-form motions: a circle of radius 0.8 m about (0, 0, 1) at
/// 1.2 m/s (inside the arena below), and a straight line along x at 1.5 m/s from x = 6 at t = 0
/// (it enters the arena at t = 2, leaves it at t = 6).
class ClosedFormWorld final : public GroundTruth {
 public:
  std::size_t obstacle_count() const override { return 2; }
  ObstacleTruth obstacle(std::size_t index, double t) const override {
    ObstacleTruth truth;
    truth.id = static_cast<ObstacleId>(index + 1);
    truth.half_extent = Vec3::Constant(0.15);
    if (index == 0) {
      const double w = 1.2 / 0.8;
      truth.position = Vec3(0.8 * std::cos(w * t), 0.8 * std::sin(w * t), 1.0);
      truth.velocity = Vec3(-1.2 * std::sin(w * t), 1.2 * std::cos(w * t), 0.0);
    } else {
      truth.position = Vec3(6.0 - 1.5 * t, 0.3, 1.2);
      truth.velocity = Vec3(-1.5, 0.0, 0.0);
    }
    return truth;
  }
  std::optional<std::size_t> index_of(ObstacleId id) const override {
    return id >= 1 && id <= 2 ? std::optional<std::size_t>(id - 1) : std::nullopt;
  }
};

ObstacleFlightOptions in_the_arena() {
  ObstacleFlightOptions options;
  options.arena = AxisAlignedBox{Vec3(0, 0, 1.1), Vec3(3.115, 1.8, 1.1)};
  options.ramp_limits.max_axis_acceleration = Vec3::Constant(4.0);
  options.ramp_limits.max_axis_jerk = Vec3::Constant(20.0);
  return options;
}

bool inside(const ObstacleFlightOptions& options, const Vec3& p) {
  const Vec3 low = options.arena->center - options.arena->half_extent;
  const Vec3 high = options.arena->center + options.arena->half_extent;
  return (p.array() >= low.array() + options.radius).all() &&
         (p.array() <= high.array() - options.radius).all();
}

/// The checks every obstacle flight must pass: at rest at t = 0, on the truth within 1e-6 m over
/// [truth_from, truth_until], continuous in position, velocity and acceleration, inside the arena,
/// the ramp and the stop within the limits, at rest at its end.
void expect_flyable(const ObstacleFlight& flight, const ClosedFormWorld& world, std::size_t index,
                    const ObstacleFlightOptions& options) {
  ASSERT_TRUE(flight.flown()) << flight.problem();
  const Trajectory& path = flight.trajectory();
  EXPECT_EQ(path.start_time(), 0.0);
  EXPECT_LT(path.at(0.0).velocity.norm(), 1e-12) << "a drone starts at rest";
  const TrajectoryPoint end = path.at(path.end_time());
  EXPECT_LT(end.velocity.norm(), 1e-9);
  EXPECT_LT(end.acceleration.norm(), 1e-9);
  for (int order = 0; order <= 2; ++order)
    EXPECT_LT(path.largest_jump(order), 1e-6) << "derivative " << order;
  EXPECT_LT(flight.fit_error(), 1e-6);
  for (double t = flight.truth_from(); t <= flight.truth_until(); t += 0.003)
    EXPECT_LT((path.position(t) - world.obstacle(index, t).position).cwiseAbs().maxCoeff(), 1e-6)
        << "t " << t;
  for (double t = 0.0; t <= path.end_time(); t += 0.01)
    EXPECT_TRUE(inside(options, path.position(t))) << "t " << t;
  // The ramp and the stop (the pieces before truth_from and after truth_until) keep the limits.
  for (const TrajectoryPiece& piece : path.pieces())
    if (piece.end_time() <= flight.truth_from() + 1e-9 ||
        piece.start_time >= flight.truth_until() - 1e-9) {
      EXPECT_EQ(limit_violation(Trajectory({piece}), options.ramp_limits), "")
          << "piece at t = " << piece.start_time;
    }
}

TEST(ObstacleFlight, AnObstacleInsideTheArenaRampsOntoItsPathAndStopsAtTheRunsEnd) {
  const ClosedFormWorld world;
  const ObstacleFlightOptions options = in_the_arena();
  ObstacleFlight flight(world, 0, options);
  flight.extend_to(2.0);
  EXPECT_GT(flight.truth_from(), 0.0) << "the ramp takes time";
  EXPECT_LT(flight.truth_from(), 1.5);
  EXPECT_GE(flight.truth_until(), 2.0 + kLookahead) << "built ahead of the stream";
  flight.finish(7.3);
  EXPECT_NEAR(flight.truth_until(), 7.3, 1e-12);
  expect_flyable(flight, world, 0, options);
}

TEST(ObstacleFlight, AnObstacleCrossingTheArenaIsFlownWhileItIsInside) {
  const ClosedFormWorld world;
  const ObstacleFlightOptions options = in_the_arena();
  ObstacleFlight flight(world, 1, options);
  flight.finish(12.0);
  // It enters the shrunk arena (x <= 3.065) at t = 1.957 s and leaves it (x >= -3.065) at 6.043 s.
  EXPECT_GT(flight.truth_from(), 1.957);
  EXPECT_LT(flight.truth_until(), 6.043);
  EXPECT_GT(flight.truth_until() - flight.truth_from(), 2.0);
  expect_flyable(flight, world, 1, options);
  EXPECT_EQ(flight.trajectory().position(0.0), flight.trajectory().position(1.9))
      << "it waits at rest inside the arena until its ramp";
}

TEST(ObstacleFlight, AnObstacleNeverInsideTheArenaIsNotFlown) {
  const ClosedFormWorld world;
  ObstacleFlightOptions options = in_the_arena();
  options.arena->center.z() = 10.0;  // the arena is above both obstacles
  const ObstacleFlight flight(world, 0, options);
  EXPECT_FALSE(flight.flown());
  EXPECT_THAT(flight.problem(), HasSubstr("never inside the arena"));
}

TEST(ObstacleFlight, TheOutputExportsEachDroneWithItsIdAndCsvsThatFollowTheTruth) {
  testing::ScratchDirectory scratch;
  const ClosedFormWorld world;
  auto output = testing::configured_output(scratch.path(),
                                           {{"mode", std::string("upload")},
                                            {"arena_min", std::vector<double>{-3.115, -1.8, 0.0}},
                                            {"arena_max", std::vector<double>{3.115, 1.8, 2.2}}},
                                           &world);
  const testing::Cubic cubic = testing::Cubic::from_rest(0.05);
  testing::fly(*output, cubic.position(0.05), testing::cubic_in_pieces(cubic, 0.05, 4, 0.5), 8.0);
  const std::filesystem::path directory = scratch.path() / "crazyswarm";
  const nlohmann::json plan =
      nlohmann::json::parse(testing::read_text(directory / "upload_plan.json"));
  ASSERT_EQ(plan["obstacles"].size(), 2u);
  const std::string swarm = testing::read_text(directory / "crazyflies.yaml");
  for (std::size_t j = 0; j < 2; ++j) {
    const nlohmann::json& drone = plan["obstacles"][j];
    SCOPED_TRACE(j);
    EXPECT_EQ(drone["obstacle"], j + 1);
    EXPECT_EQ(drone["crazyflie_id"], j + 2) << "right after the agent's Crazyflie 1";
    EXPECT_THAT(swarm, HasSubstr(fmt::format("- id: {}  # obstacle {}", j + 2, j + 1)));
    // The segments' CSVs, end to end, are the drone's flight from t = 0: on the truth between
    // truth_from and truth_until.
    const double from = drone["truth_from"].get<double>();
    const double until = drone["truth_until"].get<double>();
    EXPECT_LT(from, until);
    for (const nlohmann::json& segment : drone["segments"]) {
      const testing::CsvFile csv = testing::read_uav_trajectory_csv(
          testing::read_text(directory / segment["file"].get<std::string>()));
      for (std::size_t columns : csv.columns) EXPECT_EQ(columns, 33u);
      const double start = segment["start_time"].get<double>();
      for (double t = 0.0; t <= segment["duration"].get<double>(); t += 0.005) {
        const double run_time = start + t;
        if (run_time < from || run_time > until) continue;
        const Vec3 truth = world.obstacle(j, run_time).position;
        for (int axis = 0; axis < 3; ++axis)
          EXPECT_NEAR(csv.value(t, axis, 0), truth(axis), 1e-6) << "t " << run_time;
      }
    }
  }
}

}  // namespace
}  // namespace foresight::crazyswarm
