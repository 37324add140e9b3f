// RunMetricsRecorder: computes one run's metrics with the paper's definitions (docs/benchmarks.md)
// from the true motion of agents and obstacles.
//
// Collision detection is exact in space (sphere against box) and refined in time: an interval
// whose end-point clearances could hide a contact, given how far agent and obstacle can move in it,
// is subdivided until the relative motion per sub-interval is below 1 mm, so a fast obstacle never
// passes through the agent between two simulation steps unnoticed.
#pragma once

#include <string>
#include <vector>

#include "foresight/forecast.hpp"
#include "foresight/ground_truth.hpp"
#include "foresight/run_metrics.hpp"
#include "foresight/trajectory.hpp"

namespace foresight {

struct AgentMetricsSetup {
  std::string name;
  double radius = 0.15;
  Vec3 goal = Vec3::Zero();
  double goal_tolerance = 0.15;  ///< m: the goal is reached when the centre is this close to it
};

class RunMetricsRecorder {
 public:
  RunMetricsRecorder(std::vector<AgentMetricsSetup> agents, std::vector<double> lookaheads,
                     double start_time);

  /// Accounts for [t0, t1]: agents move along `motions` (each valid over the interval), obstacles
  /// as `world` says (nullptr: no obstacle truth, e.g. replay).
  void record_interval(double t0, double t1, const std::vector<Trajectory>& motions,
                       const GroundTruth* world);

  /// Forecast error against truth at each look-ahead the forecast's horizon reaches.
  void record_forecasts(const std::vector<Forecast>& forecasts, const GroundTruth& world);

  /// One replan of `agent`: the latency charged on the run clock, the wall time spent, and whether
  /// it ended in a commit.
  void record_replan(AgentIndex agent, double charged_latency, double compute_seconds, bool committed);

  bool reached_goal(AgentIndex agent) const;
  bool all_reached_goal() const;

  RunMetrics finish(double end_time, bool timed_out, const TrackingCounts& tracking,
                    std::uint64_t seed) const;
};

}  // namespace foresight
