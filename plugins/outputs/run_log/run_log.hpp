// RunLog (plugin `run_log`): one run's record on disk, for analysis and plots.
//
// In context.output_directory (created if missing; empty means the current directory) it writes
//   run.csv       a long-format CSV of agent and obstacle truth, measurements, track estimates,
//                 forecasts and plans (columns and records in run_log_rows.hpp), written as the
//                 run goes, in blocks;
//   summary.json  the run's metrics except compute latency (run_summary.hpp);
//   timing.json   the compute latency of plan() per agent: the only output that is not a function
//                 of the config and the seed, kept apart so that the other two are byte-identical
//                 for identical runs.
// run.csv is flushed and closed, and the JSON files written, in end_run. A failure to create,
// write or close a file throws std::runtime_error naming it. truth_every thins the truth records
// (every N-th step; measurements, estimates, forecasts and plans are always written);
// forecast_points `ends` keeps only the first and last grid point of each forecast.
#pragma once

#include <cstdint>
#include <string>

#include "buffered_file.hpp"
#include "foresight/configured.hpp"
#include "foresight/output.hpp"

namespace foresight {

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

  std::string csv_path() const { return path_of(csv_name_); }
  std::string summary_path() const { return path_of(summary_name_); }
  std::string timing_path() const { return path_of(timing_name_); }

 private:
  std::string path_of(const std::string& name) const;
  const std::string& agent_name(AgentIndex agent) const;
  void write_json(const std::string& path, const std::string& text) const;
  void require_run(const char* call) const;

  Configured<std::string> directory_{"run_log"};
  std::string csv_name_ = "run.csv";
  std::string summary_name_ = "summary.json";
  std::string timing_name_ = "timing.json";
  std::int64_t truth_every_ = 1;
  bool forecast_ends_only_ = false;

  RunInfo info_;
  std::int64_t step_index_ = 0;
  detail::BufferedFile csv_;
  std::string row_;  ///< reused for each row
};

}  // namespace foresight
