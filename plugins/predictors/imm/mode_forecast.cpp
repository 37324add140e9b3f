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
  // J_p = [I, V, w] over (p, v, omega), so J_p P and (J_p P) J_p' are sums over P's row blocks
  // and then over the result's column blocks: no products with J_p's identity block.
  const TurnMatrix& p = turn_covariance_;
  const Eigen::Matrix<double, 3, kTurnSize> rows_p = p.topRows<3>() +
                                                     ahead.of_velocity * p.middleRows<3>(3) +
                                                     ahead.of_turn_rate * p.row(6);
  const Mat3 c = rows_p.leftCols<3>() + rows_p.middleCols<3>(3) * ahead.of_velocity.transpose() +
                 rows_p.col(6) * ahead.of_turn_rate.transpose() + ahead.noise;
  mean = ahead.mean;
  covariance = 0.5 * (c + c.transpose());
}

}  // namespace foresight::imm
