// VelocityReversion: the forecast's velocity model, constant or mean-reverting (an
// Ornstein-Uhlenbeck velocity, the integrated-OU / Singer-type model of manoeuvring targets).
//
// The filter tracks the obstacle with the constant-velocity model (cv_gaussian.hpp); what it
// estimates well is the current velocity. Extrapolating that velocity over a whole forecast
// assumes it persists for seconds; an obstacle that manoeuvres (oscillates, turns) keeps it only
// for about its velocity's correlation time tau_c. With mean-reverting forecasting the velocity
// decays towards zero with time constant tau_c and the same white-noise acceleration, of power
// spectral density D = diag(q_i), drives it:
//   dq = q_dot dt,   dq_dot = -q_dot / tau_c dt + D^(1/2) dW.
// Over a look-ahead tau, with a = tau / tau_c, the mean and the position covariance are exact:
//   q(tau) = q + g(tau) q_dot,                 g(tau) = tau_c (1 - e^-a)
//   P_pos(tau) = Ppp + g (Ppv + Ppv') + g^2 Pvv + s(tau) D,
//   s(tau) = tau_c^3 (a - 2 (1 - e^-a) + (1 - e^-2a) / 2)
// The displacement is bounded by tau_c |q_dot| and the position variance keeps growing (by
// q_i tau_c^2 per second, a random walk, for tau >> tau_c). As tau_c -> infinity, g -> tau
// and s -> tau^3 / 3: the constant-velocity forecast of eqs. 17-18, which is what an infinite
// time constant gives exactly.
#pragma once

#include <limits>

namespace foresight::kf_cv {

class VelocityReversion {
 public:
  /// `time_constant` > 0 in seconds; infinity is constant velocity.
  explicit VelocityReversion(double time_constant = std::numeric_limits<double>::infinity());

  double time_constant() const { return time_constant_; }
  /// g(tau): how far the current velocity carries the mean in tau (s).
  double displacement_gain(double tau) const;
  /// s(tau): the position variance that white-noise acceleration of unit density adds in tau.
  double noise_position_variance(double tau) const;

 private:
  double time_constant_;
};

}  // namespace foresight::kf_cv
