// KfCvOptions: the POF's settings, declared once as its parameters (kf_cv_parameters()), and what
// kf_cv_options() derives from them.
//
// Every parameter is declared once in kf_cv_parameters(), bound to its member here, with its range,
// unit and doc; the members' initialisers are the defaults. The host validates the pipeline YAML
// against that schema; kf_cv_options() reads the values, checks what the schema cannot
// (combinations) and throws ConfigurationError naming the parameters involved.
//
// The settings the POF shares with the IMM (the measurement noise R, sigma_v0, the NIS gate and
// its restart, the forecast grid, eq. 19's horizon, the margin) are predictors::FilterSettings
// (plugins/predictors/common/filter_settings.hpp), declared and checked there; the rest is kf_cv's.
#pragma once

#include "filter_settings.hpp"
#include "foresight/param_binding.hpp"
#include "foresight/types.hpp"
#include "process_noise_adapter.hpp"
#include "velocity_reversion.hpp"

namespace foresight::kf_cv {

enum class Initialisation {
  two_point,     ///< velocity from the first two measurements, with their exact covariance
  single_point,  ///< velocity 0 with standard deviation initial_velocity_sigma, then plain updates
};

enum class ForecastVelocity {
  constant,        ///< the estimated velocity is extrapolated (eqs. 17-18, the paper's POF)
  mean_reverting,  ///< it decays with velocity_time_constant (velocity_reversion.hpp)
};

/// The shared settings and kf_cv's own parameters (each member's comment names its key where the
/// two differ), then what kf_cv_options() derives from them.
struct KfCvOptions : predictors::FilterSettings {
  double accel_noise_density = 5.0;  ///< q, white-noise acceleration PSD (m^2/s^3)
  /// process_noise (enabled), adaptation_time, adaptation_gain, max_process_noise_scale,
  /// adaptation_window; off: q fixed, as in the paper
  ProcessNoiseAdaptation adaptation;
  Initialisation initialisation = Initialisation::two_point;
  ForecastVelocity forecast_velocity = ForecastVelocity::constant;
  double velocity_time_constant = 0.5;  ///< s, with mean_reverting

  // Derived by kf_cv_options() (a KfCvOptions made otherwise forecasts at constant velocity):
  VelocityReversion velocity_reversion;  ///< of forecast_velocity and velocity_time_constant
};

ParamBinding<KfCvOptions> kf_cv_parameters();

/// `params` has been resolved against kf_cv_parameters(). Throws ConfigurationError.
KfCvOptions kf_cv_options(const Params& params);

}  // namespace foresight::kf_cv
