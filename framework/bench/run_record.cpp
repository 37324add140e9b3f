#include "bench/run_record.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <type_traits>

#include "bench/statistics.hpp"

namespace foresight {
namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kStatusNames[] = {"completed", "error", "crashed", "overran"};

json number_to_json(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return value;
}

double number_from_json(const json& value) {
  if (value.is_number()) return value.get<double>();
  if (value == "nan") return kNaN;
  if (value == "inf") return std::numeric_limits<double>::infinity();
  if (value == "-inf") return -std::numeric_limits<double>::infinity();
  throw std::runtime_error("expected a number, \"nan\", \"inf\" or \"-inf\", got " + value.dump());
}

json numbers_to_json(const std::vector<double>& values) {
  json list = json::array();
  for (double value : values) list.push_back(number_to_json(value));
  return list;
}

std::vector<double> numbers_from_json(const json& list) {
  std::vector<double> values;
  for (const json& value : list) values.push_back(number_from_json(value));
  return values;
}

/// The fields of RunOutcome and RunTiming with their JSON names, so writing and reading cannot
/// disagree.
template <typename Visitor>
void visit_outcome(RunOutcome& o, Visitor&& visit) {
  visit("agents", o.agents);
  visit("success", o.success);
  visit("reached_goal", o.reached_goal);
  visit("timed_out", o.timed_out);
  visit("duration", o.duration);
  visit("navigation_duration", o.navigation_duration);
  visit("path_length", o.path_length);
  visit("mean_velocity", o.mean_velocity);
  visit("min_obstacle_separation", o.min_obstacle_separation);
  visit("min_obstacle_clearance", o.min_obstacle_clearance);
  visit("time_in_collision", o.time_in_collision);
  visit("obstacle_collisions", o.obstacle_collisions);
  visit("min_agent_separation", o.min_agent_separation);
  visit("agent_collisions", o.agent_collisions);
  visit("bounds_exits", o.bounds_exits);
  visit("replans", o.replans);
  visit("replan_failures", o.replan_failures);
  visit("commits", o.commits);
  visit("replan_latency_median", o.replan_latency_median);
  visit("replan_latency_p99", o.replan_latency_p99);
  visit("forecast_lookahead", o.forecast_lookahead);
  visit("forecast_rmse", o.forecast_rmse);
  visit("forecast_coverage_1sigma", o.forecast_coverage_1sigma);
  visit("forecast_coverage_2sigma", o.forecast_coverage_2sigma);
}

template <typename Visitor>
void visit_timing(RunTiming& t, Visitor&& visit) {
  visit("wall_seconds", t.wall_seconds);
  visit("cpu_seconds", t.cpu_seconds);
  visit("threads", t.threads);
  visit("compute_latency_median", t.compute_latency_median);
  visit("compute_latency_p99", t.compute_latency_p99);
  visit("compute_latency_max", t.compute_latency_max);
  visit("cpu_latency_median", t.cpu_latency_median);
  visit("cpu_latency_p99", t.cpu_latency_p99);
  visit("cpu_latency_max", t.cpu_latency_max);
}

struct JsonWriter {
  json& out;
  void operator()(const char* name, double value) const { out[name] = number_to_json(value); }
  void operator()(const char* name, int value) const { out[name] = value; }
  void operator()(const char* name, bool value) const { out[name] = value; }
  void operator()(const char* name, const std::vector<double>& values) const {
    out[name] = numbers_to_json(values);
  }
};

struct JsonReader {
  const json& in;
  const json& at(const char* name) const {
    if (!in.contains(name)) throw std::runtime_error(std::string("missing \"") + name + "\"");
    return in.at(name);
  }
  void operator()(const char* name, double& value) const { value = number_from_json(at(name)); }
  void operator()(const char* name, int& value) const { value = at(name).get<int>(); }
  void operator()(const char* name, bool& value) const { value = at(name).get<bool>(); }
  void operator()(const char* name, std::vector<double>& values) const {
    values = numbers_from_json(at(name));
  }
};

/// runs.csv's metric columns, in visit_outcome's order; the forecast lists have columns of their
/// own (one per look-ahead).
struct CsvHeader {
  std::string& out;
  template <typename Value>
  void operator()(const char* name, const Value&) const {
    if constexpr (!std::is_same_v<Value, std::vector<double>>) out += std::string(",") + name;
  }
};

struct CsvCells {
  std::string& out;
  bool filled;
  void operator()(const char*, double value) const {
    out += "," + (filled ? csv_number(value) : "");
  }
  void operator()(const char*, int value) const {
    out += "," + (filled ? std::to_string(value) : "");
  }
  void operator()(const char*, bool value) const {
    out += "," + (filled ? std::string(value ? "1" : "0") : "");
  }
  void operator()(const char*, const std::vector<double>&) const {}
};

RunStatus status_from_name(const std::string& name) {
  const auto* found = std::find(std::begin(kStatusNames), std::end(kStatusNames), name);
  if (found == std::end(kStatusNames))
    throw std::runtime_error("unknown status \"" + name +
                             "\" (completed, error, crashed or overran)");
  return static_cast<RunStatus>(found - std::begin(kStatusNames));
}

std::string key_cells(const RunRecord& record) {
  std::string cells =
      fmt::format("{},{},{},{},{}", csv_cell(record.algorithm), csv_cell(record.motion),
                  csv_number(record.speed), csv_cell(record.noise), record.seed);
  for (const std::string& value : record.sweep) cells += "," + csv_cell(value);
  return cells;
}

std::string key_header(const std::vector<std::string>& sweep_keys) {
  std::string header = "algorithm,motion,speed,noise,seed";
  for (const std::string& key : sweep_keys) header += "," + csv_cell(key);
  return header;
}

}  // namespace

const char* run_status_name(RunStatus status) { return kStatusNames[static_cast<int>(status)]; }

RunOutcome fold_run_metrics(const RunMetrics& metrics) {
  RunOutcome o;
  o.agents = static_cast<int>(metrics.agents.size());
  o.success = metrics.success;
  o.timed_out = metrics.timed_out;
  o.duration = metrics.duration;
  o.reached_goal = !metrics.agents.empty();
  o.min_obstacle_separation = o.min_obstacle_clearance = o.min_agent_separation =
      std::numeric_limits<double>::infinity();
  o.replan_latency_median = o.replan_latency_p99 = kNaN;
  double navigation = 0.0, length = 0.0, velocity = 0.0;
  int reached = 0;
  for (const AgentMetrics& agent : metrics.agents) {
    o.reached_goal = o.reached_goal && agent.reached_goal;
    if (agent.reached_goal) {
      ++reached;
      navigation += agent.navigation_duration;
      length += agent.path_length;
      velocity += agent.mean_velocity;
    }
    o.min_obstacle_separation = std::min(o.min_obstacle_separation, agent.min_obstacle_separation);
    o.min_obstacle_clearance = std::min(o.min_obstacle_clearance, agent.min_obstacle_clearance);
    o.min_agent_separation = std::min(o.min_agent_separation, agent.min_agent_separation);
    o.time_in_collision += agent.time_in_collision;
    o.obstacle_collisions += agent.obstacle_collisions;
    o.agent_collisions += agent.agent_collisions;
    o.bounds_exits += agent.bounds_exits;
    o.replans += agent.replans;
    o.replan_failures += agent.replan_failures;
    o.commits += agent.commits;
    // fmax ignores a NaN (an agent without replans).
    o.replan_latency_median = std::fmax(o.replan_latency_median, agent.replan_latency.median);
    o.replan_latency_p99 = std::fmax(o.replan_latency_p99, agent.replan_latency.p99);
  }
  o.navigation_duration = mean_or_nan(navigation, reached);
  o.path_length = mean_or_nan(length, reached);
  o.mean_velocity = mean_or_nan(velocity, reached);
  o.forecast_lookahead = metrics.forecast.lookahead;
  o.forecast_rmse = metrics.forecast.rmse;
  o.forecast_coverage_1sigma = metrics.forecast.coverage_1sigma;
  o.forecast_coverage_2sigma = metrics.forecast.coverage_2sigma;
  return o;
}

RunTiming run_timing(const RunMetrics& metrics, double wall_seconds, double cpu_seconds,
                     int threads) {
  RunTiming t;
  t.wall_seconds = wall_seconds;
  t.cpu_seconds = cpu_seconds;
  t.threads = threads;
  t.compute_latency_median = t.compute_latency_p99 = t.compute_latency_max = kNaN;
  t.cpu_latency_median = t.cpu_latency_p99 = t.cpu_latency_max = kNaN;
  for (const AgentMetrics& agent : metrics.agents) {
    t.compute_latency_median = std::fmax(t.compute_latency_median, agent.compute_latency.median);
    t.compute_latency_p99 = std::fmax(t.compute_latency_p99, agent.compute_latency.p99);
    t.compute_latency_max = std::fmax(t.compute_latency_max, agent.compute_latency.max);
    t.cpu_latency_median = std::fmax(t.cpu_latency_median, agent.compute_cpu_latency.median);
    t.cpu_latency_p99 = std::fmax(t.cpu_latency_p99, agent.compute_cpu_latency.p99);
    t.cpu_latency_max = std::fmax(t.cpu_latency_max, agent.compute_cpu_latency.max);
  }
  return t;
}

std::string to_json_line(const RunRecord& record) {
  json out = {{"algorithm", record.algorithm},
              {"motion", record.motion},
              {"speed", number_to_json(record.speed)},
              {"noise", record.noise},
              {"seed", record.seed},
              {"status", run_status_name(record.status)},
              {"detail", record.detail}};
  // Written only when there is one, so that the journals of benches without them stay as they were.
  if (!record.sweep.empty()) out["sweep"] = record.sweep;
  if (!record.input_digest.empty()) out["input_digest"] = record.input_digest;
  RunOutcome outcome = record.outcome;
  RunTiming timing = record.timing;
  json metrics, timings;
  visit_outcome(outcome, JsonWriter{metrics});
  visit_timing(timing, JsonWriter{timings});
  out["metrics"] = metrics;
  out["timing"] = timings;
  return out.dump();
}

RunRecord record_from_json_line(const std::string& line) {
  json in;
  try {
    in = json::parse(line);
  } catch (const json::exception& error) {
    throw std::runtime_error(std::string("not a JSON object: ") + error.what());
  }
  if (!in.is_object()) throw std::runtime_error("not a JSON object");
  try {
    const JsonReader top{in};
    RunRecord record;
    record.algorithm = top.at("algorithm").get<std::string>();
    record.motion = top.at("motion").get<std::string>();
    record.speed = number_from_json(top.at("speed"));
    record.noise = top.at("noise").get<std::string>();
    record.seed = top.at("seed").get<std::uint64_t>();
    record.status = status_from_name(top.at("status").get<std::string>());
    record.detail = top.at("detail").get<std::string>();
    if (in.contains("sweep")) record.sweep = in.at("sweep").get<std::vector<std::string>>();
    if (in.contains("input_digest")) record.input_digest = in.at("input_digest").get<std::string>();
    visit_outcome(record.outcome, JsonReader{top.at("metrics")});
    visit_timing(record.timing, JsonReader{top.at("timing")});
    return record;
  } catch (const json::exception& error) {
    throw std::runtime_error(std::string("a field has the wrong type: ") + error.what());
  }
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string csv_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{}", value);
}

/// The per-look-ahead columns of runs.csv: a name prefix and the outcome's values.
using LookaheadColumn = std::pair<const char*, std::vector<double> RunOutcome::*>;
constexpr std::array<LookaheadColumn, 3> kLookaheadColumns = {{
    {"forecast_rmse", &RunOutcome::forecast_rmse},
    {"forecast_coverage_1sigma", &RunOutcome::forecast_coverage_1sigma},
    {"forecast_coverage_2sigma", &RunOutcome::forecast_coverage_2sigma},
}};

std::string runs_csv_header(const std::vector<double>& lookaheads,
                            const std::vector<std::string>& sweep_keys) {
  std::string header = key_header(sweep_keys) + ",status,detail";
  RunOutcome names;
  visit_outcome(names, CsvHeader{header});
  for (const auto& [prefix, values] : kLookaheadColumns)
    for (double lookahead : lookaheads) header += fmt::format(",{}_{}s", prefix, lookahead);
  return header + "\n";
}

std::string runs_csv_row(const RunRecord& record, const std::vector<double>& lookaheads) {
  std::string row =
      key_cells(record) + "," + run_status_name(record.status) + "," + csv_cell(record.detail);
  RunOutcome o = record.outcome;
  // A run that did not complete has no metrics: its cells stay empty.
  visit_outcome(o, CsvCells{row, record.status == RunStatus::completed});
  for (const auto& [prefix, values] : kLookaheadColumns)
    for (double lookahead : lookaheads) {
      const auto found =
          std::find(o.forecast_lookahead.begin(), o.forecast_lookahead.end(), lookahead);
      const auto k = static_cast<std::size_t>(found - o.forecast_lookahead.begin());
      const std::vector<double>& column = o.*values;
      const bool has = record.status == RunStatus::completed &&
                       found != o.forecast_lookahead.end() && k < column.size();
      row += "," + (has ? csv_number(column[k]) : "");
    }
  return row + "\n";
}

std::string timing_csv_header(const std::vector<std::string>& sweep_keys) {
  return key_header(sweep_keys) +
         ",status,threads,wall_seconds,cpu_seconds,compute_latency_median,compute_latency_p99,"
         "compute_latency_max,cpu_latency_median,cpu_latency_p99,cpu_latency_max\n";
}

std::string timing_csv_row(const RunRecord& record) {
  const RunTiming& t = record.timing;
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", key_cells(record),
                     run_status_name(record.status), t.threads, csv_number(t.wall_seconds),
                     csv_number(t.cpu_seconds), csv_number(t.compute_latency_median),
                     csv_number(t.compute_latency_p99), csv_number(t.compute_latency_max),
                     csv_number(t.cpu_latency_median), csv_number(t.cpu_latency_p99),
                     csv_number(t.cpu_latency_max));
}

}  // namespace foresight
