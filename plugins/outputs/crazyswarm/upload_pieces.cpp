#include "upload_pieces.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace foresight::crazyswarm {
namespace {

using Row8 = Eigen::Matrix<double, 1, kPolynomialCoefficients>;

double falling_factorial(int k, int order) {
  double value = 1.0;
  for (int j = 0; j < order; ++j) value *= static_cast<double>(k - j);
  return value;
}

UploadPiece from_trajectory_piece(const TrajectoryPiece& piece) {
  UploadPiece out;
  out.duration = piece.duration;
  out.coefficients.topRows<3>() = piece.position;
  out.coefficients.row(3) = piece.yaw;
  return out;
}

/// `piece` re-expanded about local time s: c'_k = sum_{i >= k} binomial(i, k) c_i s^(i - k).
UploadPiece shifted(const UploadPiece& piece, double s, double duration) {
  UploadPiece out;
  out.duration = duration;
  for (int k = 0; k < kPolynomialCoefficients; ++k) {
    double binomial = 1.0;
    double power = 1.0;
    for (int i = k; i < kPolynomialCoefficients; ++i) {
      out.coefficients.col(k) += binomial * power * piece.coefficients.col(i);
      binomial = binomial * static_cast<double>(i + 1) / static_cast<double>(i + 1 - k);
      power *= s;
    }
  }
  return out;
}

/// Coefficients in s in [0, 1] of the degree-7 polynomial whose value and first three derivatives
/// are (1, 0, 0, 0) at s = 0 (for which = 0), (0, 1, 0, 0) (which = 1) or (0, 0, 1, 0) (which =
/// 2), and all zero at s = 1.
Row8 unit_blend(int which) {
  Eigen::Matrix<double, kPolynomialCoefficients, kPolynomialCoefficients> conditions;
  conditions.setZero();
  for (int order = 0; order < 4; ++order) {
    conditions(order, order) = falling_factorial(order, order);
    for (int k = order; k < kPolynomialCoefficients; ++k)
      conditions(4 + order, k) = falling_factorial(k, order);
  }
  Eigen::Matrix<double, kPolynomialCoefficients, 1> values =
      Eigen::Matrix<double, kPolynomialCoefficients, 1>::Zero();
  values(which) = 1.0;
  return conditions.fullPivLu().solve(values).transpose();
}

/// Adds to `later` the blend that cancels its jump from `earlier`'s end in value, first and second
/// derivative, on every row (x, y, z, yaw).
void blend_join(const UploadPiece& earlier, UploadPiece& later) {
  static const Row8 blends[3] = {unit_blend(0), unit_blend(1), unit_blend(2)};
  const double duration = later.duration;
  for (int row = 0; row < 4; ++row) {
    for (int order = 0; order < 3; ++order) {
      const double jump =
          evaluate(earlier, row, earlier.duration, order) - evaluate(later, row, 0.0, order);
      // g(s) = jump * duration^order * blend(s) has the jump's derivative `order` at s = 0 in the
      // units of tau = s * duration; its coefficient of tau^k is that of s^k over duration^k.
      double scale = jump * std::pow(duration, order);
      for (int k = 0; k < kPolynomialCoefficients; ++k) {
        later.coefficients(row, k) += scale * blends[order](k);
        scale /= duration;
      }
    }
  }
}

/// Why the join of `earlier` and `later` at run time `time` is too large to blend, or "".
std::string jump_problem(const UploadPiece& earlier, const UploadPiece& later, double time) {
  static const char* names[3] = {"position", "velocity", "acceleration"};
  static const char* units[3] = {"m", "m/s", "m/s^2"};
  for (int order = 0; order < 3; ++order)
    for (int axis = 0; axis < 3; ++axis) {
      const double jump = std::abs(evaluate(earlier, axis, earlier.duration, order) -
                                   evaluate(later, axis, 0.0, order));
      if (jump > kLargestBlendedJump[order])
        return fmt::format(
            "the flight's {} jumps by {:.3g} {} on axis {} at t = {:.3f} s, more than the {} {} a "
            "committed plan may",
            names[order], jump, units[order], "xyz"[axis], time, kLargestBlendedJump[order],
            units[order]);
    }
  return {};
}

}  // namespace

double evaluate(const UploadPiece& piece, int axis, double tau, int order) {
  double value = 0.0;
  for (int k = kPolynomialCoefficients - 1; k >= order; --k)
    value = value * tau + falling_factorial(k, order) * piece.coefficients(axis, k);
  return value;
}

double largest_join_jump(const std::vector<UploadPiece>& pieces, int order) {
  double jump = 0.0;
  for (std::size_t i = 1; i < pieces.size(); ++i)
    for (int axis = 0; axis < 3; ++axis)
      jump = std::max(jump, std::abs(evaluate(pieces[i - 1], axis, pieces[i - 1].duration, order) -
                                     evaluate(pieces[i], axis, 0.0, order)));
  return jump;
}

UploadPieces upload_pieces(const Trajectory& flown) {
  UploadPieces result;
  if (flown.empty() || flown.end_time() - flown.start_time() < kShortestPiece) {
    result.error = "the flight has no motion to upload (it lasts under " +
                   std::to_string(kShortestPiece) + " s: no plan was committed)";
    return result;
  }
  for (const TrajectoryPiece& piece : flown.pieces()) {
    if (piece.duration >= kShortestPiece) {
      if (result.pieces.empty()) result.start_time = piece.start_time;
      result.pieces.push_back(from_trajectory_piece(piece));
    } else if (!result.pieces.empty()) {
      result.pieces.back().duration += piece.duration;
    }
  }
  if (result.pieces.empty()) {
    result.error = "no piece of the flight lasts " + std::to_string(kShortestPiece) + " s or more";
    return result;
  }
  if (result.pieces.size() == 1) {
    const UploadPiece whole = result.pieces.front();
    const double half = whole.duration / 2.0;
    result.pieces = {whole, shifted(whole, half, whole.duration - half)};
    result.pieces.front().duration = half;
  }
  double join_time = result.start_time;
  for (std::size_t i = 1; i < result.pieces.size(); ++i) {
    join_time += result.pieces[i - 1].duration;
    const std::string problem = jump_problem(result.pieces[i - 1], result.pieces[i], join_time);
    if (!problem.empty()) return {{}, result.start_time, problem};
    blend_join(result.pieces[i - 1], result.pieces[i]);
  }
  return result;
}

}  // namespace foresight::crazyswarm
