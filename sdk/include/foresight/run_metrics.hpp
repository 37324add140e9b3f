// RunMetrics: what one run measured, with the paper's definitions (docs/benchmarks.md has them
// exactly). The host computes it; outputs receive it at the end of the run.
//
// Everything here is a function of the config and the seed, byte-for-byte reproducible, except
// `compute_latency` and `compute_cpu_latency`, the wall-clock and CPU time plan() took on this
// machine.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace foresight {

struct LatencySummary {
  std::size_t count = 0;
  double mean = 0.0;
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;

  /// The summary of `values` (NaN for none); median and p99 by nearest rank, as the host reports
  /// them, so that benchmarks and run metrics agree.
  static LatencySummary of(std::vector<double> values) {
    LatencySummary summary;
    summary.count = values.size();
    if (values.empty()) {
      summary.mean = summary.median = summary.p99 = summary.max =
          std::numeric_limits<double>::quiet_NaN();
      return summary;
    }
    double sum = 0.0;
    for (double v : values) sum += v;
    summary.mean = sum / static_cast<double>(values.size());
    std::sort(values.begin(), values.end());
    summary.median = nearest_rank(values, 50);
    summary.p99 = nearest_rank(values, 99);
    summary.max = values.back();
    return summary;
  }

  /// The smallest value of `sorted` with at least percent % of the values at or below it, i.e.
  /// sorted[ceil(n * percent / 100) - 1].
  static double nearest_rank(const std::vector<double>& sorted, std::size_t percent) {
    const std::size_t rank = std::max<std::size_t>(1, (sorted.size() * percent + 99) / 100);
    return sorted[rank - 1];
  }
};

struct AgentMetrics {
  std::string name;
  bool reached_goal = false;
  bool success = false;  ///< reached the goal with no obstacle or agent collision nor bounds exit
  double navigation_duration = std::numeric_limits<double>::quiet_NaN();  ///< s, start to goal
  double path_length = 0.0;                                               ///< m, until the goal
  double mean_velocity = std::numeric_limits<double>::quiet_NaN();  ///< path_length / duration
  double min_obstacle_separation =
      std::numeric_limits<double>::infinity();  ///< centre to centre, m
  double min_obstacle_clearance =
      std::numeric_limits<double>::infinity();  ///< surface to surface, m
  double time_in_collision = 0.0;               ///< s in contact with any obstacle
  /// distinct contacts with moving obstacles and static boxes (an obstacle touching once = 1)
  int obstacle_collisions = 0;
  double min_agent_separation = std::numeric_limits<double>::infinity();  ///< centre to centre, m
  int agent_collisions = 0;
  int bounds_exits = 0;     ///< times the agent's sphere left the world's bounds (the floor, a box)
  int replans = 0;          ///< plan() calls
  int replan_failures = 0;  ///< plans without a solution, late, rejected or discontinuous
  int commits = 0;
  LatencySummary replan_latency;       ///< s, as charged on the run's clock (fixed or measured)
  LatencySummary compute_latency;      ///< s of wall time inside plan(); machine-dependent
  LatencySummary compute_cpu_latency;  ///< s of the planning thread's CPU time inside plan()
};

/// Forecast error against truth at fixed look-ahead times, over every forecast made in the run.
/// Coverage is the share of forecasts whose truth lies inside the forecast's 1- or 2-sigma
/// ellipsoid (Mahalanobis distance of the error under the forecast covariance at most 1 or 2): a
/// calibrated 3D Gaussian forecast covers 19.9% and 73.9% (chi-square with 3 degrees of freedom at
/// 1 and 4). A forecast with a singular covariance covers the truth only where it is exact.
struct ForecastAccuracy {
  std::vector<double> lookahead;        ///< s after the forecast's start
  std::vector<double> rmse;             ///< m, position RMSE at each look-ahead (NaN: no samples)
  std::vector<double> coverage_1sigma;  ///< share in [0, 1] at each look-ahead (NaN: no samples)
  std::vector<double> coverage_2sigma;
  std::vector<std::size_t> samples;  ///< forecasts whose horizon reached that look-ahead
  std::size_t unscored = 0;  ///< forecasts with no truth to compare to (unknown obstacle, empty)
};

struct TrackingCounts {
  // Summed over agents: a measurement inside two agents' perception ranges counts for each.
  std::size_t measurements = 0;  ///< measurements that passed an agent's perception gate
  std::size_t accepted = 0;
  std::size_t reinitialised = 0;
  std::size_t rejected_invalid = 0;
  std::size_t rejected_outlier = 0;
  std::size_t rejected_out_of_order = 0;
  std::size_t tracks_created = 0;
  std::size_t tracks_dropped = 0;
};

struct RunMetrics {
  std::uint64_t seed = 0;
  double duration = 0.0;   ///< s of run time simulated (or flown)
  bool success = false;    ///< every agent succeeded
  bool timed_out = false;  ///< the run hit its time limit before every agent reached its goal
  std::vector<AgentMetrics> agents;
  ForecastAccuracy forecast;
  TrackingCounts tracking;
};

}  // namespace foresight
