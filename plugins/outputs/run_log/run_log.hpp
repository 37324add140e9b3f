// RunLog (plugin `run_log`): one run's record on disk, for analysis and plots.
//
// In context.output_directory (created if missing; empty means the current directory) it writes
//   run.csv       a long-format CSV of agent and obstacle truth, measurements, track estimates,
//                 forecasts, plans and their candidate trajectories (columns and records in
//                 run_log_rows.hpp), written as the run goes, in blocks;
//   summary.json  the run's metrics except compute latency (run_summary.hpp);
//   run_info.json what the run was: seed, pipeline file, agents, obstacle sizes (run_info.hpp);
//   timing.json   the compute latency of plan() per agent, wall and thread CPU time: the only
//                 output that is not a function of the config and the seed, kept apart so that
//                 the others are byte-identical for identical runs.
// run.csv is flushed and closed, and the JSON files written, in end_run; a run that stops before
// its end (abort_run) keeps every row written up to then, and its summary.json says
// `"completed": false` and why (`"failure"`). A failure to create, write or close a file throws
// std::runtime_error naming it; a file name with a folder part is refused at configure().
// truth_every thins the truth records (every N-th step; estimates, forecasts and plans are
// always written), `measurements` false leaves the measurement rows out; forecast_points `ends`
// keeps only the first and last grid point of each forecast; `candidates` selects the plans whose
// candidate trajectory is sampled (candidate_points samples) into `candidate` rows.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "buffered_file.hpp"
#include "foresight/configured.hpp"
#include "foresight/output.hpp"
#include "foresight/param_binding.hpp"
#include "run_info.hpp"

namespace foresight {

/// Which plans' candidate trajectories are written as candidate rows.
enum class CandidateRows { all, committed, none };

/// The parameters, as run_log_parameters() declares them; the initialisers are their defaults.
struct RunLogOptions {
  std::string csv_file = "run.csv";
  std::string summary_file = "summary.json";
  std::string timing_file = "timing.json";
  std::string info_file = "run_info.json";
  std::int64_t truth_every = 1;
  bool forecast_ends_only = false;  ///< forecast_points: ends
  bool measurements = true;
  CandidateRows candidates = CandidateRows::all;
  std::int64_t candidate_points = 16;
};

ParamBinding<RunLogOptions> run_log_parameters();

class RunLog final : public Output {
 public:
  ParamSchema parameters() const override;
  /// Creates the output directory; throws ConfigurationError naming it when that fails.
  void configure(const Params& params, const PluginContext& context) override;
  void cleanup() override;

  void begin_run(const RunInfo& info) override;
  void on_step(const StepRecord& step) override;
  void on_forecasts(double time, AgentIndex agent, const std::vector<Forecast>& forecasts) override;
  void on_plan(const PlanRecord& plan) override;
  void end_run(const RunMetrics& metrics) override;
  void abort_run(const RunMetrics& metrics, const std::string& reason) override;

  std::string csv_path() const { return path_of(options_.csv_file); }
  std::string summary_path() const { return path_of(options_.summary_file); }
  std::string timing_path() const { return path_of(options_.timing_file); }
  std::string info_path() const { return path_of(options_.info_file); }

 private:
  std::string path_of(const std::string& name) const;
  const std::string& agent_name(AgentIndex agent) const;
  void write_json(const std::string& path, const std::string& text) const;
  void require_run(const char* call) const;
  void append_measurements(const std::vector<Measurement>& measurements);
  void append_estimates(const std::vector<TrackUpdate>& updates);

  Configured<std::string> directory_{"run_log"};
  RunLogOptions options_;

  RunInfo info_;
  std::int64_t step_index_ = 0;
  std::vector<detail::ObstacleSize> obstacle_sizes_;  ///< as the first step's truth listed them
  detail::BufferedFile csv_;
  std::string row_;  ///< reused for each row
};

}  // namespace foresight
