// FullStateSetpoint and the sampling of a trajectory into the setpoints pycrazyswarm's
// cmdFullState(pos, vel, acc, yaw, omega) streams.
//
// omega is the body angular rate of the frame that differential flatness gives for the trajectory
// (as uav_trajectory.py and the firmware's poly4d_eval build it): thrust direction z_b = (a + g z)
// / |a + g z| with g = 9.81, heading x_c = (cos yaw, sin yaw, 0), y_b = z_b x x_c / |.|, x_b = y_b
// x z_b. With dz_b/dt = (j - (z_b . j) z_b) / |a + g z|: omega_x = -dz_b/dt . y_b, omega_y =
// dz_b/dt . x_b, and omega_z = -dy_b/dt . x_b exactly. uav_trajectory.py's omega_z = z_b.z *
// yaw_rate drops the part that comes from the heading turning while the thrust is tilted; the two
// agree when the thrust is vertical.
// The firmware packs position, velocity, acceleration and omega as int16 milli-units, so each value
// must lie within +-32.767 (m, m/s, m/s^2, rad/s); int16_range_problem() says which does not.
#pragma once

#include <string>
#include <vector>

#include "foresight/trajectory.hpp"

namespace foresight::crazyswarm {

struct FullStateSetpoint {
  double time = 0.0;  ///< run time, s
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  double yaw = 0.0;           ///< rad
  Vec3 omega = Vec3::Zero();  ///< body rates, rad/s
};

/// The setpoint of `trajectory` at time t.
FullStateSetpoint full_state_at(const Trajectory& trajectory, double t);

/// Empty when every packed value of `setpoint` fits an int16 milli-unit; otherwise which one does
/// not, with its value and the limit.
std::string int16_range_problem(const FullStateSetpoint& setpoint);

/// "t,x,y,z,vx,vy,vz,ax,ay,az,yaw,wx,wy,wz"
std::string setpoint_csv_header();
/// One CSV row (no line end), 17 significant digits.
std::string setpoint_csv_row(const FullStateSetpoint& setpoint);

}  // namespace foresight::crazyswarm
