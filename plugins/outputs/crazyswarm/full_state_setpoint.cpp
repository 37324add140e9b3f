#include "full_state_setpoint.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>

#include "firmware_limits.hpp"

namespace foresight::crazyswarm {
namespace {

constexpr double kGravity = 9.81;  // the firmware's GRAV

Vec3 body_rates(const TrajectoryPoint& point) {
  const Vec3 thrust = point.acceleration + Vec3(0.0, 0.0, kGravity);
  const double thrust_norm = thrust.norm();
  // In free fall the thrust direction is undefined: no feed-forward rate is the safe choice.
  if (thrust_norm < 1e-9) return Vec3::Zero();
  const Vec3 z_body = thrust / thrust_norm;
  const Vec3 x_heading(std::cos(point.yaw), std::sin(point.yaw), 0.0);
  const Vec3 heading_rate = point.yaw_rate * Vec3(-std::sin(point.yaw), std::cos(point.yaw), 0.0);
  const Vec3 normal = z_body.cross(x_heading);  // along y_b
  const double normal_norm = normal.norm();
  const Vec3 y_body = normal / normal_norm;
  const Vec3 x_body = y_body.cross(z_body);
  const Vec3 z_body_rate = (point.jerk - z_body.dot(point.jerk) * z_body) / thrust_norm;
  const Vec3 normal_rate = z_body_rate.cross(x_heading) + z_body.cross(heading_rate);
  // omega_z = y_b . d(x_b)/dt = -d(y_b)/dt . x_b, and d(y_b)/dt . x_b = d(normal)/dt . x_b /
  // |normal|.
  return {-z_body_rate.dot(y_body), z_body_rate.dot(x_body),
          -normal_rate.dot(x_body) / normal_norm};
}

std::string vector_problem(const char* name, const Vec3& value, const char* unit) {
  static const char* axes[] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis)
    if (!(std::abs(value(axis)) <= kInt16PackingLimit))
      return fmt::format("{} {} = {} {} is outside the firmware's int16 packing range +-{} {}",
                         name, axes[axis], value(axis), unit, kInt16PackingLimit, unit);
  return {};
}

}  // namespace

FullStateSetpoint full_state_at(const Trajectory& trajectory, double t) {
  const TrajectoryPoint point = trajectory.at(t);
  FullStateSetpoint setpoint;
  setpoint.time = t;
  setpoint.position = point.position;
  setpoint.velocity = point.velocity;
  setpoint.acceleration = point.acceleration;
  setpoint.yaw = point.yaw;
  setpoint.omega = body_rates(point);
  return setpoint;
}

std::string int16_range_problem(const FullStateSetpoint& setpoint) {
  for (std::string problem : {vector_problem("position", setpoint.position, "m"),
                              vector_problem("velocity", setpoint.velocity, "m/s"),
                              vector_problem("acceleration", setpoint.acceleration, "m/s^2"),
                              vector_problem("angular rate", setpoint.omega, "rad/s")})
    if (!problem.empty())
      return fmt::format("setpoint at t = {:.3f} s: {}", setpoint.time, problem);
  if (!std::isfinite(setpoint.yaw))
    return fmt::format("setpoint at t = {:.3f} s: yaw is not finite", setpoint.time);
  return {};
}

std::string setpoint_csv_header() { return "t,x,y,z,vx,vy,vz,ax,ay,az,yaw,wx,wy,wz"; }

std::string setpoint_csv_row(const FullStateSetpoint& s) {
  return fmt::format(
      "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
      "{:.17g},{:.17g},{:.17g}",
      s.time, s.position.x(), s.position.y(), s.position.z(), s.velocity.x(), s.velocity.y(),
      s.velocity.z(), s.acceleration.x(), s.acceleration.y(), s.acceleration.z(), s.yaw,
      s.omega.x(), s.omega.y(), s.omega.z());
}

}  // namespace foresight::crazyswarm
