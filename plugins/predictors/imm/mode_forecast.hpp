// ModeForecast: one IMM mode's open-loop position forecast, its mean and covariance at any
// look-ahead tau from the mode's last update, built once per forecast and evaluated at every grid
// point of it.
//
// cv and ca are linear, with position rows of the Jacobian [I, tau I, tau^2/2 I] (cv does not own
// a, so its a blocks are zero), so J P J' + Q_pp is a polynomial in tau whose 3x3 coefficients
// come once from P's blocks:
//   pp + tau (pv + pv') + tau^2 (vv + (pa + pa')/2) + tau^3 (va + va')/2 + tau^4 aa/4
//      + tau^3 q_cv/3 I (cv)  or  + tau^5 q_ca/20 I (ca),
// and the mean is p + tau v + tau^2/2 a: a Horner evaluation per grid point instead of the flow's
// 3x3 products. ct's flow depends on omega tau through sines and cosines, so it is evaluated at
// each point by position_ahead(). Both equal position_ahead()'s covariance() up to rounding
// (mode_forecast_test.cpp).
#pragma once

#include <array>

#include "imm/motion_models.hpp"

namespace foresight::imm {

class ModeForecast {
 public:
  ModeForecast(MotionModel model, const StateVector& mean, const StateMatrix& covariance,
               const ProcessNoiseDensities& q);

  /// The position's mean and covariance tau >= 0 ahead.
  void at(double tau, Vec3& mean, Mat3& covariance) const;

 private:
  static constexpr int kDegree = 5;  ///< of ca's noise term, the highest power of tau

  MotionModel model_;
  StateVector state_;  ///< for ct's position_ahead()
  ProcessNoiseDensities q_;
  CovarianceBlocks blocks_;
  std::array<Vec3, 3> mean_coefficients_;               ///< cv, ca: of tau^0..2
  std::array<Mat3, kDegree + 1> covariance_coefficients_;  ///< cv, ca: of tau^0..5
};

}  // namespace foresight::imm
