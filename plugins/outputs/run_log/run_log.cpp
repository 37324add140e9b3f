#include "run_log.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "foresight/errors.hpp"
#include "run_log_rows.hpp"
#include "run_summary.hpp"

namespace foresight {

using detail::RunLogRow;

ParamSchema RunLog::parameters() const {
  return {
      ParamSpec::text("csv_file", "run.csv",
                      "the long-format CSV of the run, in the output directory"),
      ParamSpec::text("summary_file", "summary.json", "the run's metrics except compute latency"),
      ParamSpec::text("timing_file", "timing.json", "the compute latency of plan() per agent"),
      ParamSpec::integer("truth_every", 1, "write agent and obstacle truth every N-th step")
          .at_least(1),
      ParamSpec::text("forecast_points", "all",
                      "forecast grid points to write: all, or ends (the first and the last)")
          .one_of({"all", "ends"}),
  };
}

void RunLog::configure(const Params& params, const PluginContext& context) {
  csv_.discard();
  const std::string directory = context.output_directory.empty() ? "." : context.output_directory;
  directory_ = directory;
  csv_name_ = params.text("csv_file");
  summary_name_ = params.text("summary_file");
  timing_name_ = params.text("timing_file");
  truth_every_ = params.integer("truth_every");
  forecast_ends_only_ = params.text("forecast_points") == "ends";

  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory))
    throw ConfigurationError("run_log: cannot create the output directory " + directory +
                             (error ? ": " + error.message() : ": a file of that name exists"));
}

void RunLog::cleanup() { csv_.discard(); }

std::string RunLog::path_of(const std::string& name) const {
  return (std::filesystem::path(directory_.in("a file path")) / name).string();
}

void RunLog::require_run(const char* call) const {
  if (!csv_.is_open())
    throw std::logic_error(std::string("run_log: ") + call + " outside a run (before begin_run)");
}

const std::string& RunLog::agent_name(AgentIndex agent) const {
  if (agent < 0 || static_cast<std::size_t>(agent) >= info_.agents.size())
    throw std::invalid_argument("run_log: agent index " + std::to_string(agent) +
                                " is not one of the run's " + std::to_string(info_.agents.size()) +
                                " agents");
  return info_.agents[static_cast<std::size_t>(agent)].name;
}

void RunLog::begin_run(const RunInfo& info) {
  directory_.require("begin_run()");
  info_ = info;
  step_index_ = 0;
  csv_.open(csv_path());
  csv_.append(detail::kRunLogHeader);
}

void RunLog::on_step(const StepRecord& step) {
  require_run("on_step");
  row_.clear();
  if (step_index_ % truth_every_ == 0) {
    for (const AgentState& agent : step.agents) {
      RunLogRow row{"agent", step.time, agent_name(agent.agent)};
      row.position = &agent.position;
      row.velocity = &agent.velocity;
      append_row(row, row_);
    }
    for (const ObstacleTruth& obstacle : step.obstacles) {
      RunLogRow row{"obstacle", step.time};
      row.object = obstacle.id;
      row.position = &obstacle.position;
      row.velocity = &obstacle.velocity;
      append_row(row, row_);
    }
  }
  for (const Measurement& m : step.measurements) {
    RunLogRow row{"measurement", m.time};
    row.object = m.obstacle;
    row.position = &m.position;
    row.covariance = &m.covariance;
    append_row(row, row_);
  }
  for (const TrackUpdate& update : step.updates) {
    const Vec3 position = update.estimate.state.head<3>();
    const Vec3 velocity = update.estimate.state.tail<3>();
    const Mat3 covariance = update.estimate.covariance.topLeftCorner<3, 3>();
    const std::string outcome =
        fmt::format("{}:{}", to_string(update.outcome.result), update.outcome.nis);
    RunLogRow row{"estimate", update.time, agent_name(update.agent)};
    row.object = update.obstacle;
    row.position = &position;
    row.velocity = &velocity;
    row.covariance = &covariance;
    row.extra_text = outcome;
    append_row(row, row_);
  }
  csv_.append(row_);
  ++step_index_;
}

void RunLog::on_forecasts(double time, AgentIndex agent, const std::vector<Forecast>& forecasts) {
  (void)time;  // each forecast carries its own start time
  require_run("on_forecasts");
  const std::string& name = agent_name(agent);
  row_.clear();
  for (const Forecast& forecast : forecasts) {
    for (std::size_t k = 0; k < forecast.size(); ++k) {
      const bool is_end = k == 0 || k + 1 == forecast.size();
      if (forecast_ends_only_ && !is_end) continue;
      RunLogRow row{"forecast", forecast.time_at(k), name};
      row.object = forecast.obstacle;
      row.k = k;
      row.position = &forecast.means[k];
      row.covariance = &forecast.covariances[k];
      row.extra_number = forecast.inflation_radius(k);
      append_row(row, row_);
    }
  }
  csv_.append(row_);
}

void RunLog::on_plan(const PlanRecord& plan) {
  require_run("on_plan");
  const std::string outcome = std::string(to_string(plan.status)) +
                              (plan.committed ? ":committed" : ":kept: " + plan.reason);
  RunLogRow row{"plan", plan.time, agent_name(plan.agent)};
  row.extra_text = outcome;
  row_.clear();
  append_row(row, row_);
  csv_.append(row_);
}

void RunLog::end_run(const RunMetrics& metrics) {
  require_run("end_run");
  csv_.close();
  write_json(summary_path(), detail::summary_json(metrics).dump(2) + "\n");
  write_json(timing_path(), detail::timing_json(metrics).dump(2) + "\n");
}

void RunLog::write_json(const std::string& path, const std::string& text) const {
  detail::BufferedFile file;
  file.open(path);
  file.append(text);
  file.close();
}

}  // namespace foresight
