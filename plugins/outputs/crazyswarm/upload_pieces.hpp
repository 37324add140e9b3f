// UploadPiece and upload_pieces(): a flown trajectory as the pieces a Crazyflie can be given.
//
// The firmware and Crazyswarm's CSV reader want pieces of positive duration with 8 coefficients per
// axis in local time, continuous at the joins (nothing downstream checks it, so a jump reaches the
// controller as it is), and at least 2 of them (Crazyswarm's loadcsv fails on a one-row file). The
// host's spliced trajectory is continuous only to its commit tolerance (1e-6 m) and can hold
// zero-length pieces (the initial hold) or cut pieces a fraction of a millisecond long. So:
//   - a piece shorter than kShortestPiece is merged into the previous one (which runs on for that
//     long, at most 1e-4 s); short pieces before the first long one are dropped, and the upload
//     starts where the first long piece starts;
//   - each remaining join is made exactly continuous in position, velocity and acceleration by
//     adding to the later piece the degree-7 Hermite blend that cancels the jump at its start and
//     vanishes, with its first three derivatives, at its end (it adds no jerk at the start): the
//     motion changes by about the size of the jump (at most the host's tolerance) and only inside
//     that piece. A jerk jump is the flown motion's own (a new plan may start with another jerk)
//     and is kept;
//   - a flight of one piece is cut in two at half its duration (an exact re-expansion).
// Yaw is blended the same way as position.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "firmware_limits.hpp"
#include "foresight/trajectory.hpp"

namespace foresight::crazyswarm {

/// One piece in the firmware's terms: rows x, y, z, yaw; column k multiplies tau^k, tau in
/// [0, duration].
struct UploadPiece {
  double duration = 0.0;
  Eigen::Matrix<double, 4, kPolynomialCoefficients> coefficients =
      Eigen::Matrix<double, 4, kPolynomialCoefficients>::Zero();
};

struct UploadPieces {
  std::vector<UploadPiece> pieces;  ///< empty when `error` is set
  double start_time = 0.0;          ///< run time at which the first piece begins
  std::string error;                ///< why the trajectory cannot be uploaded
};

constexpr double kShortestPiece = 1e-4;  ///< s
constexpr double kJoinTolerance = 1e-9;  ///< largest jump left at a join (m, m/s, m/s^2)
/// The largest jumps blended away: 10 times the host's commit tolerances (1e-6 m, 1e-6 m/s,
/// 1e-5 m/s^2). A larger one is not a flight the host committed, and is refused.
constexpr double kLargestBlendedJump[3] = {1e-5, 1e-5, 1e-4};  ///< m, m/s, m/s^2

/// `flown` as continuous, positive-length, degree-7 pieces (at least 2). Fails (error set) when
/// no piece of it lasts kShortestPiece or more (no plan was committed), or when a join jumps by
/// more than kLargestBlendedJump.
UploadPieces upload_pieces(const Trajectory& flown);

/// The largest jump, over joins and over the axes x, y, z, of the order-th derivative (0..3).
double largest_join_jump(const std::vector<UploadPiece>& pieces, int order);

/// The order-th derivative of row `axis` of `piece` at local time tau.
double evaluate(const UploadPiece& piece, int axis, double tau, int order);

}  // namespace foresight::crazyswarm
