// Planner: turns the agent's state, its goal and what it knows of obstacles and other agents into a
// candidate trajectory.
//
// The host calls plan() at each replan. Expected failures are statuses, not exceptions (OMPL's
// PlannerStatus): a planner that cannot find a safe trajectory returns infeasible or timeout, and
// the agent keeps flying its committed trajectory, which always ends at rest.
//
// Commit is two-phase, so that MADER's check/recheck and RMADER's delay check are the planner's
// decision over the host's protocol:
//   1. plan(problem, deadline)             -> candidate (status exact or approximate)
//   2. the host publishes the candidate as not committed, delivers the other agents' trajectories
//      that arrived while planning, and asks validate(problem, candidate, arrived)
//   3. only if validate accepts, and the candidate starts at or after problem.earliest_start on the
//      committed trajectory (position, velocity and acceleration continuous), does the host commit
//      it and broadcast it as committed. The host never commits an unvalidated candidate.
// A plan may ask for RMADER's delay check (PlanResult::delay_check): between steps 2 and 3 the
// host keeps flying the committed trajectory for the check's duration and calls validate() again
// at each of its instants, with everything that arrived so far; any rejection discards the
// candidate, which must then start no earlier than earliest_start + the duration.
#pragma once

#include <string>
#include <vector>

#include "foresight/agent_state.hpp"
#include "foresight/deadline.hpp"
#include "foresight/forecast.hpp"
#include "foresight/geometry.hpp"
#include "foresight/plugin.hpp"
#include "foresight/trajectory.hpp"

namespace foresight {

enum class PlanStatus {
  exact,          ///< reaches the goal (or its sub-goal) and satisfies every constraint
  approximate,    ///< safe and feasible but stops short of what was asked
  infeasible,     ///< no safe trajectory found
  timeout,        ///< the deadline passed before a safe trajectory was found
  invalid_input,  ///< the problem itself is malformed (e.g. goal not finite)
  crash,          ///< the planner failed internally; set by the host when a plugin throws
};

inline const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::exact:
      return "exact";
    case PlanStatus::approximate:
      return "approximate";
    case PlanStatus::infeasible:
      return "infeasible";
    case PlanStatus::timeout:
      return "timeout";
    case PlanStatus::invalid_input:
      return "invalid_input";
    case PlanStatus::crash:
      return "crash";
  }
  return "?";
}

inline bool has_solution(PlanStatus status) {
  return status == PlanStatus::exact || status == PlanStatus::approximate;
}

/// Another agent's trajectory as this agent received it over the comm bus.
struct SharedTrajectory {
  AgentIndex agent = 0;
  double radius = 0.0;
  Trajectory trajectory;
  bool committed = false;  ///< false: a candidate the sender may still abandon (RMADER)
  double sent_time = 0.0;
  double received_time = 0.0;
};

struct PlanningProblem {
  AgentIndex agent = 0;
  double now = 0.0;
  /// The candidate must start at or after this time, on the committed trajectory: the host
  /// commits the result no earlier (now + the planning latency the host charges).
  double earliest_start = 0.0;
  AgentState state;
  Trajectory committed;  ///< from about `now` on; ends at rest
  Vec3 goal = Vec3::Zero();
  double radius = 0.0;  ///< the agent's own sphere
  std::vector<Forecast> obstacles;
  std::vector<SharedTrajectory> others;  ///< latest trajectory of each other agent
  std::vector<AxisAlignedBox> static_boxes;
};

struct PlanPhase {
  std::string name;
  double seconds = 0.0;
};

struct PlanStats {
  int iterations = 0;
  std::vector<PlanPhase> phases;  ///< wall time per phase, as the planner measured it
};

/// RMADER's delay check as a plan asks for it. After publishing the candidate as not committed
/// (and its first validate()), the host keeps flying the committed trajectory for `duration` s and
/// calls validate() at `rechecks` evenly spaced instants over it, the last at its end (each rounded
/// up to the host's step). A candidate discarded during its check is not retracted (as in
/// RMADER): receivers keep it until the agent's next committed message. Zero duration: no delay
/// check (MADER's single validate()).
struct DelayCheck {
  double duration = 0.0;  ///< s, finite and >= 0
  int rechecks = 0;       ///< >= 1 when duration > 0
};

struct PlanResult {
  PlanStatus status = PlanStatus::infeasible;
  Trajectory trajectory;  ///< the candidate, when has_solution(status)
  PlanStats stats;
  std::string message;  ///< why, for failures
  DelayCheck delay_check;
};

struct Validation {
  bool accepted = true;
  std::string reason;  ///< why not, when rejected
};

class Planner : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::planner;
  PluginKind kind() const final { return kKind; }
  virtual PlanResult plan(const PlanningProblem& problem, const Deadline& deadline) = 0;
  /// Phase two of the commit; `arrived` holds the trajectories received since plan() began: at the
  /// publication instant those received while planning, at each delay-check instant (if the plan
  /// asked for one) also those received since, in order.
  virtual Validation validate(const PlanningProblem& problem, const Trajectory& candidate,
                              const std::vector<SharedTrajectory>& arrived) {
    (void)problem;
    (void)candidate;
    (void)arrived;
    return {};
  }
};

}  // namespace foresight
