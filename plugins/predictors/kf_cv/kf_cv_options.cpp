#include "kf_cv/kf_cv_options.hpp"

#include <boost/math/distributions/chi_squared.hpp>
#include <limits>
#include <string>

#include "common/forecast_params.hpp"
#include "foresight/errors.hpp"

namespace foresight::kf_cv {

ParamBinding<KfCvOptions> kf_cv_parameters() {
  ParamBinding<KfCvOptions> p;
  p.add("accel_noise_density", &KfCvOptions::accel_noise_density,
        "q: power spectral density of the white-noise acceleration of the constant-velocity "
        "model, Q(dt) = q [dt^3/3, dt^2/2; dt^2/2, dt]; 5 suits the paper's motions at 1-10 m/s "
        "(see kf_cv_motion_test's table)")
      .greater_than(0.0)
      .at_most(1e6)
      .in("m^2/s^3");
  p.add("process_noise", member(&KfCvOptions::adaptation, &ProcessNoiseAdaptation::enabled),
        {{"fixed", false}, {"adaptive", true}},
        "fixed: q on every axis (the paper's POF); adaptive: q per axis, raised while that axis's "
        "innovations exceed what the filter predicts (process_noise_adapter.hpp), never below "
        "accel_noise_density");
  p.add("adaptation_time", member(&KfCvOptions::adaptation, &ProcessNoiseAdaptation::time_constant),
        "adaptive: time constant of the mean normalised innovation per axis")
      .greater_than(0.0)
      .at_most(100.0)
      .in("s");
  p.add("adaptation_gain", member(&KfCvOptions::adaptation, &ProcessNoiseAdaptation::gain),
        "adaptive: how fast log q follows (mean NIS - 1), per time constant")
      .greater_than(0.0)
      .at_most(1000.0);
  p.add("max_process_noise_scale",
        member(&KfCvOptions::adaptation, &ProcessNoiseAdaptation::max_scale),
        "adaptive: the largest q per axis, as a multiple of accel_noise_density")
      .at_least(1.0)
      .at_most(1e9);
  p.add("measurement_variance", &KfCvOptions::measurement_variance,
        "per-axis variance of R used when a measurement carries no covariance (default: the "
        "paper's Crazyflie figures); [] = the sensing source must supply R")
      .greater_than(0.0)
      .at_most(1e6)
      .in("m^2");
  p.add("measurement_noise", &KfCvOptions::noise_source,
        {{"sensing", NoiseSource::sensing}, {"configured", NoiseSource::configured}},
        "where R comes from: sensing = the measurement's covariance when nonzero, else "
        "measurement_variance; configured = measurement_variance");
  p.add("initialisation", &KfCvOptions::initialisation,
        {{"two_point", Initialisation::two_point}, {"single_point", Initialisation::single_point}},
        "two_point: velocity from the first two fixes with their exact covariance; single_point: "
        "velocity 0, P0 = blkdiag(R, sigma_v0^2 I)");
  p.add("initial_velocity_sigma", &KfCvOptions::initial_velocity_sigma,
        "sigma_v0: standard deviation of the unknown initial velocity per axis; it also gates the "
        "second measurement, so cover the fastest obstacle")
      .greater_than(0.0)
      .at_most(1e4)
      .in("m/s");
  p.add("gate_probability", &KfCvOptions::gate_probability,
        "probability that a consistent measurement passes the NIS gate (chi-square, 3 dof); 1 "
        "disables gating")
      .greater_than(0.0)
      .at_most(1.0);
  p.add("max_consecutive_outliers", &KfCvOptions::max_consecutive_outliers,
        "outliers rejected in a row before the next one restarts the filter from it (so that a "
        "real manoeuvre is not locked out)")
      .at_least(0)
      .at_most(1000000);
  predictors::add_forecast_step(p, &KfCvOptions::forecast_step);
  p.add("l_min", &KfCvOptions::l_min, "L_min of eq. 19: fewest forecast steps")
      .at_least(1)
      .at_most(static_cast<double>(predictors::kMaxForecastSteps));
  p.add("l_max", &KfCvOptions::l_max, "most forecast steps (caps eq. 19 for fast obstacles)")
      .at_least(1)
      .at_most(static_cast<double>(predictors::kMaxForecastSteps));
  p.add("t_plan", &KfCvOptions::t_plan, "T_plan of eq. 19: the agent's planning timeframe")
      .greater_than(0.0)
      .at_most(600.0)
      .in("s");
  p.add("d_step", &KfCvOptions::d_step, "d_step of eq. 19: spatial step of collision checks")
      .greater_than(0.0)
      .at_most(1000.0)
      .in("m");
  predictors::add_margin(p, &KfCvOptions::margin);
  p.add("forecast_velocity", &KfCvOptions::forecast_velocity,
        {{"constant", ForecastVelocity::constant},
         {"mean_reverting", ForecastVelocity::mean_reverting}},
        "constant: the forecast extrapolates the estimated velocity (eqs. 17-18, the paper's "
        "POF); mean_reverting: the velocity decays with time constant velocity_time_constant (an "
        "Ornstein-Uhlenbeck velocity, velocity_reversion.hpp), so the forecast displacement is "
        "bounded while its spread keeps growing");
  p.add("velocity_time_constant", &KfCvOptions::velocity_time_constant,
        "mean_reverting: tau_c, how long the estimated velocity is expected to persist")
      .greater_than(0.0)
      .at_most(1e4)
      .in("s");
  return p;
}

double nis_gate_threshold(double probability) {
  if (probability >= 1.0) return std::numeric_limits<double>::infinity();
  return boost::math::quantile(boost::math::chi_squared_distribution<double>(3.0), probability);
}

KfCvOptions kf_cv_options(const Params& params) {
  KfCvOptions options = kf_cv_parameters().read(params);
  complete_options(options);
  return options;
}

void complete_options(KfCvOptions& options) {
  if (options.noise_source == NoiseSource::configured && !options.measurement_variance)
    throw ConfigurationError(
        "kf_cv: measurement_noise is 'configured' but measurement_variance is empty; give three "
        "per-axis variances (m^2) or use measurement_noise: sensing");
  if (options.l_max < options.l_min)
    throw ConfigurationError("kf_cv: l_max (" + std::to_string(options.l_max) +
                             ") is smaller than l_min (" + std::to_string(options.l_min) +
                             "); the forecast horizon needs l_min <= l_max");
  options.gate_threshold = nis_gate_threshold(options.gate_probability);
  options.velocity_reversion = options.forecast_velocity == ForecastVelocity::mean_reverting
                                   ? VelocityReversion(options.velocity_time_constant)
                                   : VelocityReversion();
}

}  // namespace foresight::kf_cv
