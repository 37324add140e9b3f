// Trajectory: a piecewise polynomial in absolute time, per axis, of degree up to 7.
//
// It is the one form in which a planned motion leaves a planner: B-splines (MADER, EGO) and
// minimum-jerk polynomials convert to it exactly, the host splices committed pieces together, and
// the Crazyswarm adapter writes it in the firmware's own piece format (8 coefficients per axis,
// ascending powers of the time since the piece began). Pieces are contiguous in time.
//
// Outside its time span a trajectory holds its end points at rest: before the start it reports the
// first position, after the end the last one, with zero derivatives. Committed trajectories always
// end at rest, so this is the physically right extension at the end.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "foresight/types.hpp"

namespace foresight {

/// One polynomial piece. Column k of `position` holds the coefficients of tau^k for x, y, z, with
/// tau = t - start_time in [0, duration]; `yaw` likewise.
struct TrajectoryPiece {
  static constexpr int kMaxDegree = 7;
  static constexpr int kCoefficients = kMaxDegree + 1;

  double start_time = 0.0;
  double duration = 0.0;
  Eigen::Matrix<double, 3, kCoefficients> position =
      Eigen::Matrix<double, 3, kCoefficients>::Zero();
  Eigen::Matrix<double, 1, kCoefficients> yaw = Eigen::Matrix<double, 1, kCoefficients>::Zero();

  double end_time() const { return start_time + duration; }
};

/// Position and its derivatives at one time.
struct TrajectoryPoint {
  double time = 0.0;
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  Vec3 jerk = Vec3::Zero();
  double yaw = 0.0;
  double yaw_rate = 0.0;
};

namespace detail {

/// d^order/dtau^order of sum_k c_k tau^k, by Horner's rule on the differentiated coefficients.
template <typename Row>
double polynomial_derivative(const Row& c, double tau, int order) {
  double value = 0.0;
  for (int k = TrajectoryPiece::kMaxDegree; k >= order; --k) {
    double falling = 1.0;
    for (int j = 0; j < order; ++j) falling *= static_cast<double>(k - j);
    value = value * tau + falling * c(k);
  }
  return value;
}

}  // namespace detail

class Trajectory {
 public:
  /// An empty trajectory; evaluating it is a programming error.
  Trajectory() = default;

  /// Throws std::invalid_argument unless the pieces are non-empty, finite, of non-negative
  /// duration and contiguous in time (each starts where the previous one ends, to 1e-9 s).
  explicit Trajectory(std::vector<TrajectoryPiece> pieces) : pieces_(std::move(pieces)) {
    const std::string problem = time_layout_problem(pieces_);
    if (!problem.empty()) throw std::invalid_argument("Trajectory: " + problem);
  }

  /// Rest at `position` from `time` on: one zero-length piece.
  static Trajectory hold(double time, const Vec3& position, double yaw = 0.0) {
    TrajectoryPiece piece;
    piece.start_time = time;
    piece.duration = 0.0;
    piece.position.col(0) = position;
    piece.yaw(0) = yaw;
    return Trajectory({piece});
  }

  bool empty() const { return pieces_.empty(); }
  const std::vector<TrajectoryPiece>& pieces() const { return pieces_; }
  double start_time() const { return pieces_.front().start_time; }
  double end_time() const { return pieces_.back().end_time(); }

  /// The order-th time derivative of the position at t (order 0 is the position itself).
  Vec3 derivative(double t, int order) const {
    const auto [piece, tau] = locate(t);
    if (piece == nullptr) return order == 0 ? boundary_position(t) : Vec3::Zero();
    Vec3 v;
    for (int axis = 0; axis < 3; ++axis)
      v(axis) = detail::polynomial_derivative(piece->position.row(axis), tau, order);
    return v;
  }

  Vec3 position(double t) const { return derivative(t, 0); }

  TrajectoryPoint at(double t) const {
    TrajectoryPoint p;
    p.time = t;
    p.position = derivative(t, 0);
    p.velocity = derivative(t, 1);
    p.acceleration = derivative(t, 2);
    p.jerk = derivative(t, 3);
    const auto [piece, tau] = locate(t);
    if (piece != nullptr) {
      p.yaw = detail::polynomial_derivative(piece->yaw, tau, 0);
      p.yaw_rate = detail::polynomial_derivative(piece->yaw, tau, 1);
    } else {
      const TrajectoryPiece& end = t < start_time() ? pieces_.front() : pieces_.back();
      p.yaw = detail::polynomial_derivative(end.yaw, t < start_time() ? 0.0 : end.duration, 0);
    }
    return p;
  }

  /// This trajectory up to `t`, followed by `tail` (which must start at `t`). The piece that
  /// contains t is cut at t; pieces after t are dropped. A tail that starts after this trajectory
  /// ends is preceded by an explicit constant piece (the rest the trajectory was holding); one that
  /// starts before this trajectory begins replaces it entirely.
  Trajectory spliced(double t, const Trajectory& tail) const {
    if (tail.empty()) throw std::invalid_argument("Trajectory::spliced: empty tail");
    if (std::abs(tail.start_time() - t) > kTimeTolerance)
      throw std::invalid_argument("Trajectory::spliced: tail starts at " +
                                  std::to_string(tail.start_time()) + ", not at the splice time " +
                                  std::to_string(t));
    std::vector<TrajectoryPiece> pieces;
    for (const TrajectoryPiece& piece : pieces_) {
      if (piece.start_time >= t - kTimeTolerance) break;
      pieces.push_back(piece);
      if (piece.end_time() > t) pieces.back().duration = t - piece.start_time;
    }
    if (!pieces.empty() && pieces.back().end_time() < t - kTimeTolerance) {
      TrajectoryPiece rest;
      rest.start_time = pieces.back().end_time();
      rest.duration = t - rest.start_time;
      rest.position.col(0) = boundary_position(t);
      rest.yaw(0) = detail::polynomial_derivative(pieces.back().yaw, pieces.back().duration, 0);
      pieces.push_back(rest);
    }
    for (TrajectoryPiece piece : tail.pieces_) {
      if (!pieces.empty()) piece.start_time = pieces.back().end_time();
      pieces.push_back(piece);
    }
    return Trajectory(std::move(pieces));
  }

  /// The same motion from `t` on, starting exactly at `t`: the piece containing t is cut there and
  /// its polynomial re-expanded about t (exact Taylor shift). At or after the end: a hold at the
  /// final position from t.
  Trajectory after(double t) const {
    if (t >= end_time()) return hold(t, boundary_position(t), at(end_time()).yaw);
    if (t <= start_time()) return *this;
    std::vector<TrajectoryPiece> pieces;
    for (const TrajectoryPiece& piece : pieces_) {
      if (piece.end_time() <= t) continue;
      if (pieces.empty()) {
        pieces.push_back(shifted(piece, t - piece.start_time));
        continue;
      }
      pieces.push_back(piece);
    }
    return Trajectory(std::move(pieces));
  }

  /// The same motion without the pieces that end before `t` (at least the last piece stays).
  Trajectory without_past(double t) const {
    auto first = std::find_if(pieces_.begin(), pieces_.end(),
                              [t](const TrajectoryPiece& p) { return p.end_time() >= t; });
    if (first == pieces_.end()) first = pieces_.end() - 1;
    return Trajectory(std::vector<TrajectoryPiece>(first, pieces_.end()));
  }

  /// The largest jump of the order-th derivative across any join between pieces.
  double largest_jump(int order) const {
    double jump = 0.0;
    for (std::size_t i = 1; i < pieces_.size(); ++i) {
      const TrajectoryPiece& a = pieces_[i - 1];
      const TrajectoryPiece& b = pieces_[i];
      for (int axis = 0; axis < 3; ++axis) {
        const double left = detail::polynomial_derivative(a.position.row(axis), a.duration, order);
        const double right = detail::polynomial_derivative(b.position.row(axis), 0.0, order);
        jump = std::max(jump, std::abs(left - right));
      }
    }
    return jump;
  }

  static constexpr double kTimeTolerance = 1e-9;

 private:
  static std::string time_layout_problem(const std::vector<TrajectoryPiece>& pieces) {
    if (pieces.empty()) return "no pieces";
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const TrajectoryPiece& p = pieces[i];
      const std::string where = "piece " + std::to_string(i) + ": ";
      if (!std::isfinite(p.start_time) || !std::isfinite(p.duration))
        return where + "non-finite time";
      if (p.duration < 0.0) return where + "negative duration";
      if (!p.position.allFinite() || !p.yaw.allFinite()) return where + "non-finite coefficient";
      if (i > 0 && std::abs(p.start_time - pieces[i - 1].end_time()) >
                       kTimeTolerance * (1.0 + std::abs(p.start_time)))
        return where + "starts at " + std::to_string(p.start_time) +
               " but the previous piece ends at " + std::to_string(pieces[i - 1].end_time());
    }
    return {};
  }

  /// `piece` from local time s on, as a piece starting at start_time + s: c'_k = sum_{i >= k}
  /// binomial(i, k) c_i s^(i - k).
  static TrajectoryPiece shifted(const TrajectoryPiece& piece, double s) {
    TrajectoryPiece out = piece;
    out.start_time = piece.start_time + s;
    out.duration = piece.duration - s;
    for (int k = 0; k < TrajectoryPiece::kCoefficients; ++k) {
      Vec3 position = Vec3::Zero();
      double yaw = 0.0;
      double binomial = 1.0;  // binomial(i, k), starting at i = k
      double power = 1.0;     // s^(i - k)
      for (int i = k; i < TrajectoryPiece::kCoefficients; ++i) {
        position += binomial * power * piece.position.col(i);
        yaw += binomial * power * piece.yaw(i);
        binomial = binomial * static_cast<double>(i + 1) / static_cast<double>(i + 1 - k);
        power *= s;
      }
      out.position.col(k) = position;
      out.yaw(k) = yaw;
    }
    return out;
  }

  /// The piece containing t and the local time in it, or {nullptr, 0} outside the span.
  std::pair<const TrajectoryPiece*, double> locate(double t) const {
    if (t < start_time() || t > end_time()) return {nullptr, 0.0};
    auto it =
        std::upper_bound(pieces_.begin(), pieces_.end(), t,
                         [](double time, const TrajectoryPiece& p) { return time < p.start_time; });
    const TrajectoryPiece& piece = *(it == pieces_.begin() ? it : it - 1);
    return {&piece, std::clamp(t - piece.start_time, 0.0, piece.duration)};
  }

  Vec3 boundary_position(double t) const {
    if (t < start_time()) return pieces_.front().position.col(0);
    const TrajectoryPiece& last = pieces_.back();
    Vec3 p;
    for (int axis = 0; axis < 3; ++axis)
      p(axis) = detail::polynomial_derivative(last.position.row(axis), last.duration, 0);
    return p;
  }

  std::vector<TrajectoryPiece> pieces_;
};

}  // namespace foresight
