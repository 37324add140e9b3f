// Commit check: the host's half of the two-phase commit (planner.hpp), the conditions under which
// a validated candidate may replace the committed trajectory.
//
// The host runs exactly this function before it commits a candidate: one that fails it is
// refused, whatever the planner said, and the agent keeps its committed trajectory (which ends at
// rest). It is in the SDK so that a planner's tests, and the planner conformance suite, apply the
// host's own rule rather than a copy of it.
#pragma once

#include <cstdio>
#include <string>

#include "foresight/planner.hpp"
#include "foresight/trajectory.hpp"

namespace foresight {

struct CommitTolerances {
  double position = 1e-6;      ///< m
  double velocity = 1e-6;      ///< m/s
  double acceleration = 1e-5;  ///< m/s^2
  double time = 1e-9;          ///< s
};

namespace detail::commit_check {

template <typename... Args>
std::string format(const char* pattern, Args... args) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, args...);
  return text;
}

inline std::string jump_problem(const char* what, double jump, double tolerance, const char* unit) {
  if (jump <= tolerance) return {};
  return format("%s jumps by %.3g %s (tolerance %.1g)", what, jump, unit, tolerance);
}

}  // namespace detail::commit_check

/// Why `candidate` must not be spliced into `committed` when the result is ready at
/// `commit_time`, or an empty string when it may. The candidate must start no earlier than
/// commit_time (the past cannot change), continue the committed trajectory at its start in
/// position, velocity and acceleration, be continuous itself (position, velocity and acceleration
/// across its pieces' joins), and end at rest (zero velocity and acceleration).
inline std::string commit_refusal(const Trajectory& committed, const Trajectory& candidate,
                                  double commit_time, const CommitTolerances& tolerances = {}) {
  using detail::commit_check::format;
  using detail::commit_check::jump_problem;
  if (candidate.empty()) return "the candidate is empty";
  const double start = candidate.start_time();
  if (start < commit_time - tolerances.time)
    return format(
        "late: the candidate starts at t = %.4f s, before it could be committed at t = %.4f s",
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
    return format("does not end at rest: speed %.3g m/s and acceleration %.3g m/s^2 at its end",
                  end.velocity.norm(), end.acceleration.norm());
  return {};
}

/// The earliest time at which the host can commit `result` of `problem`: earliest_start, after the
/// delay check the plan asked for (if any). The host rounds each of the check's instants up to its
/// step, so a candidate that starts exactly here is refused as late unless the check's duration
/// is a whole number of steps; starting later is always safe.
inline double earliest_commit(const PlanningProblem& problem, const PlanResult& result) {
  return problem.earliest_start + result.delay_check.duration;
}

}  // namespace foresight
