#include "filter_settings.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>

#include "cholesky3.hpp"
#include "foresight/errors.hpp"

namespace foresight::predictors {

void complete_filter_settings(FilterSettings& settings, const std::string& plugin) {
  if (settings.noise_source == NoiseSource::configured && !settings.measurement_variance)
    throw ConfigurationError(
        plugin +
        ": measurement_noise is 'configured' but measurement_variance is empty; give three "
        "per-axis variances (m^2) or use measurement_noise: sensing");
  if (settings.l_max < settings.l_min)
    throw ConfigurationError(plugin + ": l_max (" + std::to_string(settings.l_max) +
                             ") is smaller than l_min (" + std::to_string(settings.l_min) +
                             "); the forecast horizon needs l_min <= l_max");
  settings.gate_threshold = nis_gate_threshold(settings.gate_probability);
}

double nis_gate_threshold(double probability) {
  if (probability >= 1.0) return std::numeric_limits<double>::infinity();
  return boost::math::quantile(boost::math::chi_squared_distribution<double>(3.0), probability);
}

std::optional<Mat3> measurement_noise(const FilterSettings& settings, const Measurement& m) {
  Mat3 noise;
  if (settings.noise_source == NoiseSource::sensing && !m.covariance.isZero(0.0))
    noise = 0.5 * (m.covariance + m.covariance.transpose());
  else if (settings.measurement_variance)
    noise = settings.measurement_variance->asDiagonal();
  else
    return std::nullopt;
  if (!Cholesky3(noise).ok()) return std::nullopt;
  return noise;
}

std::size_t adaptive_horizon_steps(double speed, const FilterSettings& settings) {
  const double steps = std::ceil(speed * settings.t_plan / settings.d_step);
  // Clamped as a double first: a huge speed must not overflow the integer conversion.
  const double clamped =
      std::clamp(steps, static_cast<double>(settings.l_min), static_cast<double>(settings.l_max));
  return static_cast<std::size_t>(clamped);
}

}  // namespace foresight::predictors
