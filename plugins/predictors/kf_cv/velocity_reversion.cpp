#include "velocity_reversion.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace foresight::kf_cv {
namespace {

/// Below this a = tau / tau_c the closed form of s loses digits to cancellation (its terms of
/// order a and a^2 cancel); the series is used instead.
constexpr double kSeriesBelow = 0.1;

/// s / tau_c^3 = sum_{n >= 3} (-1)^(n+1) (2^(n-1) - 2) a^n / n!, to double precision for a < 0.1.
double scaled_variance_series(double a) {
  double sum = 0.0;
  double term = a * a * a / 6.0;  // a^n / n! at n = 3
  double sign = 1.0;
  double two_power = 4.0;  // 2^(n-1)
  for (int n = 3; n <= 14; ++n) {
    sum += sign * (two_power - 2.0) * term;
    term *= a / (n + 1);
    sign = -sign;
    two_power *= 2.0;
  }
  return sum;
}

}  // namespace

VelocityReversion::VelocityReversion(double time_constant) : time_constant_(time_constant) {
  if (!(time_constant > 0.0))
    throw std::invalid_argument("VelocityReversion: the time constant must be > 0 s, got " +
                                std::to_string(time_constant));
}

double VelocityReversion::displacement_gain(double tau) const {
  if (std::isinf(time_constant_)) return tau;
  return -time_constant_ * std::expm1(-tau / time_constant_);
}

double VelocityReversion::noise_position_variance(double tau) const {
  if (std::isinf(time_constant_)) return tau * tau * tau / 3.0;
  const double a = tau / time_constant_;
  const double scaled = a < kSeriesBelow ? scaled_variance_series(a)
                                         : a + 2.0 * std::expm1(-a) - 0.5 * std::expm1(-2.0 * a);
  return time_constant_ * time_constant_ * time_constant_ * scaled;
}

}  // namespace foresight::kf_cv
