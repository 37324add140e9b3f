// The IMM's three motion models on one augmented state, and their flows over any interval.
//
// Every mode keeps the same 10-component state x = [p (3), v (3), a (3), omega], so that mixing is
// a plain weighted sum (no per-pair conversions, the classic source of IMM bugs). A model owns the
// components it describes and says the others are exactly zero (zero mean, zero variance): a
// constant-velocity target has no acceleration and no turn. Mixing into a mode therefore projects
// onto its owned components (owned_components()).
//
//   cv: p' = p + tau v,                                         owns p, v
//       white-noise acceleration of density q_cv per axis (kf_cv's model, cv_gaussian.hpp)
//   ca: p' = p + tau v + tau^2/2 a,  v' = v + tau a,             owns p, v, a
//       white-noise jerk of density q_ca per axis
//   ct: horizontal coordinated turn at rate omega (rad/s, counter-clockwise seen from +z):
//       v_h' = Rot(omega tau) v_h,  p_h' = p_h + S(tau) v_h,  S = sin(wt)/w I + (1-cos wt)/w J,
//       J = Rot(pi/2); vertical axis constant velocity; omega constant.  owns p, v, omega
//       White-noise acceleration of density q_ct on every axis, discretised exactly for the known
//       omega, plus a white-noise turn rate of density q_omega, whose effect on p and v is taken
//       to first order in omega tau (a lateral jerk of density q_omega |v_h|^2 along J v_h).
//
// propagate() gives the flow and its Jacobian (exact for cv and ca, which are linear; the EKF
// linearisation for ct); position_ahead() gives only the position rows, which is all a forecast
// needs, and propagate() is built from it so the two cannot disagree. Small omega tau uses the
// series of the trigonometric ratios, so omega = 0 is the constant-velocity limit, smoothly.
#pragma once

#include <string>

#include "foresight/types.hpp"

namespace foresight::imm {

enum class MotionModel { cv, ca, ct };

const char* to_string(MotionModel model);

inline constexpr int kStateSize = 10;
using StateVector = Eigen::Matrix<double, kStateSize, 1>;
using StateMatrix = Eigen::Matrix<double, kStateSize, kStateSize>;

/// Offsets of the state's parts.
inline constexpr int kPosition = 0;
inline constexpr int kVelocity = 3;
inline constexpr int kAcceleration = 6;
inline constexpr int kTurnRate = 9;

struct ProcessNoiseDensities {
  double cv_acceleration = 0.5;  ///< q_cv, m^2/s^3
  double ca_jerk = 20.0;         ///< q_ca, m^2/s^5
  double ct_acceleration = 0.5;  ///< q_ct, m^2/s^3
  double ct_turn_rate = 0.5;     ///< q_omega, rad^2/s^3
};

/// 1 on the components `model` owns, 0 on those it holds at zero.
StateVector owned_components(MotionModel model);

/// The position rows of a model's flow over tau from x: the predicted position, the Jacobian's
/// position rows [I, of_velocity, of_acceleration I, of_turn_rate] and the process noise's
/// position block.
struct PositionAhead {
  Vec3 mean = Vec3::Zero();
  Mat3 of_velocity = Mat3::Identity();
  double of_acceleration = 0.0;
  Vec3 of_turn_rate = Vec3::Zero();
  Mat3 noise = Mat3::Zero();
};

PositionAhead position_ahead(MotionModel model, const StateVector& x, double tau,
                             const ProcessNoiseDensities& q);

/// ct's position rows over tau at turn rate omega, as the scalars they are built from (J =
/// Rot(pi/2), v_h the horizontal velocity): of_velocity's horizontal block S = along I + across J,
/// the turn-rate column rate_along v_h + rate_across J v_h, and the noise's horizontal block
/// isotropic_noise I + lateral_noise (J v_h)(J v_h)' and vertical entry vertical_noise.
/// position_ahead() assembles ct's rows from them; a forecast can use them directly.
struct TurnFlow {
  double along = 0.0;
  double across = 0.0;
  double rate_along = 0.0;
  double rate_across = 0.0;
  double isotropic_noise = 0.0;
  double lateral_noise = 0.0;
  double vertical_noise = 0.0;
};

TurnFlow turn_flow(double omega, double tau, const ProcessNoiseDensities& q);
/// The same with sin and cos of the turn angle omega tau given: a forecast steps them along its
/// uniform grid by one rotation a step rather than evaluating them at every point.
TurnFlow turn_flow(double omega, double tau, double sin_angle, double cos_angle,
                   const ProcessNoiseDensities& q);

struct Transition {
  StateVector mean;      ///< f(x, tau)
  StateMatrix jacobian;  ///< df/dx at x
  StateMatrix noise;     ///< Q(tau), zero outside the owned components
};

Transition propagate(MotionModel model, const StateVector& x, double tau,
                     const ProcessNoiseDensities& q);

}  // namespace foresight::imm
