// FilterSettings: what the built-in Gaussian track filters share (kf_cv's POF, and the IMM on top
// of its own motion models), the parameters that set it, and the rules that use it: where the
// measurement noise R comes from, sigma_v0, the NIS gate and its restart, the forecast grid, the
// adaptive horizon of eq. 19 and the inflation margin. Both plugins declare these keys with
// add_filter_settings() (each bound to its member here, whose initialiser is its default) and
// complete them with complete_filter_settings(), so a key means the same in each and is checked by
// the same rules.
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

#include "forecast_grid.hpp"
#include "foresight/measurement.hpp"
#include "foresight/param_binding.hpp"
#include "foresight/types.hpp"

namespace foresight::predictors {

enum class NoiseSource {
  sensing,     ///< the measurement's covariance when nonzero, else the configured variances
  configured,  ///< always the configured variances
};

/// The parameters (each member's comment names its key where the two differ), then what
/// complete_filter_settings() derives from them.
struct FilterSettings {
  /// m^2 per axis; none: only the sensing source knows R
  std::optional<Vec3> measurement_variance = Vec3(0.0197, 0.0215, 0.0034);
  NoiseSource noise_source = NoiseSource::sensing;  ///< measurement_noise
  double initial_velocity_sigma = 10.0;             ///< m/s
  double gate_probability = 0.9999;
  int max_consecutive_outliers = 5;
  double forecast_step = 0.1;  ///< s
  int l_min = 10;              ///< eq. 19
  int l_max = 200;
  double t_plan = 2.0;  ///< s, eq. 19
  double d_step = 0.5;  ///< m, eq. 19
  double margin = 0.0;  ///< m

  // Derived by complete_filter_settings() (a FilterSettings made otherwise has no gate):
  double gate_threshold = std::numeric_limits<double>::infinity();  ///< chi2_3 quantile; inf: off
};

/// Declares measurement_variance, measurement_noise, initial_velocity_sigma, gate_probability,
/// max_consecutive_outliers, forecast_step, l_min, l_max, t_plan, d_step and margin in `p`, bound
/// to the FilterSettings that `prefix` leads to: member pointers from Options (ImmOptions::shared),
/// or none when Options derives from FilterSettings (KfCvOptions).
template <typename Options, typename... Prefix>
void add_filter_settings(ParamBinding<Options>& p, Prefix... prefix) {
  using S = FilterSettings;
  p.add("measurement_variance", member(prefix..., &S::measurement_variance),
        "per-axis variance of R used when a measurement carries no covariance (default: the "
        "paper's Crazyflie figures); [] = the sensing source must supply R")
      .greater_than(0.0)
      .at_most(1e6)
      .in("m^2");
  p.add("measurement_noise", member(prefix..., &S::noise_source),
        {{"sensing", NoiseSource::sensing}, {"configured", NoiseSource::configured}},
        "where R comes from: sensing = the measurement's covariance when nonzero, else "
        "measurement_variance; configured = measurement_variance");
  p.add("initial_velocity_sigma", member(prefix..., &S::initial_velocity_sigma),
        "sigma_v0: standard deviation of the unknown initial velocity per axis; it also gates the "
        "second measurement, so cover the fastest obstacle")
      .greater_than(0.0)
      .at_most(1e4)
      .in("m/s");
  p.add("gate_probability", member(prefix..., &S::gate_probability),
        "probability that a consistent measurement passes the NIS gate (chi-square, 3 dof); 1 "
        "disables gating")
      .greater_than(0.0)
      .at_most(1.0);
  p.add("max_consecutive_outliers", member(prefix..., &S::max_consecutive_outliers),
        "outliers rejected in a row before the next one restarts the filter from it (so that a "
        "real manoeuvre is not locked out)")
      .at_least(0)
      .at_most(1000000);
  add_forecast_step(p, member(prefix..., &S::forecast_step));
  p.add("l_min", member(prefix..., &S::l_min), "L_min of eq. 19: fewest forecast steps")
      .at_least(1)
      .at_most(static_cast<double>(kMaxForecastSteps));
  p.add("l_max", member(prefix..., &S::l_max),
        "most forecast steps (caps eq. 19 for fast obstacles)")
      .at_least(1)
      .at_most(static_cast<double>(kMaxForecastSteps));
  p.add("t_plan", member(prefix..., &S::t_plan), "T_plan of eq. 19: the agent's planning timeframe")
      .greater_than(0.0)
      .at_most(600.0)
      .in("s");
  p.add("d_step", member(prefix..., &S::d_step),
        "d_step of eq. 19: spatial step of collision checks")
      .greater_than(0.0)
      .at_most(1000.0)
      .in("m");
  add_margin(p, member(prefix..., &S::margin));
}

/// Checks what the schema cannot (combinations) and derives gate_threshold; throws
/// ConfigurationError naming `plugin` and the keys.
void complete_filter_settings(FilterSettings& settings, const std::string& plugin);

/// The NIS threshold that a consistent filter's innovations stay below with `probability`: the
/// chi-square (3 dof) quantile; infinity for probability 1 (gating off).
double nis_gate_threshold(double probability);

/// The R to use for `m`, or nullopt when there is none or it is not positive definite.
std::optional<Mat3> measurement_noise(const FilterSettings& settings, const Measurement& m);

/// L of eq. 19 for an obstacle moving at `speed`, clamped to [l_min, l_max].
std::size_t adaptive_horizon_steps(double speed, const FilterSettings& settings);

}  // namespace foresight::predictors
