// KfCvOptions: the POF's settings, declared once as its parameters (kf_cv_parameters()), and what
// kf_cv_options() derives from them.
//
// Every parameter is declared once in kf_cv_parameters(), bound to its member here, with its range,
// unit and doc; the members' initialisers are the defaults. The host validates the pipeline YAML
// against that schema; kf_cv_options() reads the values, checks what the schema cannot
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

#include "foresight/param_binding.hpp"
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

enum class ForecastVelocity {
  constant,        ///< the estimated velocity is extrapolated (eqs. 17-18, the paper's POF)
  mean_reverting,  ///< it decays with velocity_time_constant (velocity_reversion.hpp)
};

/// The parameters (each member's comment names its key where the two differ), then what
/// kf_cv_options() derives from them.
struct KfCvOptions {
  double accel_noise_density = 5.0;  ///< q, white-noise acceleration PSD (m^2/s^3)
  /// process_noise (enabled), adaptation_time, adaptation_gain, max_process_noise_scale; off: q
  /// fixed, as in the paper
  ProcessNoiseAdaptation adaptation;
  /// m^2 per axis; none: only the sensing source knows R
  std::optional<Vec3> measurement_variance = Vec3(0.0197, 0.0215, 0.0034);
  NoiseSource noise_source = NoiseSource::sensing;  ///< measurement_noise
  Initialisation initialisation = Initialisation::two_point;
  double initial_velocity_sigma = 10.0;  ///< m/s
  double gate_probability = 0.9999;
  int max_consecutive_outliers = 5;
  double forecast_step = 0.1;  ///< s
  int l_min = 10;              ///< eq. 19
  int l_max = 200;
  double t_plan = 2.0;  ///< s, eq. 19
  double d_step = 0.5;  ///< m, eq. 19
  double margin = 0.0;  ///< m
  ForecastVelocity forecast_velocity = ForecastVelocity::constant;
  double velocity_time_constant = 0.5;  ///< s, with mean_reverting

  // Derived by kf_cv_options() (a KfCvOptions made otherwise has no gate and constant velocity):
  double gate_threshold = std::numeric_limits<double>::infinity();  ///< chi2_3 quantile; inf: off
  VelocityReversion velocity_reversion;  ///< of forecast_velocity and velocity_time_constant
};

ParamBinding<KfCvOptions> kf_cv_parameters();

/// `params` has been resolved against kf_cv_parameters(). Throws ConfigurationError.
KfCvOptions kf_cv_options(const Params& params);

/// Checks the combinations of `options` that the schema cannot and fills in its derived members;
/// throws ConfigurationError naming the parameters. kf_cv_options() ends with it, and a plugin
/// that takes over kf_cv's parameters (imm) calls it on them.
void complete_options(KfCvOptions& options);

/// The NIS threshold that a consistent filter's innovations stay below with `probability`: the
/// chi-square (3 dof) quantile; infinity for probability 1 (gating off).
double nis_gate_threshold(double probability);

}  // namespace foresight::kf_cv
