#include "imm/mode_forecast.hpp"

namespace foresight::imm {

ModeForecast::ModeForecast(MotionModel model, const StateVector& mean,
                           const StateMatrix& covariance, const ProcessNoiseDensities& q)
    : model_(model), degree_(model == MotionModel::ca ? 5 : 3), state_(mean), q_(q) {
  if (model_ == MotionModel::ct) {
    turn_covariance_.topLeftCorner<6, 6>() = covariance.topLeftCorner<6, 6>();
    turn_covariance_.topRightCorner<6, 1>() = covariance.block<6, 1>(0, kTurnRate);
    turn_covariance_.bottomLeftCorner<1, 6>() = covariance.block<1, 6>(kTurnRate, 0);
    turn_covariance_(6, 6) = covariance(kTurnRate, kTurnRate);
    return;
  }
  const auto block = [&](int row, int col) -> Mat3 { return covariance.block<3, 3>(row, col); };
  const Mat3 pv = block(kPosition, kVelocity);
  const Mat3 pa = block(kPosition, kAcceleration);
  const Mat3 va = block(kVelocity, kAcceleration);
  mean_coefficients_ = {mean.segment<3>(kPosition), mean.segment<3>(kVelocity),
                        0.5 * mean.segment<3>(kAcceleration)};
  covariance_coefficients_ = {block(kPosition, kPosition),
                              pv + pv.transpose(),
                              block(kVelocity, kVelocity) + 0.5 * (pa + pa.transpose()),
                              0.5 * (va + va.transpose()),
                              0.25 * block(kAcceleration, kAcceleration),
                              Mat3::Zero()};
  if (model_ == MotionModel::cv)
    covariance_coefficients_[3].diagonal().array() += q_.cv_acceleration / 3.0;
  else
    covariance_coefficients_[5].diagonal().setConstant(q_.ca_jerk / 20.0);
}

void ModeForecast::at(double tau, Vec3& mean, Mat3& covariance) const {
  if (model_ == MotionModel::ct)
    turn_at(tau, mean, covariance);
  else
    linear_at(tau, mean, covariance);
}

void ModeForecast::linear_at(double tau, Vec3& mean, Mat3& covariance) const {
  mean = mean_coefficients_[0] + tau * (mean_coefficients_[1] + tau * mean_coefficients_[2]);
  covariance = covariance_coefficients_[degree_];
  for (int power = static_cast<int>(degree_) - 1; power >= 0; --power)
    covariance = covariance_coefficients_[static_cast<std::size_t>(power)] + tau * covariance;
}

void ModeForecast::turn_at(double tau, Vec3& mean, Mat3& covariance) const {
  const PositionAhead ahead = position_ahead(model_, state_, tau, q_);
  // J_p over (p, v, omega) is [I, S, g] on the horizontal rows, with S = a I + b Rot(pi/2), and
  // [e_z, tau e_vz, 0] on the vertical one: P J_p' and J_p (P J_p') are written on those blocks,
  // without the products with J_p's zeros (most of a dense 3 x 7 product).
  const double a = ahead.of_velocity(0, 0);
  const double b = ahead.of_velocity(1, 0);
  const Eigen::Vector2d g = ahead.of_turn_rate.head<2>();
  // P is symmetric, so P J_p' is built from P's (contiguous) columns rather than its rows.
  const TurnMatrix& p = turn_covariance_;
  Eigen::Matrix<double, kTurnSize, 3> p_jt;
  p_jt.col(0) = p.col(0) + (a * p.col(3) - b * p.col(4)) + g(0) * p.col(6);
  p_jt.col(1) = p.col(1) + (b * p.col(3) + a * p.col(4)) + g(1) * p.col(6);
  p_jt.col(2) = p.col(2) + tau * p.col(5);
  Mat3 c;
  c.row(0) = p_jt.row(0) + (a * p_jt.row(3) - b * p_jt.row(4)) + g(0) * p_jt.row(6);
  c.row(1) = p_jt.row(1) + (b * p_jt.row(3) + a * p_jt.row(4)) + g(1) * p_jt.row(6);
  c.row(2) = p_jt.row(2) + tau * p_jt.row(5);
  c += ahead.noise;
  mean = ahead.mean;
  covariance = 0.5 * (c + c.transpose());
}

}  // namespace foresight::imm
