#include "flight_verdict.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace foresight::crazyswarm {
namespace {

constexpr double kCheckStep = 0.01;  // s

/// JSON has no infinity: a clearance never measured is null.
nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

bool FlightVerdict::ends_at_goal() const {
  return std::all_of(agents.begin(), agents.end(), [](const AgentFlightCheck& agent) {
    return agent.end_distance <= kGoalDistance && agent.end_speed <= kRestSpeed;
  });
}

bool FlightVerdict::limits_checked() const {
  return !agents.empty() && std::all_of(agents.begin(), agents.end(), [](const auto& agent) {
    return agent.limit_ratio.has_value();
  });
}

bool FlightVerdict::limits_respected() const {
  return std::all_of(agents.begin(), agents.end(), [](const AgentFlightCheck& agent) {
    return !agent.limit_ratio || *agent.limit_ratio <= 1.0 + 1e-6;
  });
}

nlohmann::json FlightVerdict::to_json() const {
  nlohmann::json per_agent = nlohmann::json::array();
  for (const AgentFlightCheck& agent : agents)
    per_agent.push_back(
        {{"agent", agent.name},
         {"end_distance_to_goal", agent.end_distance},
         {"end_speed", agent.end_speed},
         {"limit_ratio", agent.limit_ratio ? nlohmann::json(*agent.limit_ratio) : nullptr},
         {"min_clearance_to_obstacle_drones", finite_or_null(agent.drone_clearance)}});
  return {{"flyable", flyable()},
          {"success", success},
          {"obstacle_collisions", obstacle_collisions},
          {"agent_collisions", agent_collisions},
          {"min_obstacle_clearance", finite_or_null(min_obstacle_clearance)},
          {"min_agent_separation", finite_or_null(min_agent_separation)},
          {"ends_at_goal", ends_at_goal()},
          {"limits_respected", limits_checked() ? nlohmann::json(limits_respected()) : nullptr},
          {"agents", per_agent},
          {"reasons", reasons}};
}

std::uint32_t FlightVerdict::flags() const {
  return (flyable() ? 1u : 0u) | (success ? 2u : 0u) | (ends_at_goal() ? 4u : 0u) |
         (limits_checked() ? 8u : 0u) | (limits_respected() ? 16u : 0u);
}

AgentFlightCheck check_agent_flight(const std::string& name, const Trajectory& flown,
                                    const Vec3& goal,
                                    const std::optional<KinematicLimits>& limits) {
  AgentFlightCheck check;
  check.name = name;
  const TrajectoryPoint end = flown.at(flown.end_time());
  check.end_distance = (end.position - goal).norm();
  check.end_speed = end.velocity.norm();
  if (limits) check.limit_ratio = limit_ratio(flown, *limits);
  return check;
}

void check_drone_clearance(AgentFlightCheck& check, const Trajectory& flown, double radius,
                           const Trajectory& drone, const Vec3& half_extent,
                           std::uint32_t crazyflie_id) {
  const double start = std::min(flown.start_time(), drone.start_time());
  const double end = std::max(flown.end_time(), drone.end_time());
  const auto samples = static_cast<long>(std::ceil((end - start) / kCheckStep));
  for (long k = 0; k <= samples; ++k) {
    const double t = std::min(end, start + static_cast<double>(k) * kCheckStep);
    const AxisAlignedBox box{drone.position(t), half_extent};
    const double clearance = box.distance_to(flown.position(t)) - radius;
    if (clearance < check.drone_clearance) {
      check.drone_clearance = clearance;
      check.drone_clearance_time = t;
      check.closest_drone = crazyflie_id;
    }
  }
}

FlightVerdict flight_verdict(const RunMetrics& metrics, std::vector<AgentFlightCheck> agents,
                             std::vector<std::string> other_reasons) {
  FlightVerdict verdict;
  verdict.success = metrics.success;
  for (const AgentMetrics& agent : metrics.agents) {
    verdict.obstacle_collisions += agent.obstacle_collisions;
    verdict.agent_collisions += agent.agent_collisions;
    verdict.min_obstacle_clearance =
        std::min(verdict.min_obstacle_clearance, agent.min_obstacle_clearance);
    verdict.min_agent_separation =
        std::min(verdict.min_agent_separation, agent.min_agent_separation);
  }
  verdict.agents = std::move(agents);
  std::vector<std::string>& reasons = verdict.reasons;
  if (!metrics.success)
    reasons.push_back(fmt::format(
        "the run failed: {} of {} agents reached the goal, {} obstacle and {} agent collisions",
        std::count_if(metrics.agents.begin(), metrics.agents.end(),
                      [](const AgentMetrics& agent) { return agent.reached_goal; }),
        metrics.agents.size(), verdict.obstacle_collisions, verdict.agent_collisions));
  for (const AgentFlightCheck& agent : verdict.agents) {
    if (agent.end_distance > kGoalDistance || agent.end_speed > kRestSpeed)
      reasons.push_back(fmt::format(
          "{}'s flight ends {:.3f} m from its goal at {:.3f} m/s, not at rest within {} m of it",
          agent.name, agent.end_distance, agent.end_speed, kGoalDistance));
    if (agent.limit_ratio && *agent.limit_ratio > 1.0 + 1e-6)
      reasons.push_back(fmt::format("{}'s flight exceeds its limits by a factor {:.3f}", agent.name,
                                    *agent.limit_ratio));
    if (agent.drone_clearance <= 0.0)
      reasons.push_back(fmt::format(
          "{}'s flight touches obstacle drone {}'s at t = {:.2f} s (clearance {:.3f} m)",
          agent.name, agent.closest_drone, agent.drone_clearance_time, agent.drone_clearance));
  }
  reasons.insert(reasons.end(), other_reasons.begin(), other_reasons.end());
  return verdict;
}

}  // namespace foresight::crazyswarm
