// KfCvOptions: the POF's settings, its parameter schema, and their translation from Params.
//
// Every parameter is declared once in kf_cv_parameters() with its range, unit and doc; the host
// validates the pipeline YAML against it. kf_cv_options() then checks what the schema cannot
// (combinations) and throws ConfigurationError naming the parameters involved.
//
// The settings the POF shares with the IMM (the measurement noise R, sigma_v0, the NIS gate and
// its restart, the forecast grid, eq. 19's horizon, the margin) are predictors::FilterSettings
// (plugins/predictors/common/filter_settings.hpp), declared and read there; the rest is kf_cv's.
#pragma once

#include "filter_settings.hpp"
#include "foresight/params.hpp"
#include "foresight/types.hpp"
#include "process_noise_adapter.hpp"
#include "velocity_reversion.hpp"

namespace foresight::kf_cv {

enum class Initialisation {
  two_point,     ///< velocity from the first two measurements, with their exact covariance
  single_point,  ///< velocity 0 with standard deviation initial_velocity_sigma, then plain updates
};

/// Built by kf_cv_options(): the shared settings and kf_cv's own. The initialisers are the
/// schema's defaults, except that a default-constructed KfCvOptions has no gate (FilterSettings).
struct KfCvOptions : predictors::FilterSettings {
  double accel_noise_density = 5.0;   ///< q, white-noise acceleration PSD (m^2/s^3)
  ProcessNoiseAdaptation adaptation;  ///< off: q fixed, as in the paper
  Initialisation initialisation = Initialisation::two_point;
  VelocityReversion forecast_velocity;  ///< constant (the paper's POF) unless mean_reverting
};

ParamSchema kf_cv_parameters();

/// `params` has been resolved against kf_cv_parameters(). Throws ConfigurationError.
KfCvOptions kf_cv_options(const Params& params);

}  // namespace foresight::kf_cv
