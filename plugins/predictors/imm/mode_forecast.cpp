#include "imm/mode_forecast.hpp"

namespace foresight::imm {

ModeForecast::ModeForecast(MotionModel model, const StateVector& mean,
                           const StateMatrix& covariance, const ProcessNoiseDensities& q)
    : model_(model), state_(mean), q_(q), blocks_(covariance) {
  if (model_ == MotionModel::ct) return;
  const CovarianceBlocks& p = blocks_;
  mean_coefficients_ = {mean.segment<3>(kPosition), mean.segment<3>(kVelocity),
                        0.5 * mean.segment<3>(kAcceleration)};
  covariance_coefficients_ = {p.pp,
                              p.pv + p.pv.transpose(),
                              p.vv + 0.5 * (p.pa + p.pa.transpose()),
                              0.5 * (p.va + p.va.transpose()),
                              0.25 * p.aa,
                              Mat3::Zero()};
  if (model_ == MotionModel::cv)
    covariance_coefficients_[3].diagonal().array() += q_.cv_acceleration / 3.0;
  else
    covariance_coefficients_[5].diagonal().setConstant(q_.ca_jerk / 20.0);
}

void ModeForecast::at(double tau, Vec3& mean, Mat3& covariance) const {
  if (model_ == MotionModel::ct) {
    const PositionAhead ahead = position_ahead(model_, state_, tau, q_);
    mean = ahead.mean;
    covariance = ahead.covariance(blocks_);
    return;
  }
  mean = mean_coefficients_[0] + tau * (mean_coefficients_[1] + tau * mean_coefficients_[2]);
  covariance = covariance_coefficients_[kDegree];
  for (int power = kDegree - 1; power >= 0; --power)
    covariance = covariance_coefficients_[static_cast<std::size_t>(power)] + tau * covariance;
}

}  // namespace foresight::imm
