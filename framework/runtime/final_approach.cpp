#include "runtime/final_approach.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "foresight/commit_check.hpp"
#include "foresight/geometry.hpp"
#include "foresight/minimum_jerk.hpp"
#include "foresight/world_bounds.hpp"

namespace foresight {
namespace {

std::string describe_point(const Vec3& p) {
  return fmt::format("({:.3f}, {:.3f}, {:.3f})", p.x(), p.y(), p.z());
}

/// Why the agent at `position` at time t touches something `problem` knows, or "".
std::string conflict_at(const Vec3& position, double t, const PlanningProblem& problem) {
  for (const Forecast& forecast : problem.obstacles) {
    if (forecast.size() == 0) continue;
    const AxisAlignedBox box{forecast.mean_at(t),
                             forecast.half_extent + forecast.inflation_half_widths_at(t)};
    if (sphere_intersects_box(position, problem.radius, box))
      return fmt::format("inside obstacle {}'s forecast box (grown by its 1-sigma half-widths)",
                         forecast.obstacle);
  }
  for (const SharedTrajectory& other : problem.others)
    if (!other.trajectory.empty() &&
        (other.trajectory.position(t) - position).norm() < problem.radius + other.radius)
      return fmt::format("within {:.3f} m of agent {}", problem.radius + other.radius, other.agent);
  for (std::size_t i = 0; i < problem.static_boxes.size(); ++i)
    if (sphere_intersects_box(position, problem.radius, problem.static_boxes[i]))
      return fmt::format("inside static box {}", i);
  if (!sphere_inside(problem.bounds, position, problem.radius)) return "outside the world's bounds";
  return {};
}

}  // namespace

std::string final_approach_conflict(const Trajectory& approach, const PlanningProblem& problem,
                                    double until, double check_step) {
  const double start = approach.start_time();
  const auto samples = static_cast<long>(std::ceil((until - start) / check_step - 1e-9));
  for (long k = 0; k <= samples; ++k) {
    const double t = std::min(until, start + static_cast<double>(k) * check_step);
    const Vec3 position = approach.position(t);
    const std::string conflict = conflict_at(position, t, problem);
    if (!conflict.empty())
      return fmt::format("at t = {:.3f} s the agent at {} would be {}", t, describe_point(position),
                         conflict);
  }
  return {};
}

FinalApproach plan_final_approach(const PlanningProblem& problem, const KinematicLimits& limits,
                                  double check_step) {
  FinalApproach result;
  const TrajectoryPoint from = problem.committed.at(problem.now);
  const std::optional<Trajectory> flight = flight_to_rest(from, problem.goal, limits);
  if (!flight) {
    result.refusal = fmt::format(
        "no approach from {} at {:.3f} m/s to the goal {} keeps within the limits",
        describe_point(from.position), from.velocity.norm(), describe_point(problem.goal));
    return result;
  }
  const Trajectory& approach = *flight;
  double until = approach.end_time();
  for (const Forecast& forecast : problem.obstacles) until = std::max(until, forecast.end_time());
  result.refusal = final_approach_conflict(approach, problem, until, check_step);
  if (result.refusal.empty())
    result.refusal = commit_refusal(problem.committed, approach, problem.now);
  if (result.refusal.empty()) result.trajectory = approach;
  return result;
}

}  // namespace foresight
