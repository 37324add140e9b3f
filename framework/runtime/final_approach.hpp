// The final approach (`planning.final_approach`): a flight that is to be flown ends at its goal, at
// rest. A run's goal test passes when the agent is within goal_tolerance of its goal, while its
// committed trajectory may still be moving or may come to rest some centimetres short of the goal
// (a planner's terminal cost trades the distance). With a final approach, once an agent has passed
// its goal test and has no plan pending, the host appends to its committed trajectory the shortest
// minimum-jerk flight from its state at that instant to the goal, at rest, within the configured
// limits (flight_to_rest(), foresight/minimum_jerk.hpp: the ending the commit check asks of every
// candidate), and checks it as it checks any plan: against
// the agent's current forecasts (each obstacle's box grown by its 1-sigma half-widths, as mader's
// check does), the other agents' trajectories and the static boxes, then with the host's commit
// check. The run goes on until every agent rests at its goal.
#pragma once

#include <string>
#include <vector>

#include "foresight/kinematic_limits.hpp"
#include "foresight/planner.hpp"
#include "foresight/trajectory.hpp"

namespace foresight {

/// A final approach, or why there is none now (then `trajectory` is empty).
struct FinalApproach {
  Trajectory trajectory;  ///< the approach alone, from problem.now to its rest at the goal
  std::string refusal;
};

/// The approach from problem.committed at problem.now to rest at problem.goal, within `limits`,
/// checked against problem.obstacles, problem.others and problem.static_boxes from problem.now
/// until the approach ends or the last forecast does, whichever is later, every `check_step` s.
FinalApproach plan_final_approach(const PlanningProblem& problem, const KinematicLimits& limits,
                                  double check_step);

/// Why `approach` (of an agent of problem.radius) conflicts with what `problem` knows at an instant
/// of [approach start, `until`] sampled every `check_step` s (and at both ends), or "".
std::string final_approach_conflict(const Trajectory& approach, const PlanningProblem& problem,
                                    double until, double check_step);

}  // namespace foresight
