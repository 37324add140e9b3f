// BenchSummary: the bench's runs reduced to the paper's tables.
//
// A cell is one (sweep point, motion, noise, algorithm, speed). Its success rate counts every run
// of the cell that was recorded, so a run that crashed, overran or stopped with an error counts as
// a failure; the other metrics are means over the cell's completed runs (docs/benchmarks.md,
// "Bench metrics"). A pair (A, B) is compared on the seeds where both were recorded: the paired
// difference in success and McNemar's exact test, per cell of the pair and over the whole bench.
//
// Seeds are meant to be samples: when two seeds of a cell's runs were given the same world and
// sensing (equal input digests, runtime/input_digest.hpp), they are one sample counted twice, and
// the summary warns.
#pragma once

#include <string>
#include <vector>

#include "bench/bench_plan.hpp"
#include "bench/run_record.hpp"
#include "bench/statistics.hpp"

namespace foresight {

struct CellSummary {
  std::string motion, noise, algorithm;
  double speed = 0.0;
  std::vector<std::string> sweep;  ///< the sweep point's values (empty without a sweep)
  int runs = 0;                    ///< recorded runs (any status)
  int completed = 0;               ///< of which completed
  int successes = 0;
  int crashed = 0, overran = 0, errors = 0;
  double success_rate = 0.0;             ///< successes / runs (NaN for no runs)
  Interval success_interval;             ///< 95% Wilson
  double min_obstacle_separation = 0.0;  ///< m, mean of the runs' minima (runs with obstacles)
  double time_in_collision = 0.0;        ///< s, mean
  double navigation_duration = 0.0;      ///< s, mean over runs that reached the goal
  double mean_velocity = 0.0;            ///< m/s, the same
  double collisions_per_10_runs = 0.0;   ///< obstacle and agent collisions, 10 x total / completed
  double replan_failures = 0.0;          ///< mean per completed run
  /// share of the completed runs in which no two agents touched (NaN for none completed)
  double agent_collision_free_rate = 0.0;
  // The referee's three counts apart, 10 x total / completed runs.
  double obstacle_collisions_per_10_runs = 0.0;
  double agent_collisions_per_10_runs = 0.0;
  double bounds_exits_per_10_runs = 0.0;
  // Completed runs with each cause of failure (a run may have several) and without arrival.
  int runs_with_obstacle_collision = 0;
  int runs_with_agent_collision = 0;
  int runs_with_bounds_exit = 0;
  int runs_not_arrived = 0;
};

struct PairComparison {
  std::string a, b;
  std::string scope;  ///< "motion / noise / speed", or "all" for the whole bench
  int paired_seeds = 0;
  int a_successes = 0, b_successes = 0;
  int only_a = 0, only_b = 0;
  double difference = 0.0;  ///< (a_successes - b_successes) / paired_seeds
  double p_value = 1.0;     ///< McNemar, exact, two-sided
  double navigation_change =
      0.0;  ///< mean navigation duration of A over B's, minus 1 (NaN if either has none)
};

/// How often the truth lay inside the forecasts' 1- and 2-sigma ellipsoids at one look-ahead: the
/// mean of the completed runs' shares (ForecastAccuracy), over the runs that scored a forecast
/// there. A calibrated forecast covers 19.9% and 73.9%.
struct CoverageAt {
  double lookahead = 0.0;  ///< s
  double one_sigma = 0.0, two_sigma = 0.0;
  int runs = 0;
};

struct AlgorithmTotal {
  std::string algorithm;
  int runs = 0, successes = 0;
  double success_rate = 0.0;
  double navigation_duration = 0.0;  ///< s, mean over runs that reached the goal
  std::vector<CoverageAt> coverage;  ///< per look-ahead, ascending
};

struct BenchSummary {
  BenchAxes axes;
  std::uint64_t expected_runs = 0;  ///< the bench's whole grid
  std::uint64_t recorded_runs = 0;
  std::vector<CellSummary> cells;  ///< every cell of the grid, in axes order
  std::vector<AlgorithmTotal> totals;
  std::vector<PairComparison> pairs;  ///< per pair: "all" first, then each cell
  std::vector<RunRecord> unfinished;  ///< runs that did not complete
  /// Fake replicates: seeds of one (sweep point, motion, noise, speed) whose runs were given the
  /// same world and sensing, one line per group.
  std::vector<std::string> warnings;
};

/// Records are matched to the grid by their key; a record outside the grid is an error
/// (BenchError naming it).
BenchSummary summarise_bench(const BenchAxes& axes, const std::vector<RunRecord>& records);

/// summary.csv: one row per cell (docs/benchmarks.md lists the columns).
std::string summary_csv(const BenchSummary& summary);
/// pairs.csv: one row per pair comparison.
std::string pairs_csv(const BenchSummary& summary);
/// summary.md: the paper's Table 1 layout (motion x method rows, a column per speed for each
/// metric) per noise setting, the Wilson intervals, the totals, the forecasts' coverage, the
/// pairs, the unfinished runs.
std::string summary_markdown(const BenchSummary& summary);

}  // namespace foresight
