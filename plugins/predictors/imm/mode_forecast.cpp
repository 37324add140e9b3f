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
  // [e_z, tau e_vz, 0] on the vertical one: J_p P and (J_p P) J_p' are written on those blocks,
  // without the products with J_p's zeros (most of a dense 3 x 7 product).
  const double a = ahead.of_velocity(0, 0);
  const double b = ahead.of_velocity(1, 0);
  const Eigen::Vector2d g = ahead.of_turn_rate.head<2>();
  const TurnMatrix& p = turn_covariance_;
  Eigen::Matrix<double, 3, kTurnSize> rows_p;
  rows_p.row(0) = p.row(0) + (a * p.row(3) - b * p.row(4)) + g(0) * p.row(6);
  rows_p.row(1) = p.row(1) + (b * p.row(3) + a * p.row(4)) + g(1) * p.row(6);
  rows_p.row(2) = p.row(2) + tau * p.row(5);
  Mat3 c;
  c.leftCols<2>() = rows_p.leftCols<2>() +
                    (rows_p.col(3) * Eigen::RowVector2d(a, b) +
                     rows_p.col(4) * Eigen::RowVector2d(-b, a)) +
                    rows_p.col(6) * g.transpose();
  c.col(2) = rows_p.col(2) + tau * rows_p.col(5);
  c += ahead.noise;
  mean = ahead.mean;
  covariance = 0.5 * (c + c.transpose());
}

}  // namespace foresight::imm
