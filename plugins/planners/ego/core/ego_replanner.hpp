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
//      the straight line to the target.
//   4. EGO's repairs: while a limit is broken, stretch the duration by the limit ratio and
//      re-solve from the last points (time re-allocation); while the result touches a body,
//      double the collision weight and re-solve (EGO's collision restarts).
//   5. A result that is within the limits and clear of every body (forecasts grown by their
//      uncertainty, agents, static boxes) is the candidate; otherwise the status says why and the
//      host keeps the committed trajectory.
//
// Departure from EGO: static boxes are penalised through the same clearance term as the other
// bodies rather than through EGO's {p, v} pairs from A* and rebound, and there is no refine stage.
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
  const mader::SplineBasis& basis_for(int segments);

  EgoOptions options_;
  std::map<int, mader::SplineBasis> bases_;  // by segment count: built once, reused every replan
};

}  // namespace foresight::ego
