// KfCvOptions: the POF's settings, its parameter schema, and their translation from Params.
//
// Every parameter is declared once in kf_cv_parameters() with its range, unit and doc; the host
// validates the pipeline YAML against it. kf_cv_options() then checks what the schema cannot
// (combinations) and throws ConfigurationError naming the parameters involved.
//
// Measurement noise R: a measurement's own covariance is the sensing source's statement of its
// noise and is used when it is nonzero (measurement_noise: sensing); otherwise, or always with
// measurement_noise: configured, R = diag(measurement_variance). The default variances are the
// paper's Crazyflie motion-capture figures (section IV-D). An empty measurement_variance means
// "only the sensing source knows R": a measurement without a covariance is then rejected as
// invalid (the host cannot know in advance whether its sensing source supplies one).
#pragma once

#include <limits>
#include <optional>

#include "foresight/params.hpp"
#include "foresight/types.hpp"
#include "kf_cv/process_noise_adapter.hpp"
#include "kf_cv/velocity_reversion.hpp"

namespace foresight::kf_cv {

enum class Initialisation {
  two_point,     ///< velocity from the first two measurements, with their exact covariance
  single_point,  ///< velocity 0 with standard deviation initial_velocity_sigma, then plain updates
};

enum class NoiseSource {
  sensing,     ///< the measurement's covariance when nonzero, else the configured variances
  configured,  ///< always the configured variances
};

/// Built by kf_cv_options(). The initialisers are the schema's defaults, except that a
/// default-constructed KfCvOptions has no gate (gate_probability 1).
struct KfCvOptions {
  double accel_noise_density = 5.0;      ///< q, white-noise acceleration PSD (m^2/s^3)
  ProcessNoiseAdaptation adaptation;     ///< off: q fixed, as in the paper
  std::optional<Mat3> configured_noise;  ///< diag(measurement_variance), if given
  NoiseSource noise_source = NoiseSource::sensing;
  Initialisation initialisation = Initialisation::two_point;
  double initial_velocity_sigma = 10.0;  ///< m/s
  double gate_probability = 1.0;
  double gate_threshold = std::numeric_limits<double>::infinity();  ///< chi2_3 quantile; inf: off
  int max_consecutive_outliers = 5;
  double forecast_step = 0.1;  ///< s
  int l_min = 10;              ///< eq. 19
  int l_max = 200;
  double t_plan = 2.0;                  ///< s, eq. 19
  double d_step = 0.5;                  ///< m, eq. 19
  double margin = 0.0;                  ///< m
  VelocityReversion forecast_velocity;  ///< constant (the paper's POF) unless mean_reverting
};

ParamSchema kf_cv_parameters();

/// `params` has been resolved against kf_cv_parameters(). Throws ConfigurationError.
KfCvOptions kf_cv_options(const Params& params);

/// The NIS threshold that a consistent filter's innovations stay below with `probability`: the
/// chi-square (3 dof) quantile; infinity for probability 1 (gating off).
double nis_gate_threshold(double probability);

}  // namespace foresight::kf_cv
