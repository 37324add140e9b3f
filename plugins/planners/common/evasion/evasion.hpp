// Evasion: the manoeuvre a planner flies when its replan failed and the committed trajectory is
// known to collide with the newest forecasts.
//
// MADER keeps the committed trajectory when a replan fails: it was planned against older
// forecasts, and it ends at rest, so it is safe while those forecasts hold. Once the newest
// forecast says the obstacle will cross it, keeping it flies the agent into the obstacle. An
// evasion is then the safer choice: a cheap search over a few minimum-jerk flights to rest (brake
// where the shortest stop leaves the vehicle, or brake towards a point beside, above, below,
// behind or ahead of it, away from the threatening obstacle), each within the planner's kinematic
// limits and its room, scored by the smallest clearance it keeps from every obstacle's inflated
// forecast, static box and other agent over the scoring horizon. evasion_instead_of() decides:
// a committed trajectory that keeps clear of every forecast (inflated as the planner inflates
// them) and static box is kept; one that does not is given up for the best evasion when that
// keeps more clearance, from the other agents too. A conflict with another agent alone does not
// trigger it: the agents deconflict among themselves (MADER's commitments, RMADER's delay check,
// EGO-Swarm's shared trajectories). The evasion is then a candidate like any other, validated by
// the host's two-phase commit before it is flown.
//
// What the trigger costs: braking is slower than flying on. In the Crazyflie arena (obstacles at
// up to 1.5 m/s, the agent at 1 m/s) POF+MADER passed 144 of 150 runs instead of 103, and its
// flights that passed both ways took 25% longer; triggered by the forecast means alone (without
// their uncertainty) it passed 114, at 7% longer. On the 10 m/s benches the two triggers are
// nearly one (their planners cap the uncertainty at 0.05 m) and the flights that passed both
// ways took 0.1% (mader) and 2-4% (ego) longer.
//
// Clearance is signed: the distance from the agent's sphere to an obstacle's region, negative by
// the penetration depth once the sphere's centre is inside it, so that among flights that all
// graze an obstacle the one that grazes it least wins.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "foresight/deadline.hpp"
#include "foresight/forecast.hpp"
#include "foresight/geometry.hpp"
#include "foresight/kinematic_limits.hpp"
#include "foresight/planner.hpp"
#include "foresight/trajectory.hpp"

namespace foresight::planners {

/// The box a planner keeps its sphere out of for `forecast` at time t: its own inflation rule.
using ObstacleRegion = std::function<AxisAlignedBox(const Forecast& forecast, double t)>;

struct EvasionProblem {
  double radius = 0.0;  ///< the agent's sphere
  KinematicLimits limits;
  /// Where the agent's centre may go (the planner's workspace and world bounds); none: anywhere.
  std::optional<Eigen::AlignedBox3d> room;
  const std::vector<Forecast>* obstacles = nullptr;
  ObstacleRegion region;
  const std::vector<AxisAlignedBox>* static_boxes = nullptr;  ///< as given, not inflated
  double static_inflation = 0.0;                              ///< m added to every static box
  std::vector<const SharedTrajectory*> others;                ///< other agents, all avoided
  /// Seconds after a trajectory's start over which clearance is scored (it rests after its end).
  double horizon = 3.0;
  double step = 0.02;  ///< s between scored samples
};

/// Signed distance from p to the box: Euclidean outside, minus the depth to the nearest face
/// inside.
double signed_distance(const AxisAlignedBox& box, const Vec3& p);

/// The smallest clearance `trajectory` keeps, over [start, start + horizon], from everything the
/// problem lists (infinity when it lists nothing), and the obstacle, box or agent that sets it.
struct Clearance {
  double metres = 0.0;
  double time = 0.0;
  std::string from;  ///< "obstacle 3", "static box 0", "agent 2"; empty when nothing is listed
};
Clearance clearance(const Trajectory& trajectory, const EvasionProblem& problem);

/// What clearance() scores against, at its sample times from one start: every obstacle's region,
/// the inflated static boxes and the other agents' positions. The candidate flights of one
/// evasion all start where the committed trajectory is left, so their 30 scores share one field
/// instead of each evaluating every forecast's region and every agent's trajectory again.
class ClearanceField {
 public:
  /// `problem` must outlive the field.
  ClearanceField(const EvasionProblem& problem, double start);
  /// clearance(trajectory, problem); for a trajectory that does not start at the field's start,
  /// a field of its own is computed.
  Clearance of(const Trajectory& trajectory) const;

 private:
  const EvasionProblem* problem_;
  double start_;
  std::vector<double> times_;
  std::vector<AxisAlignedBox> regions_;  ///< [sample * obstacles + obstacle]
  std::vector<AxisAlignedBox> static_boxes_;
  std::vector<const SharedTrajectory*> agents_;  ///< the problem's others with a trajectory
  std::vector<Vec3> others_;                     ///< [sample * agents_.size() + agent]
};

struct Evasion {
  Trajectory trajectory;
  Clearance clearance;
  std::string manoeuvre;  ///< "brake", "brake 1 m left", ...
};

/// The flight to rest from `start` (a state on the committed trajectory) with the largest
/// clearance, among those within the limits that stay in the room; none when no flight is within
/// the limits or the deadline passes first.
std::optional<Evasion> best_evasion(const TrajectoryPoint& start, const EvasionProblem& problem,
                                    const Deadline& deadline);

/// Why the committed trajectory is given up (its clearance from the forecasts and static boxes:
/// zero or below), and the evasion that replaces it.
struct Fallback {
  Clearance committed;
  Evasion evasion;
};

/// The evasion to fly instead of `committed` from `start` (a state on it), or none: none while
/// `committed` keeps clear of the forecasts and the static boxes, and none when no evasion keeps
/// more clearance (from the other agents too) than `committed` does.
std::optional<Fallback> evasion_instead_of(const Trajectory& committed,
                                           const TrajectoryPoint& start,
                                           const EvasionProblem& problem, const Deadline& deadline);

/// The forecasts with each covariance scaled, where its largest axis exceeds `cap` (m, one
/// sigma), down to that axis: the ellipsoid keeps its shape, and the linear interpolation between
/// grid points stays below the cap (lambda_max is convex). How a planner scores an evasion, or
/// retries a replan, against forecasts whose far look-aheads have grown more uncertain than its
/// room.
std::vector<Forecast> capped_uncertainty(const std::vector<Forecast>& forecasts, double cap);

/// How far past `from` the latest forecast reaches: the span an evasion is scored over (zero or
/// less: no forecast to evade).
double forecast_horizon(const std::vector<Forecast>& forecasts, double from);

/// `failed` replaced by the fallback's evasion: an approximate candidate with `failed`'s stats,
/// whose message says why the committed trajectory was given up and what the agent flies.
PlanResult evasion_plan(const PlanResult& failed, const Fallback& fallback);

}  // namespace foresight::planners
