// Segment handover under late and early startTrajectory: a double-buffered flight played through
// the firmware mirror (its float32 time and evaluation) with every start late or early by up to
// max_start_offset flies the plan delayed by that start's offset at every 10 ms tick, and never
// stops mid-flight; without the continuation, a late start makes the firmware hold.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "crazyswarm_test_support.hpp"
#include "firmware_mirror_test_support.hpp"
#include "foresight/minimum_jerk.hpp"
#include "foresight/septic_hermite.hpp"

namespace foresight::crazyswarm {
namespace {

constexpr double kBound = 0.1;  // s, max_start_offset
// The firmware's float32 evaluation against the plan (docs/crazyswarm.md, 1000 s of uptime).
constexpr double kPositionTolerance = 1e-4;
constexpr double kVelocityTolerance = 1e-3;
constexpr double kAccelerationTolerance = 1e-2;

/// A replanning flight from rest: x = v (t - sin(w t) / w), y = 0.2 sin^3(0.7 t), z = 1, in 0.1 s
/// pieces (each replan cuts one), each the septic Hermite interpolant of the motion's states at
/// its ends, about 1.2 m/s at its fastest, then a stop at rest.
Trajectory replanning_flight(double duration) {
  const double v = 0.6;
  const double w = 2.0;
  auto state = [&](double t) {
    TrajectoryPoint p;
    const double s = std::sin(0.7 * t);
    const double c = std::cos(0.7 * t);
    p.position = Vec3(v * (t - std::sin(w * t) / w), 0.2 * s * s * s, 1.0);
    p.velocity = Vec3(v * (1 - std::cos(w * t)), 0.42 * s * s * c, 0.0);
    p.acceleration = Vec3(v * w * std::sin(w * t), 0.294 * (2 * s * c * c - s * s * s), 0.0);
    p.jerk = Vec3(v * w * w * std::cos(w * t),
                  0.2058 * (2 * c * c * c - 4 * s * s * c - 3 * s * s * c), 0.0);
    return p;
  };
  std::vector<TrajectoryPiece> pieces;
  for (double t = 0.0; t < duration - 1e-9; t += 0.1)
    pieces.push_back(septic_hermite_piece(state(t), state(t + 0.1), t, 0.1));
  KinematicLimits limits;
  limits.max_axis_acceleration = Vec3::Constant(4.0);
  limits.max_axis_jerk = Vec3::Constant(20.0);
  TrajectoryPoint end = state(pieces.back().end_time());
  end.time = pieces.back().end_time();
  pieces.push_back(stop_at_rest(end, limits)->pieces().front());
  return Trajectory(pieces);
}

struct Upload {
  testing::ScratchDirectory scratch;
  nlohmann::json plan;
  Trajectory flown;
  std::filesystem::path directory() const { return scratch.path() / "crazyswarm"; }
};

std::unique_ptr<Upload> uploaded(double max_start_offset) {
  auto upload = std::make_unique<Upload>();
  auto output = testing::configured_output(
      upload->scratch.path(),
      {{"mode", std::string("upload")}, {"max_start_offset", max_start_offset}});
  const Trajectory flight = replanning_flight(6.0);
  testing::fly(*output, flight.position(0.0), flight, flight.end_time());
  upload->flown = output->flown(0);
  upload->plan =
      nlohmann::json::parse(testing::read_text(upload->directory() / "upload_plan.json"));
  return upload;
}

/// Every tick flies the plan delayed by its segment's start offset, never holding before the end.
void expect_plan_flown(const Upload& upload, const std::vector<double>& lateness,
                       double boot_seconds) {
  const nlohmann::json& entry = upload.plan["agents"][0];
  const double end = upload.flown.end_time();
  const auto samples =
      testing::fly_segments(entry, upload.directory(), lateness, boot_seconds, end + 0.3);
  ASSERT_GT(samples.size(), 500u);
  double worst = 0.0;
  for (const testing::FlownSample& sample : samples) {
    const double planned = sample.time - sample.lateness;
    const TrajectoryPoint expected = upload.flown.at(planned);
    SCOPED_TRACE(::testing::Message() << "t " << sample.time << " segment " << sample.segment);
    if (planned < end - 1e-3) {
      ASSERT_FALSE(sample.state.ended) << "held mid-flight";
    }
    EXPECT_LT((sample.state.position - expected.position).cwiseAbs().maxCoeff(),
              kPositionTolerance);
    EXPECT_LT((sample.state.velocity - expected.velocity).cwiseAbs().maxCoeff(),
              kVelocityTolerance);
    EXPECT_LT((sample.state.acceleration - expected.acceleration).cwiseAbs().maxCoeff(),
              kAccelerationTolerance);
    worst = std::max(worst, (sample.state.position - upload.flown.position(sample.time)).norm());
  }
  // Delayed by at most the bound, the Crazyflie is within (fastest speed) x bound of the plan.
  EXPECT_LT(worst, 1.25 * kBound);
}

TEST(Handover, EverySegmentStoresTwiceTheBoundOfTheNextSegmentsPathWithinItsHalf) {
  const auto upload = uploaded(kBound);
  const nlohmann::json& segments = upload->plan["agents"][0]["segments"];
  ASSERT_GE(segments.size(), 4u) << "60 pieces in halves of 15";
  EXPECT_EQ(upload->plan["handover"]["max_start_offset"], kBound);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    EXPECT_LE(segments[k]["pieces"].get<int>(), 15) << "a segment and its continuation fit";
    const double continuation = segments[k]["continuation"].get<double>();
    EXPECT_NEAR(continuation, k + 1 < segments.size() ? 2 * kBound : 0.0, 1e-9) << k;
    const testing::CsvFile csv = testing::read_uav_trajectory_csv(
        testing::read_text(upload->directory() / segments[k]["file"].get<std::string>()));
    EXPECT_NEAR(csv.duration(), segments[k]["duration"].get<double>() + continuation, 1e-9);
  }
}

TEST(Handover, StartsLateOrEarlyWithinTheBoundFlyThePlanDelayedByTheirOffset) {
  const auto upload = uploaded(kBound);
  const std::size_t count = upload->plan["agents"][0]["segments"].size();
  std::mt19937_64 random(18);
  std::uniform_real_distribution<double> offset(-kBound, kBound);
  std::vector<std::vector<double>> patterns = {std::vector<double>(count, 0.0),      // on time
                                               std::vector<double>(count, kBound),   // all late
                                               std::vector<double>(count, -kBound),  // all early
                                               {},   // alternating: early then late (2 B apart)
                                               {}};  // random within the bound
  for (std::size_t k = 0; k < count; ++k) {
    patterns[3].push_back(k % 2 == 0 ? -kBound : kBound);
    patterns[4].push_back(offset(random));
  }
  for (const double boot : {10.0, 1000.0})
    for (std::size_t p = 0; p < patterns.size(); ++p) {
      SCOPED_TRACE(::testing::Message() << "pattern " << p << ", uptime " << boot << " s");
      expect_plan_flown(*upload, patterns[p], boot);
    }
}

TEST(Handover, WithoutAContinuationALateStartHoldsTheCrazyflieMidFlight) {
  const auto upload = uploaded(0.0);
  const nlohmann::json& entry = upload->plan["agents"][0];
  std::vector<double> lateness(entry["segments"].size(), 0.0);
  lateness[1] = 0.05;
  const auto samples =
      testing::fly_segments(entry, upload->directory(), lateness, 10.0, upload->flown.end_time());
  bool held = false;
  for (const testing::FlownSample& sample : samples)
    held = held || (sample.state.ended && sample.time < upload->flown.end_time() - 1.0);
  EXPECT_TRUE(held) << "segment 0 ended before segment 1 started: the firmware holds";
}

}  // namespace
}  // namespace foresight::crazyswarm
