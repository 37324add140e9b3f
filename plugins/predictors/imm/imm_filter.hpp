// ImmFilter: an interacting multiple model filter (Blom and Bar-Shalom 1988) for one obstacle,
// over the constant-velocity, constant-acceleration and coordinated-turn models of
// motion_models.hpp, mixed on their common augmented state.
//
// update(z), for a screened measurement (measurement_screen.hpp) with a usable R
// (predictors::measurement_noise(), filter_settings.hpp, as kf_cv's):
//   1. interaction: each mode starts from the mixture of all modes under the mixing weights of
//      the Markov chain (mode_probabilities.hpp), projected onto the components it owns;
//   2. mode-matched prediction to the measurement's time (EKF for ct) and innovation;
//   3. gate: the NIS of the moment-matched mixture of the modes' predicted measurements (mean and
//      covariance, spread of the modes included) against the chi-square threshold, with the
//      restart after max_consecutive_outliers (both kf_cv's); with one model this is kf_cv's gate;
//   4. an accepted measurement updates every mode (Joseph form) and the mode probabilities (from
//      log-likelihoods); the covariance guard (covariance_guard.hpp) repairs a mode whose owned
//      block is no longer positive definite. A rejected one changes nothing.
//
// Every step works on each mode's owned components only (6 for cv, 9 for ca, 7 for ct), the rest
// being zero; cv's and ca's predictions use their F's blocks, multiples of I.
//
// forecast(now): each mode is predicted open loop from the last update to now + k step (the same
// flows, position rows only: mode_forecast.hpp, closed-form polynomials in the look-ahead for cv
// and ca) and the forecast is their mixture under the current mode probabilities: its mean and
// the covariance sum_j mu_j (P_j + (m_j - m)(m_j - m)'), which covers the spread of the modes. The
// grid, the adaptive horizon (eq. 19, from the mixture's speed) and the margin are kf_cv's
// (filter_settings.hpp). Mode switches within the horizon are not modelled: the mode probabilities
// are held at their last values.
#pragma once

#include <array>
#include <cstddef>

#include "foresight/nis_gate.hpp"
#include "foresight/predictor.hpp"
#include "foresight/update_counts.hpp"
#include "imm_options.hpp"

namespace foresight::imm {

/// One mode's Gaussian on the augmented state; zero outside the components its model owns.
struct ModeBelief {
  StateVector mean = StateVector::Zero();
  StateMatrix covariance = StateMatrix::Zero();
};

class ImmFilter final : public TrackFilter {
 public:
  /// `first` has passed measurement_defect() and has a usable R; throws std::invalid_argument
  /// otherwise.
  ImmFilter(const ImmOptions& options, const Measurement& first);

  UpdateOutcome update(const Measurement& measurement) override;
  void forecast(double now, Forecast& out) const override;
  /// The mixture's position and velocity, with the covariance of the mixture.
  TrackEstimate estimate() const override;

  const ModeVector& mode_probabilities() const { return probabilities_; }
  const ModeBelief& mode(std::size_t j) const { return modes()[j]; }
  const std::vector<MotionModel>& models() const { return options_.models; }
  const UpdateCounts& counts() const { return counts_; }
  /// How often the covariance guard repaired a mode; 0 in a healthy run.
  std::size_t covariance_repairs() const { return covariance_repairs_; }

 private:
  std::size_t mode_count() const { return options_.models.size(); }
  void start_from(const Measurement& m, const Mat3& noise);
  const std::array<ModeBelief, kMaxModes>& modes() const { return beliefs_[current_]; }

  ImmOptions options_;
  ObstacleId obstacle_;
  /// The modes after the last accepted update, and the buffer the next update builds its priors
  /// in (each slot zero outside its model's components, which nothing writes): an accepted update
  /// flips current_, so neither the priors nor the posteriors are copied, and a rejected one
  /// leaves the current modes as they were.
  std::array<std::array<ModeBelief, kMaxModes>, 2> beliefs_;
  std::size_t current_ = 0;
  ModeVector probabilities_;
  double time_ = 0.0;
  Vec3 half_extent_ = Vec3::Zero();
  NisGate gate_;
  std::size_t covariance_repairs_ = 0;
  UpdateCounts counts_;
};

}  // namespace foresight::imm
