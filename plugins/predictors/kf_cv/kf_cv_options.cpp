#include "kf_cv_options.hpp"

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
  p.add("adaptation_window", member(&KfCvOptions::adaptation, &ProcessNoiseAdaptation::window),
        "adaptive: 0 = the evidence is each update's innovation; > 0 = the residual of the "
        "open-loop prediction made this long before, which shows a sustained acceleration that "
        "the innovations of a fast sensor hide")
      .at_least(0.0)
      .at_most(10.0)
      .in("s");
  p.add("initialisation", &KfCvOptions::initialisation,
        {{"two_point", Initialisation::two_point}, {"single_point", Initialisation::single_point}},
        "two_point: velocity from the first two fixes with their exact covariance; single_point: "
        "velocity 0, P0 = blkdiag(R, sigma_v0^2 I)");
  predictors::add_filter_settings(p);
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

KfCvOptions kf_cv_options(const Params& params) {
  KfCvOptions options = kf_cv_parameters().read(params);
  predictors::complete_filter_settings(options, "kf_cv");
  options.velocity_reversion = options.forecast_velocity == ForecastVelocity::mean_reverting
                                   ? VelocityReversion(options.velocity_time_constant)
                                   : VelocityReversion();
  return options;
}

}  // namespace foresight::kf_cv
