// Test-only: a deliberately naive, dense 6x6 Kalman filter written straight from the paper's
// equations (8-18), with explicit A, Q, H and an explicit inverse of S. The structured
// implementation (cv_gaussian.hpp, cv_update.hpp) is checked against it.
#pragma once

#include <Eigen/Dense>

#include "foresight/types.hpp"

namespace foresight::predictors::reference {

inline Mat6 transition(double dt) {
  Mat6 a = Mat6::Identity();
  a.topRightCorner<3, 3>() = dt * Mat3::Identity();
  return a;
}

inline Mat6 process_noise(double dt, double q) {
  Mat6 noise;
  noise << q * dt * dt * dt / 3.0 * Mat3::Identity(), q * dt * dt / 2.0 * Mat3::Identity(),
      q * dt * dt / 2.0 * Mat3::Identity(), q * dt * Mat3::Identity();
  return noise;
}

inline Eigen::Matrix<double, 3, 6> observation() {
  Eigen::Matrix<double, 3, 6> h = Eigen::Matrix<double, 3, 6>::Zero();
  h.leftCols<3>() = Mat3::Identity();
  return h;
}

struct DenseKf {
  Vec6 x = Vec6::Zero();
  Mat6 p = Mat6::Identity();

  /// Eqs. 10-11.
  void predict(double dt, double q) {
    const Mat6 a = transition(dt);
    x = a * x;
    p = a * p * a.transpose() + process_noise(dt, q);
  }

  /// Eqs. 12-15 and the Joseph form of eq. 16; returns the NIS.
  double update(const Vec3& z, const Mat3& r) {
    const Eigen::Matrix<double, 3, 6> h = observation();
    const Vec3 y = z - h * x;
    const Mat3 s = h * p * h.transpose() + r;
    const Eigen::Matrix<double, 6, 3> k = p * h.transpose() * s.inverse();
    x += k * y;
    const Mat6 keep = Mat6::Identity() - k * h;
    p = keep * p * keep.transpose() + k * r * k.transpose();
    return y.dot(s.inverse() * y);
  }
};

}  // namespace foresight::predictors::reference
