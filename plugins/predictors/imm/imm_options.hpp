// ImmOptions: the IMM predictor's settings, its parameter schema, and their translation from
// Params.
//
// What the IMM shares with kf_cv (measurement noise R, the NIS gate and its outlier restart, the
// forecast grid and eq. 19's adaptive horizon, the inflation margin, sigma_v0) is
// predictors::FilterSettings, declared and read by plugins/predictors/common/filter_settings.hpp
// for both, so the two predictors read those keys identically; `accel_noise_density` is the CV
// mode's q (kf_cv's key), with a smaller default than kf_cv's because the other modes take the
// manoeuvres. The IMM always starts single-point: x0 = [z1; 0; 0;
// 0] with P0 = blkdiag(R1, sigma_v0^2 I, sigma_a0^2 I, sigma_omega0^2).
//
// Its own keys: the models (a comma-separated subset of cv, ca, ct in any order), the Markov
// transition matrix (row-major, rows sum to 1; empty: mode_persistence on the diagonal and the
// rest shared equally), the initial mode probabilities (empty: equal), and each model's process
// noise (motion_models.hpp).
#pragma once

#include <vector>

#include "filter_settings.hpp"
#include "foresight/params.hpp"
#include "mode_probabilities.hpp"
#include "motion_models.hpp"

namespace foresight::imm {

struct ImmOptions {
  predictors::FilterSettings
      shared;  ///< R, sigma_v0, gate and restart, forecast grid, horizon, margin
  std::vector<MotionModel> models = {MotionModel::cv, MotionModel::ca, MotionModel::ct};
  ModeMatrix transition;             ///< models.size() square, row-stochastic
  ModeVector initial_probabilities;  ///< models.size(), sums to 1
  ProcessNoiseDensities process_noise;
  double initial_acceleration_sigma = 5.0;  ///< m/s^2
  double initial_turn_rate_sigma = 1.0;     ///< rad/s
};

ParamSchema imm_parameters();

/// `params` has been resolved against imm_parameters(). Throws ConfigurationError naming the key.
ImmOptions imm_options(const Params& params);

/// "cv, ca, ct" -> the models, or throws ConfigurationError naming `models`.
std::vector<MotionModel> parse_models(const std::string& text);

}  // namespace foresight::imm
