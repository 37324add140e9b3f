#include "ego_replanner.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "evasion/evasion.hpp"
#include "initial_guess.hpp"
#include "lbfgs_solver.hpp"
#include "rebound.hpp"
#include "spline_cost.hpp"
#include "surroundings.hpp"

namespace foresight::ego {
namespace {

/// A start this close to the goal and this still is already there: the plan is to stay.
constexpr double kAtRestTolerance = 1e-9;
constexpr int kMinSegments = 4;  // the fewest with a free point when the end is fixed

PlanResult failure(PlanStatus status, std::string message) {
  PlanResult result;
  result.status = status;
  result.message = std::move(message);
  return result;
}

/// The bodies of `surroundings` at each sample's time, laid out for SplineCost.
void attach_bodies(const Surroundings& surroundings, SplineCost& cost) {
  cost.targets.clear();
  cost.targets.reserve(cost.samples.size() * surroundings.size());
  for (ClearanceSample& sample : cost.samples) {
    sample.first_target = cost.targets.size();
    surroundings.append_at(sample.time, cost.targets);
    sample.end_target = cost.targets.size();
  }
}

/// The cost of a plan with segments of delta_t from t0 towards the target, with the bodies at
/// the times of its clearance samples.
SplineCost spline_cost(const planners::SplineBasis& basis, double delta_t, double t0,
                       const Vec3& target, const Surroundings& surroundings,
                       const EgoOptions& options) {
  SplineCost cost;
  cost.basis = &basis;
  cost.delta_t = delta_t;
  cost.max_vel = options.max_vel;
  cost.max_acc = options.max_acc;
  cost.local_target = target;
  cost.samples = clearance_samples(basis, options.samples_per_segment, t0, delta_t);
  attach_bodies(surroundings, cost);
  return cost;
}

/// The static boxes and walls that get A* pairs (none when the options ask for sideways
/// directions). A* cells are blocked within the agent's radius plus half a cell diagonal of a box,
/// so the detour itself keeps the agent's sphere off every box (grid_astar.hpp).
AstarRebound astar_rebound(const PlanningProblem& problem, const Surroundings& surroundings,
                           const EgoOptions& options) {
  AstarRebound astar;
  if (options.static_rebound != StaticRebound::astar) return astar;
  astar.bodies = surroundings.static_bodies();
  astar.boxes = surroundings.static_boxes();
  astar.search.resolution = options.astar_resolution;
  astar.search.margin = options.astar_margin;
  astar.search.inflation = problem.radius + std::sqrt(3.0) / 2.0 * options.astar_resolution;
  return astar;
}

/// q_0, q_1, q_2 from the start state at this delta_t.
void set_start_points(const TrajectoryPoint& from, double delta_t, ControlPoints& q) {
  const auto start =
      planners::initial_control_points(from.position, from.velocity, from.acceleration, delta_t);
  for (int i = 0; i < 3; ++i) q.col(i) = start[static_cast<std::size_t>(i)];
}

Trajectory with_yaw(const Trajectory& trajectory, double yaw) {
  std::vector<TrajectoryPiece> pieces = trajectory.pieces();
  for (TrajectoryPiece& piece : pieces) piece.yaw(0) = yaw;
  return Trajectory(std::move(pieces));
}

std::string input_problem(const PlanningProblem& problem) {
  if (!std::isfinite(problem.earliest_start)) return "earliest_start is not finite";
  if (!problem.goal.allFinite()) return "the goal is not finite";
  if (problem.committed.empty()) return "no committed trajectory to start from";
  const TrajectoryPoint from = problem.committed.at(problem.earliest_start);
  if (!from.position.allFinite() || !from.velocity.allFinite() || !from.acceleration.allFinite())
    return "the committed state at t = " + std::to_string(problem.earliest_start) +
           " is not finite";
  return {};
}

}  // namespace

const planners::SplineBasis& EgoReplanner::basis_for(int segments) {
  auto it = bases_.find(segments);
  if (it == bases_.end()) it = bases_.emplace(segments, planners::SplineBasis(segments)).first;
  return it->second;
}

PlanResult EgoReplanner::plan(const PlanningProblem& problem, const Deadline& deadline) {
  if (const std::string problem_text = input_problem(problem); !problem_text.empty())
    return failure(PlanStatus::invalid_input, problem_text);
  const TrajectoryPoint from = problem.committed.at(problem.earliest_start);
  const Vec3 to_goal = problem.goal - from.position;
  if (to_goal.norm() <= kAtRestTolerance && from.velocity.norm() <= kAtRestTolerance &&
      from.acceleration.norm() <= kAtRestTolerance) {
    PlanResult result;
    result.status = PlanStatus::exact;
    result.trajectory = Trajectory::hold(from.time, from.position, from.yaw);
    return result;
  }
  PlanResult result = optimise(problem, from, deadline);
  if (result.status != PlanStatus::infeasible || !options_.evade) return result;
  return evade(problem, from, std::move(result), deadline);
}

PlanResult EgoReplanner::optimise(const PlanningProblem& problem, const TrajectoryPoint& from,
                                  const Deadline& deadline) {
  const double t0 = from.time;
  const Vec3 to_goal = problem.goal - from.position;
  PlanResult result;

  const double reach = std::min(to_goal.norm(), options_.planning_horizon);
  const Vec3 target = to_goal.norm() > 0.0
                          ? (from.position + to_goal * (reach / to_goal.norm())).eval()
                          : problem.goal;
  // On the goal the end is fixed there (EGO-Planner); short of it, free and pulled (EGO-Swarm).
  const EndCondition end = reach < to_goal.norm() ? EndCondition::free : EndCondition::fixed;
  const int segments =
      std::max(kMinSegments, static_cast<int>(std::ceil(reach / options_.control_points_distance)));
  double duration = reach / options_.max_vel + options_.max_vel / options_.max_acc;

  Surroundings surroundings(problem.radius, options_.uncertainty_inflation);
  surroundings.add_forecasts(problem.obstacles, options_.obstacle_clearance);
  surroundings.add_agents(problem.others, options_.swarm_clearance);
  surroundings.add_boxes(problem.static_boxes, options_.obstacle_clearance);
  surroundings.add_bounds(problem.bounds, options_.bounds_clearance);

  const planners::SplineBasis& basis = basis_for(segments);
  ControlPoints q = initial_guess(from, target, segments, duration / segments);

  const SolverSettings settings{options_.max_iterations, options_.lbfgs_memory,
                                options_.gradient_tolerance};
  const auto finish = [&](PlanResult out) {
    out.stats.iterations = result.stats.iterations;
    return out;
  };

  Rebound rebound(surroundings.size(), astar_rebound(problem, surroundings, options_),
                  centre_region(problem.bounds, problem.radius));
  // Doubled on each re-allocation: the stretched spline starts within its limits, but the
  // optimiser trades a small excess against the other terms again unless the excess costs more.
  double feasibility_weight = options_.weights.feasibility;
  for (int allocation = 0;; ++allocation) {
    const double delta_t = duration / segments;
    set_start_points(from, delta_t, q);
    SplineCost cost = spline_cost(basis, delta_t, t0, target, surroundings, options_);
    rebound.update(q, cost);

    CostWeights weights = options_.weights;
    weights.feasibility = feasibility_weight;
    LimitRatios ratios;
    for (int restart = 0;; ++restart) {
      const SolveSummary summary = minimise_free_points(cost, weights, end, q, settings);
      result.stats.iterations += summary.iterations;
      if (!summary.usable)
        return finish(failure(PlanStatus::infeasible, "L-BFGS found no usable point"));
      if (deadline.expired())
        return finish(failure(PlanStatus::timeout, "the deadline expired during the optimisation"));
      ratios = limit_ratios(cost, q);
      if (!ratios.within(options_.feasibility_tolerance)) break;

      const Trajectory candidate = planners::to_trajectory(q, basis, t0, delta_t);
      const std::optional<std::string> collision =
          first_collision(candidate, surroundings, options_.check_step);
      if (!collision) {
        result.status = PlanStatus::exact;
        result.trajectory = with_yaw(candidate, from.yaw);
        return finish(result);
      }
      if (restart == options_.max_collision_restarts)
        return finish(failure(PlanStatus::infeasible, "the plan touches " + *collision + " after " +
                                                          std::to_string(restart) +
                                                          " collision restarts"));
      rebound.update(q, cost);
      weights.collision *= 2.0;
    }
    if (allocation == options_.max_reallocations)
      return finish(failure(PlanStatus::infeasible,
                            "the plan breaks a limit (velocity ratio " +
                                std::to_string(ratios.velocity) + ", acceleration ratio " +
                                std::to_string(ratios.acceleration) + ") after " +
                                std::to_string(allocation) + " time re-allocations"));
    duration *= ratios.stretch();
    feasibility_weight *= 2.0;
  }
}

PlanResult EgoReplanner::evade(const PlanningProblem& problem, const TrajectoryPoint& from,
                               PlanResult failed, const Deadline& deadline) const {
  const std::vector<Forecast> newest =
      planners::capped_uncertainty(problem.obstacles, options_.evasion_uncertainty_cap);
  const double horizon = planners::forecast_horizon(newest, from.time);
  if (!(horizon > 0.0)) return failed;  // no forecast reaches past the start: nothing to evade

  planners::EvasionProblem evasion;
  evasion.radius = problem.radius;
  evasion.limits.max_axis_velocity = Vec3::Constant(options_.max_vel);
  evasion.limits.max_axis_acceleration = Vec3::Constant(options_.max_acc);
  const std::optional<Eigen::AlignedBox3d> room = centre_region(problem.bounds, problem.radius);
  if (room && room->contains(from.position)) evasion.room = room;
  evasion.obstacles = &newest;
  evasion.region = [inflation = options_.uncertainty_inflation](const Forecast& f, double t) {
    return AxisAlignedBox{f.mean_at(t),
                          f.half_extent + (inflation == UncertaintyInflation::axes
                                               ? f.inflation_half_widths_at(t)
                                               : Vec3::Constant(f.inflation_radius_at(t)))};
  };
  evasion.static_boxes = &problem.static_boxes;
  for (const SharedTrajectory& other : problem.others) evasion.others.push_back(&other);
  evasion.horizon = horizon;
  evasion.step = std::max(options_.check_step, 0.02);

  const std::optional<planners::Fallback> fallback =
      planners::evasion_instead_of(problem.committed.after(from.time), from, evasion, deadline);
  if (!fallback) return failed;
  return planners::evasion_plan(failed, *fallback);
}

Validation EgoReplanner::validate(const PlanningProblem& problem, const Trajectory& candidate,
                                  const std::vector<SharedTrajectory>& arrived) const {
  Surroundings newcomers(problem.radius, options_.uncertainty_inflation);
  newcomers.add_agents(arrived, options_.swarm_clearance);
  const std::optional<std::string> collision =
      first_collision(candidate, newcomers, options_.check_step);
  if (!collision) return {};
  return {false, "the candidate touches " + *collision};
}

}  // namespace foresight::ego
