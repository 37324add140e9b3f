#include "obstacle_flight.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "foresight/minimum_jerk.hpp"

namespace foresight::crazyswarm {
namespace {

constexpr int kErrorSamples = 64;
constexpr double kGrid = 0.01;        // s: the arena check's step and the ramp search's
constexpr double kLatestRamp = 20.0;  // s after the entry by which the ramp must be found
// s: central differences of the world's velocity for the acceleration (error ~ 1e-8 snap) and
// the jerk (error ~ 1e-7 crackle); rounding adds about 1e-16 / step and 1e-16 / step^2.
constexpr double kAccelerationStep = 1e-4;
constexpr double kJerkStep = 1e-3;

/// The state of `piece` at local time tau.
TrajectoryPoint state_of(const TrajectoryPiece& piece, double tau) {
  TrajectoryPoint point;
  point.time = piece.start_time + tau;
  for (int axis = 0; axis < 3; ++axis) {
    const auto row = piece.position.row(axis);
    point.position(axis) = detail::polynomial_derivative(row, tau, 0);
    point.velocity(axis) = detail::polynomial_derivative(row, tau, 1);
    point.acceleration(axis) = detail::polynomial_derivative(row, tau, 2);
    point.jerk(axis) = detail::polynomial_derivative(row, tau, 3);
  }
  return point;
}

Vec3 end_position(const TrajectoryPiece& piece) { return state_of(piece, piece.duration).position; }

double up_to_grid(double t) { return std::ceil(t / kGrid - 1e-9) * kGrid; }

/// The limits of a ramp onto, or a stop from, `state`: the given ones, raised per axis to the
/// state's own velocity and acceleration where the obstacle's motion exceeds them (a stop cannot
/// start gentler than the motion it stops).
KinematicLimits limits_at(const TrajectoryPoint& state, KinematicLimits limits) {
  limits.max_axis_velocity = limits.max_axis_velocity.cwiseMax(state.velocity.cwiseAbs());
  limits.max_axis_acceleration =
      limits.max_axis_acceleration.cwiseMax(state.acceleration.cwiseAbs());
  return limits;
}

/// The minimum-jerk stop from `state` (foresight/minimum_jerk.hpp) within `limits` raised to the
/// state's own motion, as one piece starting at 0, or none when there is no such stop.
std::optional<TrajectoryPiece> stop_piece(const TrajectoryPoint& state,
                                          const KinematicLimits& limits) {
  const std::optional<Trajectory> stop = stop_at_rest(state, limits_at(state, limits));
  if (!stop || stop->pieces().size() != 1 || !(stop->pieces().front().duration > 0.0))
    return std::nullopt;
  TrajectoryPiece piece = stop->pieces().front();
  piece.start_time = 0.0;
  return piece;
}

/// `piece` played backwards from `start_time`: p(tau) becomes p(duration - tau), whose k-th
/// derivative is (-1)^k times the original's, so it keeps the same limits.
TrajectoryPiece reversed_in_time(const TrajectoryPiece& piece, double start_time) {
  TrajectoryPiece reversed = piece;
  reversed.start_time = start_time;
  reversed.position.setZero();
  reversed.yaw.setZero();
  const double duration = piece.duration;
  for (int k = 0; k < TrajectoryPiece::kCoefficients; ++k) {
    // (duration - tau)^k = sum_j C(k, j) duration^(k - j) (-tau)^j
    double binomial = 1.0;
    for (int j = 0; j <= k; ++j) {
      const double factor = binomial * std::pow(duration, k - j) * ((j % 2 == 0) ? 1.0 : -1.0);
      reversed.position.col(j) += factor * piece.position.col(k);
      reversed.yaw(j) += factor * piece.yaw(k);
      binomial = binomial * static_cast<double>(k - j) / static_cast<double>(j + 1);
    }
  }
  return reversed;
}

}  // namespace

ObstacleFlight::ObstacleFlight(const GroundTruth& world, std::size_t index,
                               ObstacleFlightOptions options)
    : world_(world), index_(index), options_(std::move(options)) {
  start();
}

TrajectoryPoint ObstacleFlight::truth_state(double t) const {
  TrajectoryPoint state;
  state.time = t;
  const ObstacleTruth now = truth(t);
  state.position = now.position;
  state.velocity = now.velocity;
  state.acceleration =
      (truth(t + kAccelerationStep).velocity - truth(t - kAccelerationStep).velocity) /
      (2.0 * kAccelerationStep);
  state.jerk =
      (truth(t + kJerkStep).velocity - 2.0 * now.velocity + truth(t - kJerkStep).velocity) /
      (kJerkStep * kJerkStep);
  return state;
}

ObstacleFlight::Fit ObstacleFlight::fit(double start, double duration) const {
  Fit result;
  result.piece =
      septic_hermite_piece(truth_state(start), truth_state(start + duration), start, duration);
  for (int m = 0; m < kErrorSamples; ++m) {
    const double tau = duration * (m + 0.5) / kErrorSamples;
    result.error = std::max(
        result.error,
        (state_of(result.piece, tau).position - truth(start + tau).position).cwiseAbs().maxCoeff());
  }
  return result;
}

ObstacleFlight::Fit ObstacleFlight::fitted_from(double start) const {
  double duration = options_.piece_duration;
  Fit result = fit(start, duration);
  while (result.error > options_.fit_tolerance && duration / 2.0 >= options_.shortest_piece) {
    duration /= 2.0;
    result = fit(start, duration);
  }
  return result;
}

bool ObstacleFlight::inside(const Vec3& position) const {
  if (!options_.arena) return true;
  const Vec3 low = options_.arena->center - options_.arena->half_extent;
  const Vec3 high = options_.arena->center + options_.arena->half_extent;
  for (int axis = 0; axis < 3; ++axis)
    if (position(axis) < low(axis) + options_.radius ||
        position(axis) > high(axis) - options_.radius)
      return false;
  return true;
}

bool ObstacleFlight::inside(const TrajectoryPiece& piece) const {
  if (!options_.arena) return true;
  for (double tau = 0.0; tau < piece.duration; tau += kGrid)
    if (!inside(state_of(piece, tau).position)) return false;
  return inside(end_position(piece));
}

std::optional<TrajectoryPiece> ObstacleFlight::stop_after(const TrajectoryPiece& piece) const {
  const TrajectoryPoint end = state_of(piece, piece.duration);
  std::optional<TrajectoryPiece> stop = stop_piece(end, options_.ramp_limits);
  if (stop && !inside(*stop)) stop.reset();
  return stop;
}

std::optional<double> ObstacleFlight::entry_time() const {
  for (double t = 0.0; t <= options_.search_horizon; t += kGrid)
    if (inside(truth(t).position)) return t;
  return std::nullopt;
}

void ObstacleFlight::start() {
  const std::optional<double> entry = entry_time();
  if (!entry) {
    problem_ = fmt::format("the obstacle is never inside the arena in the first {:.0f} s",
                           options_.search_horizon);
    return;
  }
  // The ramp onto the truth at t_on lasts as long as stopping the reversed motion does; t_on moves
  // on until the ramp starts after the entry and it, the first piece and its stop keep inside.
  const double latest = *entry + kLatestRamp;
  for (double t_on = *entry; t_on <= latest; t_on += kGrid) {
    const Fit first = fitted_from(t_on);
    if (!inside(first.piece)) continue;  // the cheap test first
    const TrajectoryPoint state = state_of(first.piece, 0.0);
    TrajectoryPoint reversed = state;
    reversed.velocity = -state.velocity;
    const std::optional<TrajectoryPiece> reverse_stop = stop_piece(reversed, options_.ramp_limits);
    if (!reverse_stop) continue;
    const double ramp_start = t_on - reverse_stop->duration;
    if (ramp_start < *entry - 1e-9) {
      t_on = std::max(t_on, up_to_grid(*entry + reverse_stop->duration)) - kGrid;
      continue;
    }
    const TrajectoryPiece ramp = reversed_in_time(*reverse_stop, ramp_start);
    if (!inside(ramp)) continue;
    const std::optional<TrajectoryPiece> stop = stop_after(first.piece);
    if (!stop) continue;
    if (ramp_start > 0.0) {
      TrajectoryPiece hold;
      hold.duration = ramp_start;
      hold.position.col(0) = end_position(*reverse_stop);
      pieces_.push_back(hold);
    }
    pieces_.push_back(ramp);
    first_truth_ = pieces_.size();
    pieces_.push_back(first.piece);
    stops_.push_back(stop);
    truth_from_ = t_on;
    truth_until_ = first.piece.end_time();
    fit_error_ = first.error;
    rebuild();
    return;
  }
  problem_ = fmt::format(
      "no ramp from rest within the limits onto the obstacle's path keeps inside the arena in "
      "the {:.0f} s after it enters it at t = {:.2f} s",
      kLatestRamp, *entry);
}

void ObstacleFlight::add_truth_piece() {
  const Fit next = fitted_from(truth_until_);
  if (!inside(next.piece)) {
    stop_at_last_stop();
    return;
  }
  pieces_.push_back(next.piece);
  stops_.push_back(stop_after(next.piece));
  truth_until_ = next.piece.end_time();
  fit_error_ = std::max(fit_error_, next.error);
  rebuild();
}

void ObstacleFlight::extend_to(double t) {
  if (!flown()) return;
  while (!stopped_ && truth_until_ < t + kLookahead) add_truth_piece();
}

void ObstacleFlight::finish(double t) {
  if (!flown()) return;
  extend_to(t);
  if (stopped_) return;
  // The truth pieces up to t, the last cut at t, and a stop from there; when no stop from t keeps
  // within the limits and the arena, the latest verified stop before t.
  std::size_t count = 0;  // truth pieces kept
  while (first_truth_ + count < pieces_.size() && pieces_[first_truth_ + count].start_time < t)
    ++count;
  count = std::max<std::size_t>(count, 1);
  pieces_.resize(first_truth_ + count);
  stops_.resize(count);
  TrajectoryPiece& last = pieces_.back();
  if (t > last.start_time && t < last.end_time()) {
    TrajectoryPiece cut = last;
    cut.duration = t - last.start_time;
    if (const std::optional<TrajectoryPiece> stop = stop_after(cut)) {
      last = cut;
      stops_.back() = stop;
    } else if (count > 1) {
      pieces_.pop_back();
      stops_.pop_back();
    }
  }
  stop_at_last_stop();
}

void ObstacleFlight::stop_at_last_stop() {
  // The first truth piece always has a stop (start() found it).
  while (!stops_.back()) {
    pieces_.pop_back();
    stops_.pop_back();
  }
  TrajectoryPiece stop = *stops_.back();
  stop.start_time = pieces_.back().end_time();
  truth_until_ = stop.start_time;
  pieces_.push_back(stop);
  stopped_ = true;
  rebuild();
}

void ObstacleFlight::rebuild() { trajectory_ = Trajectory(pieces_); }

}  // namespace foresight::crazyswarm
