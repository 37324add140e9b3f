// The host's half of the two-phase commit: the conditions under which a validated candidate may
// replace the committed trajectory. A candidate that breaks one is refused and the agent keeps its
// committed trajectory (which ends at rest), whatever the planner said.
#pragma once

#include <string>

#include "foresight/trajectory.hpp"

namespace foresight {

struct CommitTolerances {
  double position = 1e-6;      ///< m
  double velocity = 1e-6;      ///< m/s
  double acceleration = 1e-5;  ///< m/s^2
  double time = 1e-9;          ///< s
};

/// Why `candidate` must not be spliced into `committed` when the result is ready at
/// `commit_time`, or an empty string when it may. The candidate must start no earlier than
/// commit_time (the past cannot change), continue the committed trajectory at its start in
/// position, velocity and acceleration, be continuous itself, and end at rest.
std::string commit_refusal(const Trajectory& committed, const Trajectory& candidate,
                           double commit_time, const CommitTolerances& tolerances = {});

}  // namespace foresight
