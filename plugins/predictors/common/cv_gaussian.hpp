// CvGaussian: the POF's belief about one obstacle, a Gaussian over the paper's state [q; q_dot],
// and its motion model (section IV-B, eqs. 8, 10, 11, 17, 18). kf_cv filters with it; the IMM's cv
// mode is the same model (its test checks it against predict()).
//
// The motion model is constant velocity driven by continuous white-noise acceleration of power
// spectral density q_i (m^2/s^3) on axis i (one q on every axis in the paper; the adaptive POF
// raises it per axis), discretised exactly over any interval dt, with D = diag(q):
//   A(dt) = [I, dt I; 0, I],   Q(dt) = [dt^3/3 D, dt^2/2 D; dt^2/2 D, dt D].
// This Q composes exactly: A(b) Q(a) A(b)' + Q(b) = Q(a + b). So predicting over two intervals
// equals predicting over their sum, measurements may arrive at any times (non-uniform dt), and the
// open-loop recursion of eq. 18 has a closed form (PositionCovarianceAhead).
//
// A's blocks are multiples of I_3 and Q's are diagonal, so the covariance is kept as its three
// distinct 3x3 blocks and every formula below is a handful of 3x3 operations instead of dense 6x6
// products.
#pragma once

#include "foresight/types.hpp"

namespace foresight::predictors {

struct CvGaussian {
  Vec3 position = Vec3::Zero();  ///< mean of q
  Vec3 velocity = Vec3::Zero();  ///< mean of q_dot
  Mat3 pp = Mat3::Zero();        ///< Cov(q, q)
  Mat3 pv = Mat3::Zero();        ///< Cov(q, q_dot); Cov(q_dot, q) is its transpose
  Mat3 vv = Mat3::Zero();        ///< Cov(q_dot, q_dot)

  Vec6 state() const;
  Mat6 covariance() const;
  static CvGaussian from(const Vec6& state, const Mat6& covariance);
};

/// Eqs. 10-11 over dt >= 0: x <- A(dt) x, P <- A(dt) P A(dt)' + Q(dt).
void predict(CvGaussian& belief, double dt, const Vec3& process_noise);

/// The position block of A(tau) P A(tau)' + Q(tau), i.e. eq. 18 applied up to look-ahead tau, in
/// closed form: Ppp + tau (Ppv + Ppv') + tau^2 Pvv + tau^3 / 3 D. Built once per forecast and
/// evaluated at every grid point. with_gains(g, s) is the same form for any linear velocity model
/// that moves the mean by g q_dot and adds s D (velocity_reversion.hpp); at(tau) is g = tau,
/// s = tau^3 / 3.
class PositionCovarianceAhead {
 public:
  PositionCovarianceAhead(const CvGaussian& belief, const Vec3& process_noise)
      : pp_(belief.pp),
        cross_(belief.pv + belief.pv.transpose()),
        vv_(belief.vv),
        process_noise_(process_noise) {}

  Mat3 at(double tau) const { return with_gains(tau, tau * tau * tau / 3.0); }

  Mat3 with_gains(double displacement_gain, double noise_variance) const {
    Mat3 p = pp_ + displacement_gain * (cross_ + displacement_gain * vv_);
    p.diagonal() += process_noise_ * noise_variance;
    return p;
  }

 private:
  Mat3 pp_;
  Mat3 cross_;
  Mat3 vv_;
  Vec3 process_noise_;
};

}  // namespace foresight::predictors
