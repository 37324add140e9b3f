#include "cv_gaussian.hpp"

namespace foresight::predictors {

Vec6 CvGaussian::state() const {
  Vec6 x;
  x << position, velocity;
  return x;
}

Mat6 CvGaussian::covariance() const {
  Mat6 p;
  p << pp, pv, pv.transpose(), vv;
  return p;
}

CvGaussian CvGaussian::from(const Vec6& state, const Mat6& covariance) {
  CvGaussian belief;
  belief.position = state.head<3>();
  belief.velocity = state.tail<3>();
  belief.pp = covariance.topLeftCorner<3, 3>();
  belief.pv = covariance.topRightCorner<3, 3>();
  belief.vv = covariance.bottomRightCorner<3, 3>();
  return belief;
}

void predict(CvGaussian& belief, double dt, const Vec3& process_noise) {
  belief.position += dt * belief.velocity;
  // The blocks of A P A' + Q, with A's and Q's blocks multiples of I_3.
  const Mat3 pv_moved = belief.pv + dt * belief.vv;
  belief.pp += dt * (belief.pv + pv_moved.transpose());
  belief.pp.diagonal() += process_noise * (dt * dt * dt / 3.0);
  belief.pv = pv_moved;
  belief.pv.diagonal() += process_noise * (dt * dt / 2.0);
  belief.vv.diagonal() += process_noise * dt;
}

}  // namespace foresight::predictors
