#include "run_log.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>

#include "candidate_rows.hpp"
#include "foresight/errors.hpp"
#include "foresight/ground_truth.hpp"
#include "geometry_rows.hpp"
#include "run_log_rows.hpp"
#include "run_summary.hpp"

namespace foresight {

using detail::RunLogRow;

ParamBinding<RunLogOptions> run_log_parameters() {
  ParamBinding<RunLogOptions> p;
  p.add("csv_file", &RunLogOptions::csv_file,
        "the long-format CSV of the run, in the output directory");
  p.add("summary_file", &RunLogOptions::summary_file, "the run's metrics except compute latency");
  p.add("timing_file", &RunLogOptions::timing_file, "the compute latency of plan() per agent");
  p.add("truth_every", &RunLogOptions::truth_every,
        "write agent and obstacle truth every N-th step")
      .at_least(1)
      .at_most(1e6);
  p.add("forecast_points", &RunLogOptions::forecast_ends_only, {{"all", false}, {"ends", true}},
        "forecast grid points to write: all, or ends (the first and the last)");
  p.add("measurements", &RunLogOptions::measurements,
        "write the measurement rows (sensing's output)");
  p.add("info_file", &RunLogOptions::info_file,
        "what the run was (seed, pipeline file, agents, obstacle sizes)");
  p.add("candidates", &RunLogOptions::candidates,
        {{"all", CandidateRows::all},
         {"committed", CandidateRows::committed},
         {"none", CandidateRows::none}},
        "the plans whose candidate trajectory is written as candidate rows: all, committed, or "
        "none");
  // Every plan of every agent writes this many rows: 1000 already makes a 30 s run of 8 agents
  // replanning at 10 Hz about 2.4 million candidate rows.
  p.add("candidate_points", &RunLogOptions::candidate_points,
        "samples of each candidate trajectory, evenly spaced in time")
      .at_least(2)
      .at_most(1000);
  return p;
}

ParamSchema RunLog::parameters() const { return run_log_parameters().schema(); }

namespace {

/// Refuses a file name of the output folder that is empty or has a folder part, which would make
/// the run fail only when it opens the file (or write outside the run's folder).
void check_file_name(const char* key, const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
    throw ConfigurationError(std::string("run_log: ") + key +
                             " must be a file name in the run's output folder (not empty, no "
                             "'/'), got \"" +
                             name + "\"");
}

}  // namespace

void RunLog::configure(const Params& params, const PluginContext& context) {
  csv_.discard();
  const std::string directory = context.output_directory.empty() ? "." : context.output_directory;
  directory_ = directory;
  options_ = run_log_parameters().read(params);
  check_file_name("csv_file", options_.csv_file);
  check_file_name("summary_file", options_.summary_file);
  check_file_name("timing_file", options_.timing_file);
  check_file_name("info_file", options_.info_file);
  const std::set<std::string> names{options_.csv_file, options_.summary_file, options_.timing_file,
                                    options_.info_file};
  if (names.size() != 4)
    throw ConfigurationError(
        "run_log: csv_file, summary_file, timing_file and info_file must differ, got \"" +
        options_.csv_file + "\", \"" + options_.summary_file + "\", \"" + options_.timing_file +
        "\" and \"" + options_.info_file + "\"");
  const std::size_t obstacles = context.world ? context.world->obstacle_count() : 0;
  const double truth_bytes =
      detail::estimated_truth_bytes(context.run, obstacles, options_.truth_every);
  if (truth_bytes > static_cast<double>(context.run.limits.max_output_bytes))
    throw ConfigurationError(fmt::format(
        "run_log: {} steps of {} agent(s) and {} obstacle(s), every {} step(s), would write about "
        "{:.3g} bytes of truth rows, more than limits.max_output_bytes ({}): raise truth_every, "
        "shorten the run or raise the limit",
        context.run.steps, context.run.agents, obstacles, options_.truth_every, truth_bytes,
        context.run.limits.max_output_bytes));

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
  obstacle_sizes_.clear();
  csv_.open(csv_path());
  csv_.append(detail::kRunLogHeader);
}

void RunLog::on_step(const StepRecord& step) {
  require_run("on_step");
  row_.clear();
  if (step_index_ == 0)
    for (const ObstacleTruth& obstacle : step.obstacles)
      obstacle_sizes_.emplace_back(obstacle.id, obstacle.half_extent);
  if (step_index_ % options_.truth_every == 0) {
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
  if (options_.measurements) append_measurements(step.measurements);
  append_estimates(step.updates);
  csv_.append(row_);
  ++step_index_;
}

void RunLog::append_measurements(const std::vector<Measurement>& measurements) {
  for (const Measurement& m : measurements) {
    RunLogRow row{"measurement", m.time};
    row.object = m.obstacle;
    row.position = &m.position;
    row.covariance = &m.covariance;
    append_row(row, row_);
  }
}

void RunLog::append_estimates(const std::vector<TrackUpdate>& updates) {
  for (const TrackUpdate& update : updates) {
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
}

void RunLog::on_forecasts(double time, AgentIndex agent, const std::vector<Forecast>& forecasts) {
  (void)time;  // each forecast carries its own start time
  require_run("on_forecasts");
  const std::string& name = agent_name(agent);
  row_.clear();
  for (const Forecast& forecast : forecasts) {
    for (std::size_t k = 0; k < forecast.size(); ++k) {
      const bool is_end = k == 0 || k + 1 == forecast.size();
      if (options_.forecast_ends_only && !is_end) continue;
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
  if (options_.candidates == CandidateRows::all ||
      (options_.candidates == CandidateRows::committed && plan.committed))
    detail::append_candidate_rows(plan, row.agent,
                                  static_cast<std::size_t>(options_.candidate_points), row_);
  detail::append_geometry_rows(plan, row.agent, row_);
  csv_.append(row_);
}

void RunLog::end_run(const RunMetrics& metrics) {
  require_run("end_run");
  csv_.close();
  write_json(summary_path(), detail::summary_json(metrics).dump(2) + "\n");
  write_json(timing_path(), detail::timing_json(metrics).dump(2) + "\n");
  write_json(info_path(), detail::run_info_json(info_, obstacle_sizes_).dump(2) + "\n");
}

void RunLog::abort_run(const RunMetrics& metrics, const std::string& reason) {
  if (!directory_.has_value()) return;  // never configured: there is no folder to write to
  csv_.close();                         // every row up to the failure
  write_json(summary_path(), detail::summary_json(metrics, reason).dump(2) + "\n");
  write_json(timing_path(), detail::timing_json(metrics).dump(2) + "\n");
  write_json(info_path(), detail::run_info_json(info_, obstacle_sizes_).dump(2) + "\n");
}

void RunLog::write_json(const std::string& path, const std::string& text) const {
  detail::BufferedFile file;
  file.open(path);
  file.append(text);
  file.close();
}

}  // namespace foresight
