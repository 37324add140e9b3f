#include "kf_cv/kf_cv_options.hpp"

#include <boost/math/distributions/chi_squared.hpp>
#include <limits>
#include <string>

#include "common/forecast_grid.hpp"
#include "foresight/errors.hpp"

namespace foresight::kf_cv {

ParamSchema kf_cv_parameters() {
  ParamSchema schema;
  schema.add(
      ParamSpec::real("accel_noise_density", 5.0,
                      "q: power spectral density of the white-noise acceleration of the "
                      "constant-velocity model, Q(dt) = q [dt^3/3, dt^2/2; dt^2/2, dt]; "
                      "5 suits the paper's motions at 1-10 m/s (see kf_cv_motion_test's table)")
          .greater_than(0.0)
          .at_most(1e6)
          .in("m^2/s^3"));
  schema.add(
      ParamSpec::text(
          "process_noise", "fixed",
          "fixed: q on every axis (the paper's POF); adaptive: q per axis, raised while that "
          "axis's innovations exceed what the filter predicts (process_noise_adapter.hpp), "
          "never below accel_noise_density")
          .one_of({"fixed", "adaptive"}));
  schema.add(ParamSpec::real("adaptation_time", 0.05,
                             "adaptive: time constant of the mean normalised innovation per axis")
                 .greater_than(0.0)
                 .at_most(100.0)
                 .in("s"));
  schema.add(ParamSpec::real("adaptation_gain", 5.0,
                             "adaptive: how fast log q follows (mean NIS - 1), per time constant")
                 .greater_than(0.0)
                 .at_most(1000.0));
  schema.add(
      ParamSpec::real("max_process_noise_scale", 1000.0,
                      "adaptive: the largest q per axis, as a multiple of accel_noise_density")
          .at_least(1.0)
          .at_most(1e9));
  schema.add(ParamSpec::real_list("measurement_variance", {0.0197, 0.0215, 0.0034},
                                  "per-axis variance of R used when a measurement carries no "
                                  "covariance (default: the paper's Crazyflie figures); [] = the "
                                  "sensing source must supply R")
                 .sizes({0, 3})
                 .greater_than(0.0)
                 .at_most(1e6)
                 .in("m^2"));
  schema.add(
      ParamSpec::text("measurement_noise", "sensing",
                      "where R comes from: sensing = the measurement's covariance when "
                      "nonzero, else measurement_variance; configured = measurement_variance")
          .one_of({"sensing", "configured"}));
  schema.add(ParamSpec::text("initialisation", "two_point",
                             "two_point: velocity from the first two fixes with their exact "
                             "covariance; single_point: velocity 0, P0 = blkdiag(R, sigma_v0^2 I)")
                 .one_of({"two_point", "single_point"}));
  schema.add(
      ParamSpec::real("initial_velocity_sigma", 10.0,
                      "sigma_v0: standard deviation of the unknown initial velocity per axis; "
                      "it also gates the second measurement, so cover the fastest obstacle")
          .greater_than(0.0)
          .at_most(1e4)
          .in("m/s"));
  schema.add(ParamSpec::real("gate_probability", 0.9999,
                             "probability that a consistent measurement passes the NIS gate "
                             "(chi-square, 3 dof); 1 disables gating")
                 .greater_than(0.0)
                 .at_most(1.0));
  schema.add(ParamSpec::integer("max_consecutive_outliers", 5,
                                "outliers rejected in a row before the next one restarts the "
                                "filter from it (so that a real manoeuvre is not locked out)")
                 .at_least(0)
                 .at_most(1000000));
  schema.add(predictors::forecast_step_param());
  schema.add(ParamSpec::integer("l_min", 10, "L_min of eq. 19: fewest forecast steps")
                 .at_least(1)
                 .at_most(100000));
  schema.add(
      ParamSpec::integer("l_max", 200, "most forecast steps (caps eq. 19 for fast obstacles)")
          .at_least(1)
          .at_most(100000));
  schema.add(ParamSpec::real("t_plan", 2.0, "T_plan of eq. 19: the agent's planning timeframe")
                 .greater_than(0.0)
                 .at_most(600.0)
                 .in("s"));
  schema.add(ParamSpec::real("d_step", 0.5, "d_step of eq. 19: spatial step of collision checks")
                 .greater_than(0.0)
                 .at_most(1000.0)
                 .in("m"));
  schema.add(predictors::margin_param());
  schema.add(ParamSpec::text("forecast_velocity", "constant",
                             "constant: the forecast extrapolates the estimated velocity (eqs. "
                             "17-18, the paper's POF); mean_reverting: the velocity decays with "
                             "time constant velocity_time_constant (an Ornstein-Uhlenbeck "
                             "velocity, velocity_reversion.hpp), so the forecast displacement is "
                             "bounded while its spread keeps growing")
                 .one_of({"constant", "mean_reverting"}));
  schema.add(ParamSpec::real("velocity_time_constant", 0.5,
                             "mean_reverting: tau_c, how long the estimated velocity is expected "
                             "to persist")
                 .greater_than(0.0)
                 .at_most(1e4)
                 .in("s"));
  return schema;
}

double nis_gate_threshold(double probability) {
  if (probability >= 1.0) return std::numeric_limits<double>::infinity();
  return boost::math::quantile(boost::math::chi_squared_distribution<double>(3.0), probability);
}

KfCvOptions kf_cv_options(const Params& params) {
  KfCvOptions options;
  options.accel_noise_density = params.real("accel_noise_density");
  options.adaptation.enabled = params.text("process_noise") == "adaptive";
  options.adaptation.time_constant = params.real("adaptation_time");
  options.adaptation.gain = params.real("adaptation_gain");
  options.adaptation.max_scale = params.real("max_process_noise_scale");
  const std::vector<double>& variance = params.real_list("measurement_variance");
  if (!variance.empty())
    options.configured_noise = Vec3(variance[0], variance[1], variance[2]).asDiagonal();
  options.noise_source = params.text("measurement_noise") == "configured" ? NoiseSource::configured
                                                                          : NoiseSource::sensing;
  if (options.noise_source == NoiseSource::configured && !options.configured_noise)
    throw ConfigurationError(
        "kf_cv: measurement_noise is 'configured' but measurement_variance is empty; give three "
        "per-axis variances (m^2) or use measurement_noise: sensing");
  options.initialisation = params.text("initialisation") == "single_point"
                               ? Initialisation::single_point
                               : Initialisation::two_point;
  options.initial_velocity_sigma = params.real("initial_velocity_sigma");
  options.gate_probability = params.real("gate_probability");
  options.gate_threshold = nis_gate_threshold(options.gate_probability);
  options.max_consecutive_outliers = static_cast<int>(params.integer("max_consecutive_outliers"));
  options.forecast_step = params.real("forecast_step");
  options.l_min = static_cast<int>(params.integer("l_min"));
  options.l_max = static_cast<int>(params.integer("l_max"));
  if (options.l_max < options.l_min)
    throw ConfigurationError("kf_cv: l_max (" + std::to_string(options.l_max) +
                             ") is smaller than l_min (" + std::to_string(options.l_min) +
                             "); the forecast horizon needs l_min <= l_max");
  options.t_plan = params.real("t_plan");
  options.d_step = params.real("d_step");
  options.margin = params.real("margin");
  if (params.text("forecast_velocity") == "mean_reverting")
    options.forecast_velocity = VelocityReversion(params.real("velocity_time_constant"));
  return options;
}

}  // namespace foresight::kf_cv
