// EgoReplanner: one EGO-style replan, from the host's problem to a candidate trajectory.
//
//   1. Start on the committed trajectory at earliest_start (position, velocity, acceleration: the
//      clamped spline's first three control points) and put the local target on the straight way
//      to the goal, at most planning_horizon away. A local target short of the goal pulls a free
//      end (EGO-Swarm's terminal term); the goal itself fixes the end (EGO-Planner's fixed end),
//      so that the agent arrives on it rather than near it.
//   2. Allocate time as a rest-to-rest flight at the limits, reach / max_vel + max_vel / max_acc,
//      over one segment per control_points_distance of the reach (at least 4).
//   3. Minimise smoothness + collision + feasibility + terminal (spline_cost.hpp) with L-BFGS from
//      the quintic to the target (initial_guess.hpp), the clearance to each body the guess comes
//      too close to measured along a push direction (rebound.hpp: sideways for moving bodies, from
//      an A* detour for static boxes).
//   4. EGO's repairs: while a limit is broken, stretch the duration by the limit ratio and
//      re-solve from the last points with the feasibility weight doubled (time re-allocation);
//      while the result touches a body, add push directions for the bodies it now comes close to,
//      double the collision weight and re-solve (EGO's rebound and collision restarts).
//   5. A result that is within the limits and clear of every body (forecasts grown by their
//      uncertainty, agents, static boxes) is the candidate; otherwise the status says why and the
//      host keeps the committed trajectory,
//   6. unless (failed_replan: evade) that trajectory meets one of the same bodies (forecasts grown
//      by their uncertainty; evasion/evasion.hpp): then the evasion from the start that keeps the
//      most clearance from them, if it keeps more than the committed trajectory, is the candidate
//      (approximate).
//
// Departures from EGO: for moving bodies the push directions come from the side the path passes a
// body on, not from an A* search around it (the bodies move, and there is no occupancy map);
// static boxes get EGO's A* pairs (static_rebound: astar), at the clearance samples rather than the
// control points. There is no refine stage and no topological alternatives.
#pragma once

#include <map>

#include "ego_options.hpp"
#include "foresight/deadline.hpp"
#include "foresight/planner.hpp"
#include "spline/spline_basis.hpp"

namespace foresight::ego {

class EgoReplanner {
 public:
  explicit EgoReplanner(EgoOptions options) : options_(options) {}

  const EgoOptions& options() const { return options_; }

  PlanResult plan(const PlanningProblem& problem, const Deadline& deadline);

  /// Rejects a candidate that touches one of the trajectories that arrived while planning.
  Validation validate(const PlanningProblem& problem, const Trajectory& candidate,
                      const std::vector<SharedTrajectory>& arrived) const;

 private:
  const planners::SplineBasis& basis_for(int segments);
  /// Steps 1 to 5.
  PlanResult optimise(const PlanningProblem& problem, const TrajectoryPoint& from,
                      const Deadline& deadline);
  /// Step 6: `failed`, or the evasion from `from` that keeps more clearance than the committed
  /// trajectory when that one meets a body.
  PlanResult evade(const PlanningProblem& problem, const TrajectoryPoint& from, PlanResult failed,
                   const Deadline& deadline) const;

  EgoOptions options_;
  std::map<int, planners::SplineBasis> bases_;  // by segment count: built once, reused every replan
};

}  // namespace foresight::ego
