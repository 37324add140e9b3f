#include "kf_cv_options.hpp"

#include <utility>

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
  schema.add(ParamSpec::text("initialisation", "two_point",
                             "two_point: velocity from the first two fixes with their exact "
                             "covariance; single_point: velocity 0, P0 = blkdiag(R, sigma_v0^2 I)")
                 .one_of({"two_point", "single_point"}));
  for (ParamSpec spec : predictors::filter_settings_parameters()) schema.add(std::move(spec));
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

KfCvOptions kf_cv_options(const Params& params) {
  KfCvOptions options;
  static_cast<predictors::FilterSettings&>(options) = predictors::filter_settings(params, "kf_cv");
  options.accel_noise_density = params.real("accel_noise_density");
  options.adaptation.enabled = params.text("process_noise") == "adaptive";
  options.adaptation.time_constant = params.real("adaptation_time");
  options.adaptation.gain = params.real("adaptation_gain");
  options.adaptation.max_scale = params.real("max_process_noise_scale");
  options.initialisation = params.text("initialisation") == "single_point"
                               ? Initialisation::single_point
                               : Initialisation::two_point;
  if (params.text("forecast_velocity") == "mean_reverting")
    options.forecast_velocity = VelocityReversion(params.real("velocity_time_constant"));
  return options;
}

}  // namespace foresight::kf_cv
