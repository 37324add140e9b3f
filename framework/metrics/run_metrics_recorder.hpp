// RunMetricsRecorder: computes one run's metrics with the paper's definitions (docs/benchmarks.md)
// from the true motion of agents and obstacles.
//
// Collision detection is exact in space (sphere against box) and refined in time: an interval
// whose end-point clearances could hide a contact, given how far agent and obstacle can move in it,
// is subdivided until the relative motion per sub-interval is below 1 mm, so a fast obstacle never
// passes through the agent between two simulation steps unnoticed (metrics/contact_scan.hpp).
//
// The recorder is also the referee: besides the moving obstacles (the GroundTruth of each interval)
// it knows the world's static boxes, which count as obstacles (collisions, time in collision and
// clearance; not the centre-to-centre separation, meaningless for a wall), and the world's bounds,
// a box the agents' spheres must stay in (a floor at least), whose exits it counts. An obstacle
// collision, an agent collision and a bounds exit each fail the agent.
//
// The recorder is fed contiguous intervals [t0, t1] from start_time on; collisions and separations
// count over everything recorded (also after an agent reached its goal and hovers there), the path
// length only until the goal.
//
// Cost per interval: every body (agent or moving obstacle) is evaluated once at each end of the
// interval, whatever the number of pairs it is in, and only the pairs that could touch or set a
// new closest approach are refined. Agent pairs are found by a sweep along x (agent_pairs.hpp),
// so a swarm of N agents costs O(N log N) plus its near pairs, not N^2 / 2 scans.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "foresight/forecast.hpp"
#include "foresight/geometry.hpp"
#include "foresight/ground_truth.hpp"
#include "foresight/run_metrics.hpp"
#include "foresight/trajectory.hpp"
#include "foresight/world_bounds.hpp"

namespace foresight {

/// What of the world does not move: static boxes and the bounds the agents' spheres must stay in
/// (a sphere touching a bound has left it, as touching an obstacle is a collision).
struct StaticWorld {
  std::vector<AxisAlignedBox> boxes;
  WorldBounds bounds;
};

struct AgentMetricsSetup {
  std::string name;
  double radius = 0.15;
  Vec3 goal = Vec3::Zero();
  double goal_tolerance = 0.15;  ///< m: the goal is reached when the centre is this close to it
};

class RunMetricsRecorder {
 public:
  /// Throws std::invalid_argument for no agents, a radius <= 0, a non-finite goal, a negative
  /// tolerance or look-ahead, a non-finite start time, a static box that is not finite and >= 0 in
  /// size, or bounds with a NaN or min above max (the message names the field).
  RunMetricsRecorder(std::vector<AgentMetricsSetup> agents, std::vector<double> lookaheads,
                     double start_time, StaticWorld static_world = {});

  /// Accounts for [t0, t1]: agents move along `motions` (each valid over the interval), obstacles
  /// as `world` says (nullptr: no obstacle truth, e.g. replay). t0 must be where the previous
  /// interval ended (start_time for the first), so no time is skipped or counted twice; throws
  /// std::invalid_argument otherwise, or for a motion count that is not the agent count.
  void record_interval(double t0, double t1, const std::vector<Trajectory>& motions,
                       const GroundTruth* world);

  /// Forecast error against truth at each look-ahead the forecast's horizon reaches. A forecast
  /// that cannot be scored (no grid, a step <= 0, an obstacle id the world does not know) is
  /// skipped and counted in unscored_forecasts().
  void record_forecasts(const std::vector<Forecast>& forecasts, const GroundTruth& world);

  /// One replan of `agent`: the latency charged on the run clock, the wall time and the planning
  /// thread's CPU time spent, and whether it ended in a commit.
  void record_replan(AgentIndex agent, double charged_latency, double compute_seconds,
                     double cpu_seconds, bool committed);

  bool reached_goal(AgentIndex agent) const;
  bool all_reached_goal() const;
  std::size_t unscored_forecasts() const { return unscored_forecasts_; }
  /// The boxes and bounds the referee holds the agents to.
  const StaticWorld& static_world() const { return static_world_; }

  RunMetrics finish(double end_time, bool timed_out, const TrackingCounts& tracking,
                    std::uint64_t seed) const;

 private:
  struct AgentRecord {
    AgentMetricsSetup setup;
    AgentMetrics metrics;
    double goal_time = 0.0;          ///< valid once metrics.reached_goal
    std::vector<char> touching;      ///< per obstacle index, at the end of the last interval
    std::vector<char> touching_box;  ///< per static box, the same
    bool outside = false;            ///< beyond the bounds at the end of the last interval
    std::vector<double> charged_latency;
    std::vector<double> compute_latency;
    std::vector<double> cpu_latency;
  };

  struct IntervalEnds;

  void record_goal_and_path(AgentRecord& agent, const Trajectory& motion, double t0, double t1);
  /// Contacts of agent `index` with the moving obstacles (those of `ends`) and the static boxes.
  void record_obstacles(std::size_t index, const IntervalEnds& ends);
  void record_bounds(AgentRecord& agent, const Trajectory& motion, double t0, double t1);
  /// Contacts and closest approaches between agents, over the pairs the sweep finds near.
  void record_agent_pairs(const IntervalEnds& ends);
  void record_agent_pair(std::size_t first, std::size_t second, const IntervalEnds& ends);
  std::size_t checked_agent(AgentIndex agent) const;

  std::vector<AgentRecord> agents_;
  /// Agent pairs (first < second) touching at the end of the last interval.
  std::set<std::pair<std::size_t, std::size_t>> touching_pairs_;
  StaticWorld static_world_;
  std::vector<double> lookaheads_;
  std::vector<double> squared_error_sums_;
  std::vector<std::size_t> error_samples_;
  std::vector<std::size_t> inside_1sigma_;  ///< per look-ahead: truths within 1 sigma
  std::vector<std::size_t> inside_2sigma_;
  std::size_t unscored_forecasts_ = 0;
  double start_time_;
  double recorded_until_;
};

}  // namespace foresight
