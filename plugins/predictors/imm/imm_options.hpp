// ImmOptions: the IMM predictor's settings, declared once as its parameters (imm_parameters()),
// and what imm_options() derives from them.
//
// What the IMM shares with kf_cv (measurement noise R, the NIS gate and its outlier restart, the
// forecast grid and eq. 19's adaptive horizon, the inflation margin, sigma_v0) is
// predictors::FilterSettings, declared by add_filter_settings() and checked by
// complete_filter_settings() in plugins/predictors/common/filter_settings.hpp for both, so the two
// predictors read those keys identically; `accel_noise_density` is the CV mode's q (kf_cv's key),
// declared here with a smaller default than kf_cv's because the other modes take the manoeuvres.
// The IMM always starts single-point: x0 = [z1; 0; 0; 0] with P0 = blkdiag(R1, sigma_v0^2 I,
// sigma_a0^2 I, sigma_omega0^2).
//
// Its own keys: the models (a comma-separated subset of cv, ca, ct in any order), the Markov
// transition matrix (row-major, rows sum to 1; empty: mode_persistence on the diagonal and the
// rest shared equally), the initial mode probabilities (empty: equal), and each model's process
// noise (motion_models.hpp).
#pragma once

#include <vector>

#include "filter_settings.hpp"
#include "foresight/param_binding.hpp"
#include "mode_probabilities.hpp"
#include "motion_models.hpp"

namespace foresight::imm {

/// The parameters (each member's comment names its key where the two differ), then what
/// imm_options() derives from them.
struct ImmOptions {
  predictors::FilterSettings shared;  ///< R, sigma_v0, gate and restart, grid, horizon, margin
  std::vector<MotionModel> models = {MotionModel::cv, MotionModel::ca, MotionModel::ct};
  std::vector<double> transition_matrix;  ///< row-major; empty: from mode_persistence
  double mode_persistence = 0.98;
  std::vector<double> initial_mode_probabilities;  ///< empty: equal
  /// accel_noise_density (cv), ca_jerk_density, ct_accel_noise_density, ct_turn_rate_density
  ProcessNoiseDensities process_noise;
  double initial_acceleration_sigma = 5.0;  ///< m/s^2
  double initial_turn_rate_sigma = 1.0;     ///< rad/s

  // Derived by imm_options():
  ModeMatrix transition;             ///< models.size() square, row-stochastic
  ModeVector initial_probabilities;  ///< models.size(), sums to 1
};

ParamBinding<ImmOptions> imm_parameters();

/// `params` has been resolved against imm_parameters(). Throws ConfigurationError naming the key.
ImmOptions imm_options(const Params& params);

/// "cv, ca, ct" -> the models, or throws ConfigurationError naming `models`.
std::vector<MotionModel> parse_models(const std::string& text);

/// The models as parse_models() reads them: "cv, ca, ct".
std::string format_models(const std::vector<MotionModel>& models);

}  // namespace foresight::imm
