// ProcessNoiseAdapter: the POF's process noise q per axis, fixed (the paper's filter) or adapted
// to what the innovations say about the obstacle's manoeuvres.
//
// A constant-velocity model with white-noise acceleration of density q is consistent when each
// axis's normalised squared innovation e_i = y_i^2 / S_ii averages 1. An obstacle that
// accelerates more than q allows on one axis (a sinusoid's vertical oscillation) makes e_i of
// that axis larger, for as long as it does. In adaptive mode the adapter follows an exponentially
// weighted mean m_i of e_i (time constant adaptation_time) and moves log q_i at the rate
// adaptation_gain (m_i - 1) / adaptation_time: q_i grows while that axis's innovations exceed
// what the filter predicts, and shrinks back once they do not, but never below the configured q
// nor above q times max_process_noise_scale. The effect the planner sees is a forecast
// covariance that grows fast along the axes the obstacle manoeuvres on, and stays tight along
// the others.
//
// The evidence e_i is, with window 0, each update's innovation. A fast sensor hides a manoeuvre
// from its innovations: over 0.01 s an obstacle that starts a 12 m/s^2 dash leaves its
// constant-velocity prediction by 0.6 mm, against a measurement noise of centimetres. With a
// window w > 0 the filter (kf_cv_filter.hpp) gives instead the residual of the open-loop
// prediction it made about w earlier, z - x_pred(t | t - w), with S_ii its predicted variance plus
// R_ii: over 0.2 s the same dash is 0.24 m off, the size of the predicted spread, so q rises within
// the first tenths of a second of it, where the innovations need far longer. Until a track is w
// old, its innovations are the evidence.
//
// This is covariance matching on the residuals (Mehra 1970; Myers and Tapley 1976), reduced to
// one scale per axis so that it costs a few flops per update. Each track adapts on its own; a new
// track starts at the configured q.
#pragma once

#include "foresight/types.hpp"

namespace foresight::kf_cv {

struct ProcessNoiseAdaptation {
  bool enabled = false;
  double time_constant = 0.05;  ///< s, of the mean of e_i
  double gain = 5.0;            ///< rate of log q per unit of (m_i - 1) per time constant
  double max_scale = 1000.0;    ///< q_i <= q max_scale
  double window = 0.0;  ///< s; 0: each update's innovation is e_i; > 0: the residual over it
};

class ProcessNoiseAdapter {
 public:
  ProcessNoiseAdapter(double q, const ProcessNoiseAdaptation& adaptation);

  /// Back to the configured q on every axis (a new or restarted track).
  void reset();
  /// The process-noise density of each axis (m^2/s^3).
  const Vec3& density() const { return density_; }
  /// An accepted update, dt after the last: its residual y, the prior's position variances
  /// diag(Ppp) and the measurement variances diag(R), so S_ii = Ppp_ii + R_ii.
  void observe(const Vec3& residual, const Vec3& prior_position_variance,
               const Vec3& measurement_variance, double dt);

 private:
  double base_;
  ProcessNoiseAdaptation adaptation_;
  Vec3 density_;
  Vec3 mean_nis_;
};

}  // namespace foresight::kf_cv
