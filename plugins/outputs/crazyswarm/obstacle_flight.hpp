// ObstacleFlight: what an obstacle drone flies to be where the simulated world's obstacle is.
//
// The world's obstacles move from t = 0 at speed, and some travel far outside a flight arena (the
// arena's straight and sinusoid obstacles cross 15 m in a run); a drone starts at rest and must
// stay in the arena. So in run time an obstacle drone's flight is:
//   - at rest from t = 0 where its ramp begins;
//   - the ramp: one quintic from rest onto the obstacle's true position, velocity and
//     acceleration at truth_from() (the minimum-jerk stop_at_rest() of foresight/minimum_jerk.hpp
//     from the reversed motion, played backwards, so within the ramp limits), starting no earlier
//     than t = 0 nor than the first instant the truth is inside the arena;
//   - the truth from truth_from(): septic Hermite pieces (septic_hermite_piece()) between the
//     world's states at their ends (position and velocity as the world gives them, acceleration
//     and jerk by central differences of its velocity), each within fit_tolerance of the truth at
//     64 instants inside it (a piece is halved until it is, down to shortest_piece), for as long as
//     the pieces keep inside the arena;
//   - a minimum-jerk stop at rest (stop_at_rest()) from truth_until(): the latest piece end (or
//     the run's end, finish()) before the truth leaves the arena from which a stop within the
//     limits keeps inside it.
// The arena is shrunk by the drone's radius and checked every 10 ms. The flight is built forward
// on demand (extend_to()), kLookahead ahead of what the stream needs, from the world's truth, which
// is known at any time: a stop is chosen before the stream reaches it. The limits bound the ramp
// and the stop, raised per axis to the obstacle's own velocity and acceleration where its motion
// exceeds them (the drone must fly that motion anyway). Adjacent pieces share the state at their
// join, so the flight is continuous in position, velocity and acceleration, and in jerk too
// between truth pieces.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "foresight/geometry.hpp"
#include "foresight/ground_truth.hpp"
#include "foresight/kinematic_limits.hpp"
#include "foresight/septic_hermite.hpp"
#include "foresight/trajectory.hpp"

namespace foresight::crazyswarm {

struct ObstacleFlightOptions {
  std::optional<AxisAlignedBox> arena;  ///< none: the drone may go anywhere
  double radius = 0.05;                 ///< m, the drone's, kept from the arena's walls
  KinematicLimits ramp_limits;          ///< for the ramp and the stop (see above)
  double piece_duration = 0.5;          ///< s, the longest truth piece
  double shortest_piece = 0.02;         ///< s, below which a piece is not halved
  double fit_tolerance = 5e-7;          ///< m
  double search_horizon = 120.0;        ///< s in which the truth must enter the arena
};

/// s the flight is built beyond what extend_to() asks for.
constexpr double kLookahead = 5.0;

class ObstacleFlight {
 public:
  /// The flight of the world's obstacle `index`. problem() says why there is none.
  ObstacleFlight(const GroundTruth& world, std::size_t index, ObstacleFlightOptions options);

  /// Builds the flight forward until it covers [0, t + kLookahead] (or has stopped).
  void extend_to(double t);
  /// Ends the truth at the run's end `t` (or earlier, where a stop from t would leave the arena)
  /// and stops the drone at rest. The flight is then complete.
  void finish(double t);

  bool flown() const { return problem_.empty(); }
  const std::string& problem() const { return problem_; }
  ObstacleTruth truth(double t) const { return world_.obstacle(index_, t); }
  /// The flight so far (complete after finish()); empty when not flown().
  const Trajectory& trajectory() const { return trajectory_; }
  double truth_from() const { return truth_from_; }
  /// Where the truth part ends (once the flight has stopped), else where it is built to.
  double truth_until() const { return truth_until_; }
  /// The largest distance between a truth piece and the world at the checked instants.
  double fit_error() const { return fit_error_; }

 private:
  struct Fit {
    TrajectoryPiece piece;
    double error = 0.0;
  };
  /// The world's state at t (acceleration and jerk by central differences).
  TrajectoryPoint truth_state(double t) const;
  /// The septic Hermite piece between the world's states at start and start + duration.
  Fit fit(double start, double duration) const;
  /// The longest truth piece from `start` (halved from piece_duration) within fit_tolerance.
  Fit fitted_from(double start) const;
  bool inside(const Vec3& position) const;
  bool inside(const TrajectoryPiece& piece) const;
  /// The stop from the end of `piece`, if it keeps inside the arena.
  std::optional<TrajectoryPiece> stop_after(const TrajectoryPiece& piece) const;
  /// The first time on a 10 ms grid the truth is inside the arena, if any in the horizon.
  std::optional<double> entry_time() const;
  /// Finds the ramp and the first truth piece; sets problem_ when there are none.
  void start();
  /// Adds the next truth piece, or stops when it would not keep inside the arena.
  void add_truth_piece();
  /// Ends the truth at the end of the last truth piece with a stop (dropping later ones) and
  /// stops there.
  void stop_at_last_stop();
  void rebuild();

  const GroundTruth& world_;
  std::size_t index_;
  ObstacleFlightOptions options_;
  std::string problem_;
  std::vector<TrajectoryPiece> pieces_;  ///< hold, ramp, truth pieces (then the stop)
  /// Per truth piece, the stop from its end when one keeps within the limits and the arena.
  std::vector<std::optional<TrajectoryPiece>> stops_;
  std::size_t first_truth_ = 0;  ///< index of the first truth piece in pieces_
  bool stopped_ = false;
  double truth_from_ = 0.0;
  double truth_until_ = 0.0;
  double fit_error_ = 0.0;
  Trajectory trajectory_;
};

}  // namespace foresight::crazyswarm
