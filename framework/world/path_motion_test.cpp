// Paths (expression and samples motions) flown on their own clock: retimed to a mean speed and
// anchored, moved and turned, as a layout places them.
#include "world/path_motion.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "world/motion.hpp"
#include "world/rejection_message.hpp"

namespace foresight {
namespace {

using ::testing::HasSubstr;
using testing::motion_rejection;

ObstacleSpec circle_path() {
  ObstacleSpec spec;
  spec.kind = MotionKind::expression;
  spec.expressions = {"2*cos(0.5*t)", "2*sin(0.5*t)", "1"};  // 1 m/s on its own clock
  return spec;
}

TEST(PathMotion, MeanSpeedIsThePolylinesLengthOverTime) {
  // On the circle of radius 2 at 0.5 rad/s every chord of the N steps of h is 2 R sin(0.5 h / 2).
  const auto circle = make_motion(circle_path(), "");
  for (const auto& [u0, u1] : {std::pair<double, double>{0.0, 10.0}, {-3.0, 40.0}}) {
    const double h = (u1 - u0) / detail::kPathSpeedSamples;
    const double polyline = detail::kPathSpeedSamples * 2.0 * 2.0 * std::sin(0.25 * h);
    EXPECT_NEAR(detail::mean_path_speed(*circle, u0, u1), polyline / (u1 - u0), 1e-12);
    EXPECT_NEAR(detail::mean_path_speed(*circle, u0, u1), 1.0, 2e-6);  // (h kappa)^2 / 24 short
  }
}

TEST(PathMotion, WithoutTimingAPathIsItsFormula) {
  const auto circle = make_motion(circle_path(), "");
  EXPECT_LT((circle->position(3.0) - Vec3(2.0 * std::cos(1.5), 2.0 * std::sin(1.5), 1.0)).norm(),
            1e-15);
}

TEST(PathMotion, ASpeedRunsTheOwnClockFaster) {
  ObstacleSpec spec = circle_path();
  spec.path.speed = 3.0;
  const auto fast = make_motion(spec, "");
  // Three times the own speed: u = 3 t, the same circle.
  for (double t = 0.0; t < 5.0; t += 0.7) {
    const double u = 3.0 * t;
    EXPECT_LT(
        (fast->position(t) - Vec3(2.0 * std::cos(0.5 * u), 2.0 * std::sin(0.5 * u), 1.0)).norm(),
        1e-5);
    EXPECT_NEAR(fast->velocity(t).norm(), 3.0, 1e-5);
  }
}

TEST(PathMotion, AnAnchoredPathPassesItsAnchorAtItsTimeTurnedByItsYaw) {
  ObstacleSpec spec = circle_path();
  spec.anchor = Vec3(10.0, 5.0, 2.0);
  spec.anchor_time = 4.0;
  spec.path.anchored = true;
  spec.path.path_time = 0.0;
  spec.path.yaw = kPi / 2.0;
  const auto placed = make_motion(spec, "");
  EXPECT_LT((placed->position(4.0) - spec.anchor).norm(), 1e-12);
  // At own time 0 the circle moves along +y at 1 m/s; turned a quarter, along -x.
  EXPECT_LT((placed->velocity(4.0) - Vec3(-1.0, 0.0, 0.0)).norm(), 1e-9);
  // Offsets from the anchor are the path's offsets from q(path_time), turned.
  const Vec3 own_offset = Vec3(2.0 * std::cos(1.0), 2.0 * std::sin(1.0), 1.0) - Vec3(2, 0, 1);
  const Vec3 turned(-own_offset.y(), own_offset.x(), own_offset.z());
  EXPECT_LT((placed->position(6.0) - (spec.anchor + turned)).norm(), 1e-12);
}

TEST(PathMotion, ASamplesPathIsRetimedOverItsFileSpan) {
  const auto file = std::filesystem::temp_directory_path() / "foresight_path_motion_test.csv";
  std::ofstream(file) << "t,x,y,z\n0,0,0,0\n10,20,0,0\n";  // 2 m/s along x
  ObstacleSpec spec;
  spec.kind = MotionKind::samples;
  spec.samples_file = file.string();
  spec.path.speed = 4.0;
  const auto fast = make_motion(spec, "");
  EXPECT_NEAR(fast->position(1.0).x(), 4.0, 1e-12);
  EXPECT_NEAR(fast->velocity(1.0).x(), 4.0, 1e-9);
  std::filesystem::remove(file);
}

TEST(PathMotion, APathThatStandsStillCannotBeGivenASpeed) {
  ObstacleSpec spec;
  spec.kind = MotionKind::expression;
  spec.expressions = {"1", "2", "t > 20 ? t : 3"};
  spec.path.speed = 1.0;
  EXPECT_THAT(motion_rejection(spec), HasSubstr("does not move during its speed_window [0, 10] s"));
  spec.path.speed_window = std::array<double, 2>{0.0, 30.0};
  EXPECT_NO_THROW(make_motion(spec, ""));
  spec.path.speed_window = std::array<double, 2>{5.0, 5.0};
  EXPECT_THAT(motion_rejection(spec), HasSubstr("speed_window must be two finite times"));
  spec.path.speed = -1.0;
  EXPECT_THAT(motion_rejection(spec), HasSubstr("speed must be finite and > 0"));
}

TEST(PathMotion, APathOutOfItsDomainInTheWindowIsRefusedWhenBuilt) {
  ObstacleSpec spec;
  spec.kind = MotionKind::expression;
  spec.expressions = {"sqrt(5 - t)", "0", "0"};
  spec.path.speed = 1.0;
  EXPECT_THAT(motion_rejection(spec),
              HasSubstr("its mean speed over [0, 10] s cannot be measured"));
}

}  // namespace
}  // namespace foresight
