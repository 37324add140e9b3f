#include "runtime/commit_check.hpp"

#include <fmt/format.h>

namespace foresight {
namespace {

std::string jump_problem(const char* what, double jump, double tolerance, const char* unit) {
  if (jump <= tolerance) return {};
  return fmt::format("{} jumps by {:.3g} {} (tolerance {:.1g})", what, jump, unit, tolerance);
}

}  // namespace

std::string commit_refusal(const Trajectory& committed, const Trajectory& candidate,
                           double commit_time, const CommitTolerances& tolerances) {
  if (candidate.empty()) return "the candidate is empty";
  const double start = candidate.start_time();
  if (start < commit_time - tolerances.time)
    return fmt::format(
        "late: the candidate starts at t = {:.4f} s, before it could be committed at t = {:.4f} s",
        start, commit_time);
  const TrajectoryPoint from = committed.at(start);
  const TrajectoryPoint to = candidate.at(start);
  for (const std::string& problem :
       {jump_problem("position at the candidate's start", (to.position - from.position).norm(),
                     tolerances.position, "m"),
        jump_problem("velocity at the candidate's start", (to.velocity - from.velocity).norm(),
                     tolerances.velocity, "m/s"),
        jump_problem("acceleration at the candidate's start",
                     (to.acceleration - from.acceleration).norm(), tolerances.acceleration,
                     "m/s^2"),
        jump_problem("position between the candidate's pieces", candidate.largest_jump(0),
                     tolerances.position, "m"),
        jump_problem("velocity between the candidate's pieces", candidate.largest_jump(1),
                     tolerances.velocity, "m/s"),
        jump_problem("acceleration between the candidate's pieces", candidate.largest_jump(2),
                     tolerances.acceleration, "m/s^2")})
    if (!problem.empty()) return "discontinuous: " + problem;
  const TrajectoryPoint end = candidate.at(candidate.end_time());
  if (end.velocity.norm() > tolerances.velocity ||
      end.acceleration.norm() > tolerances.acceleration)
    return fmt::format(
        "does not end at rest: speed {:.3g} m/s and acceleration {:.3g} m/s^2 at its end",
        end.velocity.norm(), end.acceleration.norm());
  return {};
}

}  // namespace foresight
