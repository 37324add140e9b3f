// FilterSettings: what the built-in Gaussian track filters share (kf_cv's POF, and the IMM on top
// of its own motion models), the parameters that set it, and the rules that use it: where the
// measurement noise R comes from, sigma_v0, the NIS gate and its restart, the forecast grid, the
// adaptive horizon of eq. 19 and the inflation margin. Both plugins declare these keys with
// filter_settings_parameters() and read them with filter_settings(), so a key means the same in
// each and is checked by the same rules.
//
// Measurement noise R: a measurement's own covariance is the sensing source's statement of its
// noise and is used when it is nonzero (measurement_noise: sensing); otherwise, or always with
// measurement_noise: configured, R = diag(measurement_variance). The default variances are the
// paper's Crazyflie motion-capture figures (section IV-D). An empty measurement_variance means
// "only the sensing source knows R": a measurement without a covariance is then rejected as
// invalid (the host cannot know in advance whether its sensing source supplies one).
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "foresight/measurement.hpp"
#include "foresight/params.hpp"
#include "foresight/types.hpp"

namespace foresight::predictors {

enum class NoiseSource {
  sensing,     ///< the measurement's covariance when nonzero, else the configured variances
  configured,  ///< always the configured variances
};

/// Built by filter_settings(). The initialisers are the schema's defaults, except that a
/// default-constructed FilterSettings has no gate (gate_probability 1).
struct FilterSettings {
  std::optional<Mat3> configured_noise;  ///< diag(measurement_variance), if given
  NoiseSource noise_source = NoiseSource::sensing;
  double initial_velocity_sigma = 10.0;  ///< m/s
  double gate_probability = 1.0;
  double gate_threshold = std::numeric_limits<double>::infinity();  ///< chi2_3 quantile; inf: off
  int max_consecutive_outliers = 5;
  double forecast_step = 0.1;  ///< s
  int l_min = 10;              ///< eq. 19
  int l_max = 200;
  double t_plan = 2.0;  ///< s, eq. 19
  double d_step = 0.5;  ///< m, eq. 19
  double margin = 0.0;  ///< m
};

/// The specs of the keys above: measurement_variance, measurement_noise, initial_velocity_sigma,
/// gate_probability, max_consecutive_outliers, forecast_step, l_min, l_max, t_plan, d_step, margin.
std::vector<ParamSpec> filter_settings_parameters();

/// `params` has been resolved against a schema holding filter_settings_parameters(). Checks what
/// the schema cannot (combinations) and throws ConfigurationError naming `plugin` and the keys.
FilterSettings filter_settings(const Params& params, const std::string& plugin);

/// The NIS threshold that a consistent filter's innovations stay below with `probability`: the
/// chi-square (3 dof) quantile; infinity for probability 1 (gating off).
double nis_gate_threshold(double probability);

/// The R to use for `m`, or nullopt when there is none or it is not positive definite.
std::optional<Mat3> measurement_noise(const FilterSettings& settings, const Measurement& m);

/// L of eq. 19 for an obstacle moving at `speed`, clamped to [l_min, l_max].
std::size_t adaptive_horizon_steps(double speed, const FilterSettings& settings);

}  // namespace foresight::predictors
