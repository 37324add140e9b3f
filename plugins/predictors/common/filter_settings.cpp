#include "filter_settings.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>

#include "cholesky3.hpp"
#include "forecast_grid.hpp"
#include "foresight/errors.hpp"

namespace foresight::predictors {

std::vector<ParamSpec> filter_settings_parameters() {
  return {
      ParamSpec::real_list("measurement_variance", {0.0197, 0.0215, 0.0034},
                           "per-axis variance of R used when a measurement carries no "
                           "covariance (default: the paper's Crazyflie figures); [] = the "
                           "sensing source must supply R")
          .sizes({0, 3})
          .greater_than(0.0)
          .at_most(1e6)
          .in("m^2"),
      ParamSpec::text("measurement_noise", "sensing",
                      "where R comes from: sensing = the measurement's covariance when "
                      "nonzero, else measurement_variance; configured = measurement_variance")
          .one_of({"sensing", "configured"}),
      ParamSpec::real("initial_velocity_sigma", 10.0,
                      "sigma_v0: standard deviation of the unknown initial velocity per axis; "
                      "it also gates the second measurement, so cover the fastest obstacle")
          .greater_than(0.0)
          .at_most(1e4)
          .in("m/s"),
      ParamSpec::real("gate_probability", 0.9999,
                      "probability that a consistent measurement passes the NIS gate "
                      "(chi-square, 3 dof); 1 disables gating")
          .greater_than(0.0)
          .at_most(1.0),
      ParamSpec::integer("max_consecutive_outliers", 5,
                         "outliers rejected in a row before the next one restarts the "
                         "filter from it (so that a real manoeuvre is not locked out)")
          .at_least(0)
          .at_most(1000000),
      forecast_step_param(),
      ParamSpec::integer("l_min", 10, "L_min of eq. 19: fewest forecast steps")
          .at_least(1)
          .at_most(100000),
      ParamSpec::integer("l_max", 200, "most forecast steps (caps eq. 19 for fast obstacles)")
          .at_least(1)
          .at_most(100000),
      ParamSpec::real("t_plan", 2.0, "T_plan of eq. 19: the agent's planning timeframe")
          .greater_than(0.0)
          .at_most(600.0)
          .in("s"),
      ParamSpec::real("d_step", 0.5, "d_step of eq. 19: spatial step of collision checks")
          .greater_than(0.0)
          .at_most(1000.0)
          .in("m"),
      margin_param(),
  };
}

FilterSettings filter_settings(const Params& params, const std::string& plugin) {
  FilterSettings settings;
  const std::vector<double>& variance = params.real_list("measurement_variance");
  if (!variance.empty())
    settings.configured_noise = Vec3(variance[0], variance[1], variance[2]).asDiagonal();
  settings.noise_source = params.text("measurement_noise") == "configured" ? NoiseSource::configured
                                                                           : NoiseSource::sensing;
  if (settings.noise_source == NoiseSource::configured && !settings.configured_noise)
    throw ConfigurationError(
        plugin +
        ": measurement_noise is 'configured' but measurement_variance is empty; give three "
        "per-axis variances (m^2) or use measurement_noise: sensing");
  settings.initial_velocity_sigma = params.real("initial_velocity_sigma");
  settings.gate_probability = params.real("gate_probability");
  settings.gate_threshold = nis_gate_threshold(settings.gate_probability);
  settings.max_consecutive_outliers = static_cast<int>(params.integer("max_consecutive_outliers"));
  settings.forecast_step = params.real("forecast_step");
  settings.l_min = static_cast<int>(params.integer("l_min"));
  settings.l_max = static_cast<int>(params.integer("l_max"));
  if (settings.l_max < settings.l_min)
    throw ConfigurationError(plugin + ": l_max (" + std::to_string(settings.l_max) +
                             ") is smaller than l_min (" + std::to_string(settings.l_min) +
                             "); the forecast horizon needs l_min <= l_max");
  settings.t_plan = params.real("t_plan");
  settings.d_step = params.real("d_step");
  settings.margin = params.real("margin");
  return settings;
}

double nis_gate_threshold(double probability) {
  if (probability >= 1.0) return std::numeric_limits<double>::infinity();
  return boost::math::quantile(boost::math::chi_squared_distribution<double>(3.0), probability);
}

std::optional<Mat3> measurement_noise(const FilterSettings& settings, const Measurement& m) {
  Mat3 noise;
  if (settings.noise_source == NoiseSource::sensing && !m.covariance.isZero(0.0))
    noise = 0.5 * (m.covariance + m.covariance.transpose());
  else if (settings.configured_noise)
    noise = *settings.configured_noise;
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
