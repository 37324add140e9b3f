#include "run_summary.hpp"

#include <cmath>

namespace foresight::detail {
namespace {

using Json = nlohmann::ordered_json;

Json number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json numbers(const std::vector<double>& values) {
  Json list = Json::array();
  for (const double v : values) list.push_back(number(v));
  return list;
}

Json latency(const LatencySummary& s) {
  Json j;
  j["count"] = s.count;
  j["mean"] = number(s.mean);
  j["median"] = number(s.median);
  j["p99"] = number(s.p99);
  j["max"] = number(s.max);
  return j;
}

Json agent(const AgentMetrics& a) {
  Json j;
  j["name"] = a.name;
  j["reached_goal"] = a.reached_goal;
  j["success"] = a.success;
  j["navigation_duration"] = number(a.navigation_duration);
  j["path_length"] = number(a.path_length);
  j["mean_velocity"] = number(a.mean_velocity);
  j["min_obstacle_separation"] = number(a.min_obstacle_separation);
  j["min_obstacle_clearance"] = number(a.min_obstacle_clearance);
  j["time_in_collision"] = number(a.time_in_collision);
  j["obstacle_collisions"] = a.obstacle_collisions;
  j["min_agent_separation"] = number(a.min_agent_separation);
  j["agent_collisions"] = a.agent_collisions;
  j["bounds_exits"] = a.bounds_exits;
  j["replans"] = a.replans;
  j["replan_failures"] = a.replan_failures;
  j["commits"] = a.commits;
  j["replan_latency"] = latency(a.replan_latency);
  return j;
}

Json forecast_accuracy(const ForecastAccuracy& f) {
  Json j;
  j["lookahead"] = numbers(f.lookahead);
  j["rmse"] = numbers(f.rmse);
  j["samples"] = f.samples;
  return j;
}

Json tracking(const TrackingCounts& t) {
  Json j;
  j["measurements"] = t.measurements;
  j["accepted"] = t.accepted;
  j["reinitialised"] = t.reinitialised;
  j["rejected_invalid"] = t.rejected_invalid;
  j["rejected_outlier"] = t.rejected_outlier;
  j["rejected_out_of_order"] = t.rejected_out_of_order;
  j["tracks_created"] = t.tracks_created;
  j["tracks_dropped"] = t.tracks_dropped;
  return j;
}

}  // namespace

Json summary_json(const RunMetrics& metrics, const std::string& failure) {
  Json j;
  j["seed"] = metrics.seed;
  j["completed"] = failure.empty();
  j["failure"] = failure.empty() ? Json(nullptr) : Json(failure);
  j["duration"] = number(metrics.duration);
  j["success"] = metrics.success;
  j["timed_out"] = metrics.timed_out;
  j["agents"] = Json::array();
  for (const AgentMetrics& a : metrics.agents) j["agents"].push_back(agent(a));
  j["forecast"] = forecast_accuracy(metrics.forecast);
  j["tracking"] = tracking(metrics.tracking);
  return j;
}

Json timing_json(const RunMetrics& metrics) {
  Json j;
  j["seed"] = metrics.seed;
  j["agents"] = Json::array();
  for (const AgentMetrics& a : metrics.agents) {
    Json entry;
    entry["name"] = a.name;
    entry["compute_latency"] = latency(a.compute_latency);
    entry["compute_cpu_latency"] = latency(a.compute_cpu_latency);
    j["agents"].push_back(entry);
  }
  return j;
}

}  // namespace foresight::detail
