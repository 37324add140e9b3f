// Basic vocabulary shared by every SDK header: fixed-size Eigen vectors and the id types.
//
// Time is a double in seconds on the run's single clock (simulated or wall time); positions are
// metres in the world frame (z up).
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace foresight {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// Identifies an obstacle across measurements, tracks and forecasts.
using ObstacleId = std::int64_t;

/// Index of an agent in the pipeline's agent list.
using AgentIndex = int;

/// pi to double precision (C++17 has no std::numbers::pi; M_PI is POSIX, not standard C++).
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace foresight
