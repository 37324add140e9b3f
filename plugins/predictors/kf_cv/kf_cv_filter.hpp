// KfCvFilter: the Probabilistic Obstacle Filter of the paper (section IV-B, Algorithm 1) for one
// obstacle: a constant-velocity Kalman filter with a chi-square innovation gate and the adaptive
// forecast horizon of eq. 19.
//
// update(z): a screened measurement (measurement_screen.hpp) with a usable R (filter_settings.hpp)
// is predicted to (eqs. 10-11) and gated on its NIS; an accepted one updates the state (eqs.
// 12-16, Joseph form, cv_update.hpp). A rejected one changes nothing. After
// max_consecutive_outliers rejected outliers in a row, the next outlier restarts the filter from
// itself (reinitialised), so that a real manoeuvre, which the CV model reads as a string of
// outliers, is not locked out.
//
// Initialisation ("compute q_dot from q_m(t)"): the first measurement z1 gives x = [z1; 0] and
// P = blkdiag(R1, sigma_v0^2 I). With two_point, the second one z2, dt later, replaces the state by
// [z2; (z2 - z1)/dt] with its exact covariance under the filter's own model,
//   [[R2, R2/dt], [R2/dt, (R1 + R2)/dt^2 + q dt/3 I]]
// (the q term is the white-noise acceleration between the two fixes; it is the limit of the
// Kalman update as sigma_v0 grows). A second measurement at the first one's time is fused into the
// position and the filter keeps waiting for one that is later.
//
// Process noise: q per axis from ProcessNoiseAdapter (process_noise_adapter.hpp), the configured q
// on every axis unless process_noise is adaptive. With an adaptation_window w, the filter keeps a
// few past beliefs (at most one per w/8, none older than needed: about ten) and gives the adapter
// the residual of each measurement against the newest of them that is at least w old, predicted
// open loop with the q in use now. After a gap in the measurements the window is the gap.
//
// forecast(now): the open-loop prediction of eqs. 17-18 from the last update to now + k step,
// k = 0..L, L = clamp(max(L_min, ceil(|v| T_plan / d_step)), L_min, L_max) (eq. 19); the
// covariances in closed form (PositionCovarianceAhead), 3x3 work per grid point. With
// forecast_velocity: mean_reverting the forecast lets the estimated velocity decay with time
// constant tau_c (velocity_reversion.hpp); the filter itself stays constant-velocity.
#pragma once

#include <cstddef>
#include <deque>

#include "cv_gaussian.hpp"
#include "cv_update.hpp"
#include "foresight/nis_gate.hpp"
#include "foresight/predictor.hpp"
#include "foresight/update_counts.hpp"
#include "kf_cv_options.hpp"
#include "process_noise_adapter.hpp"

namespace foresight::kf_cv {

class KfCvFilter final : public TrackFilter {
 public:
  /// `first` has passed measurement_defect() and has a usable R (predictors::measurement_noise());
  /// throws
  /// std::invalid_argument otherwise.
  KfCvFilter(const KfCvOptions& options, const Measurement& first);

  UpdateOutcome update(const Measurement& measurement) override;
  void forecast(double now, Forecast& out) const override;
  TrackEstimate estimate() const override;

  const UpdateCounts& counts() const { return counts_; }
  /// How often the covariance guard had to repair P (covariance_guard.hpp); 0 in a healthy run.
  std::size_t covariance_repairs() const { return covariance_repairs_; }
  /// False while two_point initialisation waits for its second measurement.
  bool velocity_initialised() const { return !awaiting_second_fix_; }

 private:
  void start_from(const Measurement& m, const Mat3& noise);
  void take_second_fix(const Measurement& m, const Mat3& noise);

  /// A past belief, for the adaptation window's open-loop residuals.
  struct Snapshot {
    double time = 0.0;
    predictors::CvGaussian belief;
  };
  /// Whether q adapts on the residual over an adaptation window.
  bool windowed() const;
  /// Gives the adapter the evidence of accepted measurement m: its residual over the adaptation
  /// window when the track is that old, else its innovation against `prior`.
  void observe_residual(const Measurement& m, const Mat3& noise,
                        const predictors::CvGaussian& prior, const Innovation& innovation,
                        double dt);
  /// Keeps the belief at the last update as a snapshot (at most one per window / 8).
  void remember();
  /// The newest snapshot at least a window before `now` (none without a window, or on a track
  /// younger than it), after dropping the older ones, which no later measurement needs.
  const Snapshot* window_start(double now);

  KfCvOptions options_;
  std::deque<Snapshot> history_;  ///< oldest first; front: the newest one at least w old
  ObstacleId obstacle_;
  predictors::CvGaussian belief_;
  ProcessNoiseAdapter process_noise_;
  double time_ = 0.0;
  Vec3 half_extent_ = Vec3::Zero();
  bool awaiting_second_fix_ = false;
  NisGate gate_;
  std::size_t covariance_repairs_ = 0;
  UpdateCounts counts_;
};

}  // namespace foresight::kf_cv
