// Planner: turns the agent's state, its goal and what it knows of obstacles and other agents into a
// candidate trajectory.
//
// The host calls plan() at each replan. Expected failures are statuses, not exceptions (OMPL's
// PlannerStatus): a planner that cannot find a safe trajectory returns infeasible or timeout, and
// one given a malformed problem (goal or earliest_start not finite, no committed trajectory; a
// negative radius, an empty forecast or agent trajectory where it uses them) returns invalid_input
// with a message naming what is wrong. The agent then keeps flying its committed trajectory, which
// always ends at rest. An exception from plan() is a bug: the host records the replan as `crash`.
//
// Commit is two-phase, so that MADER's check/recheck and RMADER's delay check are the planner's
// decision over the host's protocol:
//   1. plan(problem, deadline)             -> candidate (status exact or approximate)
//   2. the host publishes the candidate as not committed, delivers the other agents' trajectories
//      that arrived while planning, and asks validate(problem, candidate, arrived)
//   3. only if validate accepts does the host commit the candidate and broadcast it as committed,
//      and only if it passes the host's commit check (commit_check.hpp, the same function a
//      planner's tests can call). The host never commits an unvalidated candidate.
//
// The contract a candidate must keep (commit_refusal() says which part it broke):
//   - it starts no earlier than problem.earliest_start: the host commits the result then (now +
//     the planning latency it charges, on its step grid), and the past cannot change;
//   - at its start it continues problem.committed in position, velocity and acceleration (to
//     1e-6 m, 1e-6 m/s, 1e-5 m/s^2): start from problem.committed.at(t0) for the t0 you choose;
//   - it is continuous in position, velocity and acceleration across its own pieces;
//   - it ends at rest (zero velocity and acceleration), so that the agent can always keep it when
//     every later plan fails. minimum_jerk.hpp gives flights and stops to rest within limits.
// A refused candidate counts as a failed replan, with the reason in the run's report.
//
// The delay check rule: a plan may ask for RMADER's delay check (PlanResult::delay_check). Between
// steps 2 and 3 the host keeps flying the committed trajectory for the check's duration and calls
// validate() again at each of its instants, with everything that arrived so far; any rejection
// discards the candidate. The candidate is committed at the end of the check, so it must start no
// earlier than earliest_start + the duration (earliest_commit() in commit_check.hpp), which the
// host rounds up to its step: ask for a whole number of steps, or start a little later.
//
// State between plan() and validate(): the host passes validate() the candidate that the plan()
// just before it returned, unchanged, and the same problem; plan() is not called again until the
// candidate is committed or discarded. A planner may keep state across the calls (what it has
// learned of the other agents, as RMADER's store of received trajectories; a cache of its own
// representation of a candidate), but validate() must judge the candidate it is given: its
// verdict on a candidate may not depend on which plan() came last. Threads: see plugin.hpp's end.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foresight/agent_state.hpp"
#include "foresight/deadline.hpp"
#include "foresight/forecast.hpp"
#include "foresight/geometry.hpp"
#include "foresight/plugin.hpp"
#include "foresight/trajectory.hpp"
#include "foresight/world_bounds.hpp"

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
  /// Where the agent's sphere must stay (world.bounds: the floor, a box); a plan that leaves them
  /// fails the run. centre_region() in world_bounds.hpp gives the box for the agent's centre.
  WorldBounds bounds;
};

struct PlanStats {
  int iterations = 0;  ///< the planner's own measure of the work done (expansions, evaluations)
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

/// The geometry a planner used to show its candidate safe, for the outputs (the run log, the
/// viewer's hulls layer): optional, and empty unless the planner was asked to record it (mader's
/// and rmader's record_geometry). Nothing in the host reads it; it is there so that a user can see
/// why a plan passes where it does.
///
/// A hull is the set of points whose convex hull holds the candidate's positions over one
/// collision interval [start, end] (for MADER's splines, the MINVO or Bezier vertices of the
/// interval's piece). A separating plane is the one the planner kept between that hull and an
/// obstacle's (or another agent's, or a static box's) inflated hull of the same interval, as a
/// unit normal n and offset d: n . x + d < 0 on the agent's side, > 0 on the other's.
struct PlanHull {
  double start = 0.0;  ///< s: the interval's start
  double end = 0.0;    ///< s: its end
  std::vector<Vec3> vertices;
};

/// What a separating plane keeps the agent's hull from.
enum class SeparatedFrom { obstacle, agent, static_box };

inline const char* to_string(SeparatedFrom from) {
  switch (from) {
    case SeparatedFrom::obstacle:
      return "obstacle";
    case SeparatedFrom::agent:
      return "agent";
    case SeparatedFrom::static_box:
      return "static_box";
  }
  return "?";
}

struct SeparatingPlane {
  int hull = 0;  ///< index into PlanGeometry::hulls: the interval and the agent's side
  SeparatedFrom from = SeparatedFrom::obstacle;
  /// The obstacle's id, the other agent's index or the static box's index in the problem.
  std::int64_t id = 0;
  Vec3 normal = Vec3::UnitX();  ///< unit length
  double offset = 0.0;          ///< d: normal . x + d < 0 on the agent's side
};

struct PlanGeometry {
  std::vector<PlanHull> hulls;
  std::vector<SeparatingPlane> planes;
  bool empty() const { return hulls.empty() && planes.empty(); }
};

struct PlanResult {
  PlanStatus status = PlanStatus::infeasible;
  Trajectory trajectory;  ///< the candidate, when has_solution(status)
  PlanStats stats;
  std::string message;  ///< why, for failures
  DelayCheck delay_check;
  PlanGeometry geometry;  ///< optional: empty unless the planner records it (see PlanGeometry)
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
  /// Phase two of the commit, judging `candidate` (see the file comment); `arrived` holds the
  /// trajectories received since plan() began: at the publication instant those received while
  /// planning, at each delay-check instant (if the plan asked for one) also those received since,
  /// in order. The default accepts every candidate (a planner that ignores other agents).
  virtual Validation validate(const PlanningProblem& problem, const Trajectory& candidate,
                              const std::vector<SharedTrajectory>& arrived) {
    (void)problem;
    (void)candidate;
    (void)arrived;
    return {};
  }
};

}  // namespace foresight
