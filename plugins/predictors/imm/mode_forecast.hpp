// ModeForecast: one IMM mode's open-loop position forecast, its mean and covariance at any
// look-ahead tau from the mode's last update, built once per forecast and evaluated at every grid
// point of it (the filter's forecast does this for every mode at every point, so it is most of
// the forecast's cost).
//
// cv and ca are linear, with position rows of the Jacobian [I, tau I, tau^2/2 I] (cv does not own
// a, so its a blocks are zero), so J P J' + Q_pp is a polynomial in tau whose 3x3 coefficients
// come once from P's blocks:
//   pp + tau (pv + pv') + tau^2 (vv + (pa + pa')/2) + tau^3 (va + va')/2 + tau^4 aa/4
//      + tau^3 q_cv/3 I (cv)  or  + tau^5 q_ca/20 I (ca),
// and the mean is p + tau v + tau^2/2 a: a Horner evaluation per grid point. ct's flow depends on
// omega tau through sines and cosines, so position_ahead() gives its position rows J_p at each
// point, and J_p P J_p' + Q_pp is taken over the 7 components ct owns (p, v, omega). Both equal
// the position block of propagate()'s full prediction (mode_forecast_test.cpp).
#pragma once

#include <array>
#include <cstddef>

#include "imm/motion_models.hpp"

namespace foresight::imm {

class ModeForecast {
 public:
  ModeForecast(MotionModel model, const StateVector& mean, const StateMatrix& covariance,
               const ProcessNoiseDensities& q);

  /// The position's mean and covariance tau >= 0 ahead.
  void at(double tau, Vec3& mean, Mat3& covariance) const;

 private:
  static constexpr int kTurnSize = 7;  ///< the components ct owns: p, v, omega
  using TurnMatrix = Eigen::Matrix<double, kTurnSize, kTurnSize>;

  void linear_at(double tau, Vec3& mean, Mat3& covariance) const;
  void turn_at(double tau, Vec3& mean, Mat3& covariance) const;

  MotionModel model_;
  std::size_t degree_;  ///< of the covariance polynomial: 3 for cv, 5 for ca (its noise term)
  StateVector state_;
  ProcessNoiseDensities q_;
  std::array<Vec3, 3> mean_coefficients_;                  ///< cv, ca: of tau^0..2
  std::array<Mat3, 6> covariance_coefficients_;  ///< cv, ca: of tau^0..degree_
  TurnMatrix turn_covariance_;                             ///< ct: P over p, v, omega
};

}  // namespace foresight::imm
