// RunRecord: what the bench keeps of one run: which run it was, how it ended, the run's metrics
// folded over its agents, and the machine-dependent timings kept apart.
//
// A run ends in one of four ways. `completed`: the pipeline ran to its end (whether or not the
// agents succeeded); `error`: the run stopped with an exception (a plugin or the world failed;
// the detail says which); `crashed`: the run's process died (a signal or an exit without a result);
// `overran`: it took longer than the bench's run_time_limit of wall time and was stopped. Only
// completed runs have metrics; every other run still counts, as a failure, in the success rates.
//
// Several agents fold as: success and reached_goal of every agent; collisions, bounds exits,
// replans, failures, commits and time in collision summed; separations and clearances the minimum;
// navigation duration, path length and mean velocity the mean over the agents that reached their
// goal (NaN if none did); charged replan latency the largest median and p99. runs.csv gets every
// field but the timings; timing.csv gets the timings (docs/benchmarks.md has the columns).
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "foresight/run_metrics.hpp"

namespace foresight {

enum class RunStatus { completed, error, crashed, overran };

const char* run_status_name(RunStatus status);

struct RunOutcome {
  int agents = 0;
  bool success = false;
  bool reached_goal = false;
  bool timed_out = false;  ///< hit the pipeline's max_duration of simulated time
  double duration = 0.0;
  double navigation_duration = 0.0;
  double path_length = 0.0;
  double mean_velocity = 0.0;
  double min_obstacle_separation = 0.0;
  double min_obstacle_clearance = 0.0;
  double time_in_collision = 0.0;
  int obstacle_collisions = 0;
  double min_agent_separation = 0.0;
  int agent_collisions = 0;
  int bounds_exits = 0;
  int replans = 0;
  int replan_failures = 0;
  int commits = 0;
  double replan_latency_median = 0.0;
  double replan_latency_p99 = 0.0;
  std::vector<double> forecast_lookahead;        ///< s
  std::vector<double> forecast_rmse;             ///< m, at each look-ahead
  std::vector<double> forecast_coverage_1sigma;  ///< share of truths within 1 sigma, at each
  std::vector<double> forecast_coverage_2sigma;  ///< within 2 sigma
};

struct RunTiming {
  double wall_seconds = 0.0;            ///< the whole run, as the bench measured it
  double cpu_seconds = 0.0;             ///< CPU time of the run's process, every thread of it
  int threads = 1;                      ///< planning threads the run had
  double compute_latency_median = 0.0;  ///< s inside plan(), largest over the agents
  double compute_latency_p99 = 0.0;
  double compute_latency_max = 0.0;
  double cpu_latency_median = 0.0;  ///< s of the planning thread's CPU time in plan(), the same
  double cpu_latency_p99 = 0.0;
  double cpu_latency_max = 0.0;
};

struct RunRecord {
  std::string algorithm;
  std::string motion;
  double speed = 0.0;
  std::string noise;
  std::uint64_t seed = 0;
  std::vector<std::string> sweep;  ///< the sweep point's values, in the bench's key order
  RunStatus status = RunStatus::completed;
  std::string detail;  ///< why a run did not complete; empty for completed runs
  /// runtime/input_digest.hpp, in hex: equal for two seeds that gave the run the same world and
  /// sensing; empty when the run did not complete
  std::string input_digest;
  RunOutcome outcome;  ///< meaningful for completed runs only
  RunTiming timing;
};

/// Folds `metrics` over its agents (see the file comment).
RunOutcome fold_run_metrics(const RunMetrics& metrics);
/// The machine-dependent part of `metrics`, with the run's wall time.
RunTiming run_timing(const RunMetrics& metrics, double wall_seconds, double cpu_seconds,
                     int threads);

/// One JSON object, on one line (the journal's format). Non-finite numbers are written as the
/// strings "nan", "inf" and "-inf", which JSON numbers cannot hold.
std::string to_json_line(const RunRecord& record);
/// The inverse; throws std::runtime_error naming what is missing or malformed.
RunRecord record_from_json_line(const std::string& line);

/// runs.csv: the header for these forecast look-aheads and swept keys (a column each, after the
/// seed), and a record's row (status and detail included; a run that did not complete has empty
/// metric cells).
std::string runs_csv_header(const std::vector<double>& lookaheads,
                            const std::vector<std::string>& sweep_keys = {});
std::string runs_csv_row(const RunRecord& record, const std::vector<double>& lookaheads);
/// timing.csv: the key columns, status, and the timings.
std::string timing_csv_header(const std::vector<std::string>& sweep_keys = {});
std::string timing_csv_row(const RunRecord& record);

/// A CSV cell: quoted (with doubled quotes) when it holds a comma, a quote or a line break.
std::string csv_cell(const std::string& text);
/// A number as a CSV cell: the shortest text that reads back to the same double; nan, inf, -inf.
std::string csv_number(double value);

}  // namespace foresight
