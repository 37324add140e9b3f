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
// omega tau through sines and cosines, but only through the scalars of turn_flow(): its
// horizontal position deviation is
//   u_0 + along u_1 + across u_2 + rate_along u_3 + rate_across u_4,
//   u_0 = dp_h, u_1 = dv_h, u_2 = J dv_h, u_3 = v_h domega, u_4 = J v_h domega  (J = Rot(pi/2)),
// and its vertical one dp_z + tau dv_z. The covariances of the u's and of dp_z, dv_z (2 x 2
// blocks of T P T', T the 12 x 7 map from ct's 7 components, one nonzero a row) come once from P,
// so a grid point costs its turn_flow() and the 15 pairs of u's weighted by products of its
// scalars, instead of a 3 x 7 Jacobian product. Both equal the position block of propagate()'s
// full prediction (mode_forecast_test.cpp).
#pragma once

#include <array>
#include <cstddef>

#include "motion_models.hpp"

namespace foresight::imm {

class ModeForecast {
 public:
  ModeForecast(MotionModel model, const StateVector& mean, const StateMatrix& covariance,
               const ProcessNoiseDensities& q);

  /// The position's mean and covariance tau >= 0 ahead.
  void at(double tau, Vec3& mean, Mat3& covariance) const;

  /// Starts a walk along the grid first + k step, k = 0, 1, ..., which next() returns in turn:
  /// what at() gives there, except that ct turns the sine and cosine of its turn angle by the
  /// rotation of one step (angle addition) instead of evaluating them at every point, so they
  /// drift by about an ulp a step.
  void start_grid(double first, double step);
  void next(Vec3& mean, Mat3& covariance);

 private:
  /// ct's position moments: those of the horizontal deviations u_0..u_4, by pairs (m <= n:
  /// E[u_m u_n'] + E[u_n u_m'] for m < n), their covariances with dp_z and dv_z, and the
  /// vertical ones.
  struct TurnMoments {
    static constexpr int kTerms = 5;
    std::array<Eigen::Matrix2d, kTerms*(kTerms + 1) / 2> pairs;
    std::array<Eigen::Vector2d, kTerms> with_position_z;
    std::array<Eigen::Vector2d, kTerms> with_velocity_z;
    double position_z = 0.0;           ///< var dp_z
    double position_velocity_z = 0.0;  ///< 2 cov(dp_z, dv_z)
    double velocity_z = 0.0;           ///< var dv_z
    Eigen::Matrix2d lateral_outer;     ///< (J v_h)(J v_h)'
  };

  void linear_at(double tau, Vec3& mean, Mat3& covariance) const;
  void turn_at(double tau, double sin_angle, double cos_angle, Vec3& mean, Mat3& covariance) const;
  void set_turn_moments(const StateMatrix& covariance);

  MotionModel model_;
  std::size_t degree_;  ///< of the covariance polynomial: 3 for cv, 5 for ca (its noise term)
  StateVector state_;
  ProcessNoiseDensities q_;
  std::array<Vec3, 3> mean_coefficients_;        ///< cv, ca: of tau^0..2
  std::array<Mat3, 6> covariance_coefficients_;  ///< cv, ca: of tau^0..degree_
  TurnMoments turn_;                             ///< ct

  /// The grid walk: the next point's index, and ct's sine and cosine there and of one step.
  struct GridWalk {
    double first = 0.0;
    double step = 0.0;
    double next_index = 0.0;
    double sin_angle = 0.0;
    double cos_angle = 1.0;
    double sin_step = 0.0;
    double cos_step = 1.0;
  };
  GridWalk walk_;
};

}  // namespace foresight::imm
