// Full-state setpoints: flatness body rates against closed forms and a numerical derivative of the
// body frame, and the int16 packing range.
#include "full_state_setpoint.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace foresight::crazyswarm {
namespace {

using ::testing::HasSubstr;

/// A single piece trajectory from the coefficients of x, y, z (columns: powers) and yaw.
Trajectory one_piece(const Eigen::Matrix<double, 3, 8>& position,
                     const Eigen::Matrix<double, 1, 8>& yaw, double duration) {
  TrajectoryPiece piece;
  piece.duration = duration;
  piece.position = position;
  piece.yaw = yaw;
  return Trajectory({piece});
}

/// The body frame the flatness map gives: z along the thrust, x in the heading's vertical plane.
Eigen::Matrix3d body_frame(const Trajectory& trajectory, double t) {
  const TrajectoryPoint p = trajectory.at(t);
  const Vec3 z = (p.acceleration + Vec3(0, 0, 9.81)).normalized();
  const Vec3 y = z.cross(Vec3(std::cos(p.yaw), std::sin(p.yaw), 0.0)).normalized();
  Eigen::Matrix3d frame;
  frame << y.cross(z), y, z;
  return frame;
}

TEST(FullStateSetpoint, HoverTurningAtConstantRateHasOnlyAYawRate) {
  Eigen::Matrix<double, 3, 8> position = Eigen::Matrix<double, 3, 8>::Zero();
  position.col(0) = Vec3(1.0, 2.0, 1.5);
  Eigen::Matrix<double, 1, 8> yaw = Eigen::Matrix<double, 1, 8>::Zero();
  yaw(1) = 0.7;
  const FullStateSetpoint s = full_state_at(one_piece(position, yaw, 2.0), 1.0);
  EXPECT_EQ(s.position, Vec3(1.0, 2.0, 1.5));
  EXPECT_DOUBLE_EQ(s.yaw, 0.7);
  EXPECT_NEAR(s.omega.x(), 0.0, 1e-15);
  EXPECT_NEAR(s.omega.y(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(s.omega.z(), 0.7);
}

TEST(FullStateSetpoint, BodyRatesAreTheDerivativeOfTheBodyFrame) {
  Eigen::Matrix<double, 3, 8> position = Eigen::Matrix<double, 3, 8>::Zero();
  position.row(0) << 0.0, 0.5, 0.3, -0.4, 0.1, 0.0, 0.0, 0.0;
  position.row(1) << 0.0, -0.2, 0.6, 0.2, -0.05, 0.0, 0.0, 0.0;
  position.row(2) << 1.0, 0.1, -0.3, 0.15, 0.0, 0.0, 0.0, 0.0;
  Eigen::Matrix<double, 1, 8> yaw = Eigen::Matrix<double, 1, 8>::Zero();
  yaw(1) = 0.3;
  yaw(2) = -0.2;
  const Trajectory trajectory = one_piece(position, yaw, 2.0);
  for (double t : {0.3, 0.9, 1.6}) {
    const double h = 1e-5;
    // R^T dR/dt is the skew matrix of the body rates.
    const Eigen::Matrix3d derivative =
        (body_frame(trajectory, t + h) - body_frame(trajectory, t - h)) / (2.0 * h);
    const Eigen::Matrix3d skew = body_frame(trajectory, t).transpose() * derivative;
    const Vec3 numerical(skew(2, 1), skew(0, 2), skew(1, 0));
    const FullStateSetpoint s = full_state_at(trajectory, t);
    EXPECT_NEAR((s.omega - numerical).norm(), 0.0, 1e-7)
        << "t " << t << ": " << s.omega.transpose() << " vs " << numerical.transpose();
  }
}

TEST(FullStateSetpoint, ValuesBeyondTheInt16PackingRangeAreNamed) {
  FullStateSetpoint s;
  s.time = 2.5;
  s.position = Vec3(32.767, -32.767, 0.0);
  EXPECT_EQ(int16_range_problem(s), "");
  s.velocity.y() = -40.0;
  EXPECT_THAT(int16_range_problem(s), HasSubstr("t = 2.500 s: velocity y = -40 m/s is outside"));
  s.velocity.y() = 0.0;
  s.acceleration.z() = 33.0;
  EXPECT_THAT(int16_range_problem(s), HasSubstr("acceleration z"));
  s.acceleration.z() = 0.0;
  s.omega.x() = std::nan("");
  EXPECT_THAT(int16_range_problem(s), HasSubstr("angular rate x"));
}

TEST(FullStateSetpoint, TheCsvRowHasTheHeadersColumns) {
  FullStateSetpoint s;
  s.time = 0.25;
  s.position = Vec3(1, 2, 3);
  EXPECT_EQ(setpoint_csv_header(), "t,x,y,z,vx,vy,vz,ax,ay,az,yaw,wx,wy,wz");
  EXPECT_EQ(setpoint_csv_row(s), "0.25,1,2,3,0,0,0,0,0,0,0,0,0,0");
}

}  // namespace
}  // namespace foresight::crazyswarm
