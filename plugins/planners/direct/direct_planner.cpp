#include "direct_planner.hpp"

#include <cmath>
#include <string>

namespace foresight {
namespace {

/// A start this close to the goal and this still is already there: the plan is to stay.
constexpr double kAtRestTolerance = 1e-9;

bool at_rest_at(const TrajectoryPoint& point, const Vec3& goal) {
  return (point.position - goal).norm() <= kAtRestTolerance &&
         point.velocity.norm() <= kAtRestTolerance && point.acceleration.norm() <= kAtRestTolerance;
}

PlanResult failure(PlanStatus status, std::string message) {
  PlanResult result;
  result.status = status;
  result.message = std::move(message);
  return result;
}

std::string describe(const Vec3& v) {
  return "(" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) +
         ")";
}

}  // namespace

ParamBinding<KinematicLimits> direct_parameters() {
  // The paper's simulation limits; the SDK's KinematicLimits has none (infinity) by default.
  ParamBinding<KinematicLimits> p(KinematicLimits{10.0, 20.0});
  p.add("v_max", &KinematicLimits::max_speed,
        "largest speed |v| of the flight (the paper's simulation value)")
      .at_least(0.01)
      .at_most(100.0)
      .in("m/s");
  p.add("a_max", &KinematicLimits::max_acceleration,
        "largest acceleration |a| of the flight (the paper's value)")
      .at_least(0.01)
      .at_most(1000.0)
      .in("m/s^2");
  return p;
}

ParamSchema DirectPlanner::parameters() const { return direct_parameters().schema(); }

void DirectPlanner::configure(const Params& params, const PluginContext& /*context*/) {
  limits_ = direct_parameters().read(params);
}

PlanResult DirectPlanner::plan(const PlanningProblem& problem, const Deadline& deadline) {
  const double t0 = problem.earliest_start;
  if (!std::isfinite(t0)) return failure(PlanStatus::invalid_input, "earliest_start is not finite");
  if (!problem.goal.allFinite())
    return failure(PlanStatus::invalid_input, "goal " + describe(problem.goal) + " is not finite");
  if (problem.committed.empty())
    return failure(PlanStatus::invalid_input, "no committed trajectory to start from");
  const TrajectoryPoint from = problem.committed.at(t0);
  if (!from.position.allFinite() || !from.velocity.allFinite() || !from.acceleration.allFinite())
    return failure(PlanStatus::invalid_input,
                   "the committed state at t = " + std::to_string(t0) + " is not finite");

  PlanResult result;
  if (at_rest_at(from, problem.goal)) {
    result.status = PlanStatus::exact;
    result.trajectory = Trajectory::hold(t0, from.position, from.yaw);
    return result;
  }

  const FlightStart start{from.position, from.velocity, from.acceleration};
  // The remaining time of the flight in progress: when the goal is unchanged, the tail of the
  // committed quintic is the answer (see minimum_jerk.hpp).
  const double remaining = problem.committed.end_time() - t0;
  const DurationSearch search =
      shortest_feasible_duration(start, problem.goal, limits_, deadline, remaining);
  result.stats.iterations = search.evaluations;
  if (!search.duration) {
    if (search.deadline_expired)
      return failure(PlanStatus::timeout, "the deadline expired before a feasible duration");
    PlanResult infeasible =
        failure(PlanStatus::infeasible,
                "no minimum-jerk flight from velocity " + describe(from.velocity) +
                    " and acceleration " + describe(from.acceleration) +
                    " stays within v_max = " + std::to_string(limits_.max_speed) +
                    " m/s and a_max = " + std::to_string(limits_.max_acceleration) + " m/s^2");
    infeasible.stats = result.stats;
    return infeasible;
  }

  TrajectoryPiece piece = minimum_jerk_piece(t0, start, problem.goal, *search.duration);
  piece.yaw(0) = from.yaw;
  result.status = PlanStatus::exact;
  result.trajectory = Trajectory({piece});
  return result;
}

}  // namespace foresight
