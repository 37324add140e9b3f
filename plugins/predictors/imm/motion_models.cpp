#include "motion_models.hpp"

#include <cmath>

namespace foresight::imm {
namespace {

using Mat2 = Eigen::Matrix2d;
using Vec2 = Eigen::Vector2d;

/// Rot(pi/2): J v is v turned a quarter to the left.
Mat2 quarter_turn() {
  Mat2 j;
  j << 0.0, -1.0, 1.0, 0.0;
  return j;
}

/// The trigonometric ratios of the turn at angle x = omega tau, by their series when x is small
/// (where the closed forms lose every digit to cancellation).
struct TurnRatios {
  double sin_ratio;    ///< sin x / x
  double cos_ratio;    ///< (1 - cos x) / x^2
  double cubic_ratio;  ///< (x - sin x) / x^3
  double dsin_ratio;   ///< (x cos x - sin x) / x^2, d/dx of sin x / x times x
  double dcos_ratio;   ///< (x sin x - 1 + cos x) / x^2

  /// s and c are sin x and cos x (given, so that a forecast can step them along its grid).
  TurnRatios(double x, double s, double c) {
    const double x2 = x * x;
    if (std::abs(x) < 1e-3) {
      sin_ratio = 1.0 - x2 / 6.0 + x2 * x2 / 120.0;
      cos_ratio = 0.5 - x2 / 24.0 + x2 * x2 / 720.0;
      cubic_ratio = 1.0 / 6.0 - x2 / 120.0 + x2 * x2 / 5040.0;
      dsin_ratio = -x / 3.0 + x * x2 / 30.0;
      dcos_ratio = 0.5 - x2 / 8.0 + x2 * x2 / 144.0;
      return;
    }
    // One division: the ratios are evaluated at every forecast grid point, where five dependent
    // divisions were most of their cost.
    const double inverse = 1.0 / x;
    const double inverse2 = inverse * inverse;
    sin_ratio = s * inverse;
    cos_ratio = (1.0 - c) * inverse2;
    cubic_ratio = (x - s) * inverse2 * inverse;
    dsin_ratio = (x * c - s) * inverse2;
    dcos_ratio = (x * s - 1.0 + c) * inverse2;
  }
};

PositionAhead cv_position_ahead(const StateVector& x, double tau, const ProcessNoiseDensities& q) {
  PositionAhead ahead;
  ahead.mean = x.segment<3>(kPosition) + tau * x.segment<3>(kVelocity);
  ahead.of_velocity = tau * Mat3::Identity();
  ahead.noise.diagonal().setConstant(q.cv_acceleration * tau * tau * tau / 3.0);
  return ahead;
}

PositionAhead ca_position_ahead(const StateVector& x, double tau, const ProcessNoiseDensities& q) {
  PositionAhead ahead;
  const double half_tau2 = 0.5 * tau * tau;
  ahead.mean = x.segment<3>(kPosition) + tau * x.segment<3>(kVelocity) +
               half_tau2 * x.segment<3>(kAcceleration);
  ahead.of_velocity = tau * Mat3::Identity();
  ahead.of_acceleration = half_tau2;
  ahead.noise.diagonal().setConstant(q.ca_jerk * tau * tau * tau * tau * tau / 20.0);
  return ahead;
}

PositionAhead ct_position_ahead(const StateVector& x, double tau, const ProcessNoiseDensities& q) {
  const TurnFlow flow = turn_flow(x(kTurnRate), tau, q);
  const Mat2 j = quarter_turn();
  const Vec2 v_h = x.segment<2>(kVelocity);
  const Vec2 lateral = j * v_h;

  PositionAhead ahead;
  ahead.of_velocity.topLeftCorner<2, 2>() = flow.along * Mat2::Identity() + flow.across * j;
  ahead.of_velocity(2, 2) = tau;
  ahead.mean = x.segment<3>(kPosition) + ahead.of_velocity * x.segment<3>(kVelocity);
  ahead.of_turn_rate.head<2>() = flow.rate_along * v_h + flow.rate_across * lateral;
  ahead.noise.topLeftCorner<2, 2>() =
      flow.isotropic_noise * Mat2::Identity() + flow.lateral_noise * lateral * lateral.transpose();
  ahead.noise(2, 2) = flow.vertical_noise;
  return ahead;
}

/// The rows and noise blocks below the position rows, for each model.
void cv_rest(const StateVector& x, double tau, const ProcessNoiseDensities& q, Transition& t) {
  t.mean.segment<3>(kVelocity) = x.segment<3>(kVelocity);
  t.jacobian.block<3, 3>(kVelocity, kVelocity).setIdentity();
  const double qa = q.cv_acceleration;
  t.noise.block<3, 3>(kPosition, kVelocity).diagonal().setConstant(qa * tau * tau / 2.0);
  t.noise.block<3, 3>(kVelocity, kVelocity).diagonal().setConstant(qa * tau);
}

void ca_rest(const StateVector& x, double tau, const ProcessNoiseDensities& q, Transition& t) {
  t.mean.segment<3>(kVelocity) = x.segment<3>(kVelocity) + tau * x.segment<3>(kAcceleration);
  t.mean.segment<3>(kAcceleration) = x.segment<3>(kAcceleration);
  t.jacobian.block<3, 3>(kVelocity, kVelocity).setIdentity();
  t.jacobian.block<3, 3>(kVelocity, kAcceleration).diagonal().setConstant(tau);
  t.jacobian.block<3, 3>(kAcceleration, kAcceleration).setIdentity();
  const double qj = q.ca_jerk;
  const double tau2 = tau * tau;
  const double tau3 = tau2 * tau;
  t.noise.block<3, 3>(kPosition, kVelocity).diagonal().setConstant(qj * tau2 * tau2 / 8.0);
  t.noise.block<3, 3>(kPosition, kAcceleration).diagonal().setConstant(qj * tau3 / 6.0);
  t.noise.block<3, 3>(kVelocity, kVelocity).diagonal().setConstant(qj * tau3 / 3.0);
  t.noise.block<3, 3>(kVelocity, kAcceleration).diagonal().setConstant(qj * tau2 / 2.0);
  t.noise.block<3, 3>(kAcceleration, kAcceleration).diagonal().setConstant(qj * tau);
}

void ct_rest(const StateVector& x, double tau, const ProcessNoiseDensities& q, Transition& t) {
  const double omega = x(kTurnRate);
  const double angle = omega * tau;
  const TurnRatios r(angle, std::sin(angle), std::cos(angle));
  const Mat2 j = quarter_turn();
  const Mat2 rotation = std::cos(angle) * Mat2::Identity() + std::sin(angle) * j;
  const Vec2 v_h = x.segment<2>(kVelocity);
  const Vec2 lateral = j * v_h;
  const double tau2 = tau * tau;
  const double tau3 = tau2 * tau;

  t.mean.segment<2>(kVelocity) = rotation * v_h;
  t.mean(kVelocity + 2) = x(kVelocity + 2);
  t.mean(kTurnRate) = omega;
  t.jacobian.block<2, 2>(kVelocity, kVelocity) = rotation;
  t.jacobian(kVelocity + 2, kVelocity + 2) = 1.0;
  t.jacobian.block<2, 1>(kVelocity, kTurnRate) = tau * j * rotation * v_h;
  t.jacobian(kTurnRate, kTurnRate) = 1.0;

  const double qa = q.ct_acceleration;
  const double qw = q.ct_turn_rate;
  const Mat2 along_lateral = lateral * lateral.transpose();
  t.noise.block<2, 2>(kPosition, kVelocity) =
      qa * (tau2 * r.cos_ratio * Mat2::Identity() - omega * tau3 * r.cubic_ratio * j) +
      qw * tau2 * tau2 / 8.0 * along_lateral;
  t.noise(kPosition + 2, kVelocity + 2) = qa * tau2 / 2.0;
  t.noise.block<2, 2>(kVelocity, kVelocity) =
      qa * tau * Mat2::Identity() + qw * tau3 / 3.0 * along_lateral;
  t.noise(kVelocity + 2, kVelocity + 2) = qa * tau;
  t.noise.block<2, 1>(kPosition, kTurnRate) = qw * tau3 / 6.0 * lateral;
  t.noise.block<2, 1>(kVelocity, kTurnRate) = qw * tau2 / 2.0 * lateral;
  t.noise(kTurnRate, kTurnRate) = qw * tau;
}

}  // namespace

const char* to_string(MotionModel model) {
  switch (model) {
    case MotionModel::cv:
      return "cv";
    case MotionModel::ca:
      return "ca";
    case MotionModel::ct:
      return "ct";
  }
  return "?";
}

StateVector owned_components(MotionModel model) {
  StateVector owned = StateVector::Zero();
  owned.head<6>().setOnes();
  if (model == MotionModel::ca) owned.segment<3>(kAcceleration).setOnes();
  if (model == MotionModel::ct) owned(kTurnRate) = 1.0;
  return owned;
}

TurnFlow turn_flow(double omega, double tau, const ProcessNoiseDensities& q) {
  const double angle = omega * tau;
  return turn_flow(omega, tau, std::sin(angle), std::cos(angle), q);
}

TurnFlow turn_flow(double omega, double tau, double sin_angle, double cos_angle,
                   const ProcessNoiseDensities& q) {
  const TurnRatios r(omega * tau, sin_angle, cos_angle);
  const double tau2 = tau * tau;
  const double tau3 = tau2 * tau;
  TurnFlow flow;
  flow.along = tau * r.sin_ratio;
  flow.across = omega * tau2 * r.cos_ratio;
  flow.rate_along = tau2 * r.dsin_ratio;
  flow.rate_across = tau2 * r.dcos_ratio;
  flow.isotropic_noise = q.ct_acceleration * 2.0 * tau3 * r.cubic_ratio;
  flow.lateral_noise = q.ct_turn_rate * tau * tau * tau * tau * tau / 20.0;
  flow.vertical_noise = q.ct_acceleration * tau3 / 3.0;
  return flow;
}

PositionAhead position_ahead(MotionModel model, const StateVector& x, double tau,
                             const ProcessNoiseDensities& q) {
  switch (model) {
    case MotionModel::cv:
      return cv_position_ahead(x, tau, q);
    case MotionModel::ca:
      return ca_position_ahead(x, tau, q);
    case MotionModel::ct:
      return ct_position_ahead(x, tau, q);
  }
  return {};
}

Transition propagate(MotionModel model, const StateVector& x, double tau,
                     const ProcessNoiseDensities& q) {
  const PositionAhead ahead = position_ahead(model, x, tau, q);
  Transition t;
  t.mean.setZero();
  t.jacobian.setZero();
  t.noise.setZero();
  t.mean.segment<3>(kPosition) = ahead.mean;
  t.jacobian.block<3, 3>(kPosition, kPosition).setIdentity();
  t.jacobian.block<3, 3>(kPosition, kVelocity) = ahead.of_velocity;
  t.jacobian.block<3, 3>(kPosition, kAcceleration).diagonal().setConstant(ahead.of_acceleration);
  t.jacobian.block<3, 1>(kPosition, kTurnRate) = ahead.of_turn_rate;
  t.noise.block<3, 3>(kPosition, kPosition) = ahead.noise;
  switch (model) {
    case MotionModel::cv:
      cv_rest(x, tau, q, t);
      break;
    case MotionModel::ca:
      ca_rest(x, tau, q, t);
      break;
    case MotionModel::ct:
      ct_rest(x, tau, q, t);
      break;
  }
  // Q is written as its upper blocks; the lower ones are their transposes (copied in place).
  for (int col = 0; col < kStateSize; ++col)
    for (int row = col + 1; row < kStateSize; ++row) t.noise(row, col) = t.noise(col, row);
  return t;
}

}  // namespace foresight::imm
