#include "mode_forecast.hpp"

#include <cmath>

namespace foresight::imm {
namespace {

constexpr int kTurnSize = 7;     ///< the components ct owns: p, v, omega
constexpr int kDeviations = 12;  ///< u_0..u_4 (2 each), dp_z, dv_z
using Vec2 = Eigen::Vector2d;

/// T m for ct's map T from (p, v, omega) to its deviations: the rows of u_0 = dp_h, u_1 = dv_h,
/// u_2 = J dv_h, u_3 = v_h domega, u_4 = J v_h domega, dp_z and dv_z.
template <int Cols>
Eigen::Matrix<double, kDeviations, Cols> deviations(const Eigen::Matrix<double, kTurnSize, Cols>& m,
                                                    const Vec2& v_h) {
  Eigen::Matrix<double, kDeviations, Cols> u;
  u.row(0) = m.row(0);
  u.row(1) = m.row(1);
  u.row(2) = m.row(3);
  u.row(3) = m.row(4);
  u.row(4) = -m.row(4);
  u.row(5) = m.row(3);
  u.row(6) = v_h(0) * m.row(6);
  u.row(7) = v_h(1) * m.row(6);
  u.row(8) = -v_h(1) * m.row(6);
  u.row(9) = v_h(0) * m.row(6);
  u.row(10) = m.row(2);
  u.row(11) = m.row(5);
  return u;
}

}  // namespace

ModeForecast::ModeForecast(MotionModel model, const StateVector& mean,
                           const StateMatrix& covariance, const ProcessNoiseDensities& q)
    : model_(model), degree_(model == MotionModel::ca ? 5 : 3), state_(mean), q_(q) {
  if (model_ == MotionModel::ct) {
    set_turn_moments(covariance);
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
  if (model_ != MotionModel::ct) return linear_at(tau, mean, covariance);
  const double angle = state_(kTurnRate) * tau;
  turn_at(tau, std::sin(angle), std::cos(angle), mean, covariance);
}

void ModeForecast::start_grid(double first, double step) {
  const double omega = state_(kTurnRate);
  walk_ = {first,
           step,
           0.0,
           std::sin(omega * first),
           std::cos(omega * first),
           std::sin(omega * step),
           std::cos(omega * step)};
}

void ModeForecast::next(Vec3& mean, Mat3& covariance) {
  const double tau = walk_.first + walk_.next_index * walk_.step;
  walk_.next_index += 1.0;
  if (model_ != MotionModel::ct) return linear_at(tau, mean, covariance);
  turn_at(tau, walk_.sin_angle, walk_.cos_angle, mean, covariance);
  const double sin_next = walk_.sin_angle * walk_.cos_step + walk_.cos_angle * walk_.sin_step;
  walk_.cos_angle = walk_.cos_angle * walk_.cos_step - walk_.sin_angle * walk_.sin_step;
  walk_.sin_angle = sin_next;
}

void ModeForecast::linear_at(double tau, Vec3& mean, Mat3& covariance) const {
  mean = mean_coefficients_[0] + tau * (mean_coefficients_[1] + tau * mean_coefficients_[2]);
  covariance = covariance_coefficients_[degree_];
  for (int power = static_cast<int>(degree_) - 1; power >= 0; --power)
    covariance = covariance_coefficients_[static_cast<std::size_t>(power)] + tau * covariance;
}

void ModeForecast::set_turn_moments(const StateMatrix& covariance) {
  Eigen::Matrix<double, kTurnSize, kTurnSize> p;
  p.topLeftCorner<6, 6>() = covariance.topLeftCorner<6, 6>();
  p.topRightCorner<6, 1>() = covariance.block<6, 1>(0, kTurnRate);
  p.bottomLeftCorner<1, 6>() = covariance.block<1, 6>(kTurnRate, 0);
  p(6, 6) = covariance(kTurnRate, kTurnRate);
  const Vec2 v_h = state_.segment<2>(kVelocity);
  // T P T' = T (T P)': P is symmetric.
  const Eigen::Matrix<double, kTurnSize, kDeviations> tp_transposed =
      deviations(p, v_h).transpose();
  const Eigen::Matrix<double, kDeviations, kDeviations> g = deviations(tp_transposed, v_h);
  std::size_t pair = 0;
  for (int m = 0; m < TurnMoments::kTerms; ++m) {
    turn_.pairs[pair++] = g.block<2, 2>(2 * m, 2 * m);
    for (int n = m + 1; n < TurnMoments::kTerms; ++n)
      turn_.pairs[pair++] = g.block<2, 2>(2 * m, 2 * n) + g.block<2, 2>(2 * n, 2 * m);
    turn_.with_position_z[static_cast<std::size_t>(m)] = g.block<2, 1>(2 * m, 10);
    turn_.with_velocity_z[static_cast<std::size_t>(m)] = g.block<2, 1>(2 * m, 11);
  }
  turn_.position_z = g(10, 10);
  turn_.position_velocity_z = g(10, 11) + g(11, 10);
  turn_.velocity_z = g(11, 11);
  const Vec2 lateral(-v_h(1), v_h(0));
  turn_.lateral_outer = lateral * lateral.transpose();
}

void ModeForecast::turn_at(double tau, double sin_angle, double cos_angle, Vec3& mean,
                           Mat3& covariance) const {
  const TurnFlow flow = turn_flow(state_(kTurnRate), tau, sin_angle, cos_angle, q_);
  const std::array<double, TurnMoments::kTerms> weight = {1.0, flow.along, flow.across,
                                                          flow.rate_along, flow.rate_across};
  Eigen::Matrix2d horizontal =
      flow.isotropic_noise * Eigen::Matrix2d::Identity() + flow.lateral_noise * turn_.lateral_outer;
  Vec2 with_vertical = Vec2::Zero();
  std::size_t pair = 0;
  for (std::size_t m = 0; m < weight.size(); ++m) {
    for (std::size_t n = m; n < weight.size(); ++n)
      horizontal += (weight[m] * weight[n]) * turn_.pairs[pair++];
    with_vertical += weight[m] * (turn_.with_position_z[m] + tau * turn_.with_velocity_z[m]);
  }
  Mat3 c;
  c.topLeftCorner<2, 2>() = horizontal;
  c.topRightCorner<2, 1>() = with_vertical;
  c.bottomLeftCorner<1, 2>() = with_vertical.transpose();
  c(2, 2) = turn_.position_z + tau * (turn_.position_velocity_z + tau * turn_.velocity_z) +
            flow.vertical_noise;
  const Vec2 v_h = state_.segment<2>(kVelocity);
  mean.head<2>() =
      state_.segment<2>(kPosition) + flow.along * v_h + flow.across * Vec2(-v_h(1), v_h(0));
  mean(2) = state_(kPosition + 2) + tau * state_(kVelocity + 2);
  covariance = 0.5 * (c + c.transpose());
}

}  // namespace foresight::imm
