#include "cli/run_report.hpp"

#include <fmt/format.h>

#include <cmath>

namespace foresight {
namespace {

std::string number(double value, const char* unit, int decimals = 2) {
  if (std::isnan(value)) return "-";
  if (std::isinf(value)) return "inf";
  return fmt::format("{:.{}f}{}", value, decimals, unit);
}

std::string milliseconds(double seconds) { return number(seconds * 1e3, " ms", 3); }

}  // namespace

std::string format_run_report(const RunMetrics& metrics, const std::string& config_path) {
  std::string out = fmt::format("{} (seed {}): {} after {:.2f} s{}\n", config_path, metrics.seed,
                                metrics.success ? "SUCCESS" : "FAILURE", metrics.duration,
                                metrics.timed_out ? " (time limit reached)" : "");
  out += fmt::format(
      "  {:<12} {:>7} {:>10} {:>10} {:>10} {:>10} {:>10} {:>9} {:>9} {:>9} {:>8} {:>8}\n", "agent",
      "goal", "nav time", "mean vel", "min sep", "min clear", "t collide", "obstacle", "agent",
      "bounds", "replans", "failed");
  for (const AgentMetrics& agent : metrics.agents)
    out += fmt::format(
        "  {:<12} {:>7} {:>10} {:>10} {:>10} {:>10} {:>10} {:>9} {:>9} {:>9} {:>8} {:>8}\n",
        agent.name, agent.reached_goal ? "reached" : "missed",
        number(agent.navigation_duration, " s"), number(agent.mean_velocity, " m/s"),
        number(agent.min_obstacle_separation, " m"), number(agent.min_obstacle_clearance, " m"),
        number(agent.time_in_collision, " s"), agent.obstacle_collisions, agent.agent_collisions,
        agent.bounds_exits, agent.replans, agent.replan_failures);
  out +=
      "  (obstacle: collisions with obstacles and static boxes; agent: with other agents; bounds: "
      "exits from the world's bounds; each fails the agent)\n";
  for (const AgentMetrics& agent : metrics.agents)
    out += fmt::format(
        "  replan latency of {}: charged median {} p99 {}; thread CPU median {} p99 {}; wall "
        "median {} p99 {} max {}\n",
        agent.name, milliseconds(agent.replan_latency.median),
        milliseconds(agent.replan_latency.p99), milliseconds(agent.compute_cpu_latency.median),
        milliseconds(agent.compute_cpu_latency.p99), milliseconds(agent.compute_latency.median),
        milliseconds(agent.compute_latency.p99), milliseconds(agent.compute_latency.max));
  out += "  forecast accuracy (position RMSE against truth):";
  if (metrics.forecast.lookahead.empty()) out += " no forecasts";
  for (std::size_t i = 0; i < metrics.forecast.lookahead.size(); ++i)
    out += fmt::format(" {:.1f} s ahead {} (n={}){}", metrics.forecast.lookahead[i],
                       number(metrics.forecast.rmse[i], " m", 3), metrics.forecast.samples[i],
                       i + 1 < metrics.forecast.lookahead.size() ? ";" : "");
  const TrackingCounts& t = metrics.tracking;
  out += fmt::format(
      "\n  tracking: {} measurements gated in; {} accepted, {} reinitialised, rejected {} invalid, "
      "{} outliers, {} "
      "out of order; tracks {} created, {} dropped\n",
      t.measurements, t.accepted, t.reinitialised, t.rejected_invalid, t.rejected_outlier,
      t.rejected_out_of_order, t.tracks_created, t.tracks_dropped);
  return out;
}

std::string format_replan_problems(const PipelineSpec& spec,
                                   const std::vector<ReplanTally>& tallies) {
  std::string out;
  for (std::size_t i = 0; i < tallies.size() && i < spec.agents.size(); ++i) {
    const ReplanTally& tally = tallies[i];
    if (tally.not_committed == 0) continue;
    out += fmt::format("  replans of {} not committed: {} of {}\n", spec.agents[i].name,
                       tally.not_committed, tally.replans);
    for (const ReplanTally::Reason& reason : tally.reasons)
      out += fmt::format("    {} x {}\n", reason.count, reason.example);
    if (tally.other > 0)
      out += fmt::format("    {} x for other reasons (the run log's plan records have each)\n",
                         tally.other);
  }
  return out;
}

}  // namespace foresight
