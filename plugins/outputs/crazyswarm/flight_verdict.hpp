// FlightVerdict: whether what the crazyswarm output exported is fit to fly, and if not, why.
//
// It joins the run's own verdict (RunMetrics: every agent reached its goal, collisions with
// obstacles and between agents, the smallest clearances) with what only the exported flights
// show: that each agent's flight ends at its goal at rest (within kGoalDistance and kRestSpeed),
// that it keeps within the configured limits (v_max, a_max, j_max of the output, when given), and
// that no agent's flight touches an obstacle drone's flight as the drones will fly it (ramps and
// stops included, which the simulated obstacles did not make). upload_plan.json carries it as
// "verdict", the stream's end datagram as flags; bridge.py refuses a flight that is not
// flyable unless told --force.
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "foresight/geometry.hpp"
#include "foresight/kinematic_limits.hpp"
#include "foresight/run_metrics.hpp"
#include "foresight/trajectory.hpp"

namespace foresight::crazyswarm {

constexpr double kGoalDistance = 0.01;  ///< m: a flight ends at its goal this close to it
constexpr double kRestSpeed = 1e-3;     ///< m/s: and this slow

/// What one agent's exported flight shows.
struct AgentFlightCheck {
  std::string name;
  double end_distance = 0.0;          ///< m from the goal where the flight ends
  double end_speed = 0.0;             ///< m/s there
  std::optional<double> limit_ratio;  ///< largest |derivative| / limit; none: no limits given
  double drone_clearance = std::numeric_limits<double>::infinity();  ///< m, surface to surface
  double drone_clearance_time = 0.0;                                 ///< s, when it is smallest
  std::uint32_t closest_drone = 0;  ///< the Crazyflie id of that obstacle drone
};

struct FlightVerdict {
  bool success = false;  ///< the run's (RunMetrics::success)
  int obstacle_collisions = 0;
  int agent_collisions = 0;
  double min_obstacle_clearance = std::numeric_limits<double>::infinity();  ///< m, the run's
  double min_agent_separation = std::numeric_limits<double>::infinity();    ///< m, the run's
  std::vector<AgentFlightCheck> agents;
  std::vector<std::string> reasons;  ///< why not flyable; empty when flyable

  bool flyable() const { return reasons.empty(); }
  bool ends_at_goal() const;
  bool limits_checked() const;
  bool limits_respected() const;

  /// The "verdict" object of upload_plan.json.
  nlohmann::json to_json() const;
  /// The flags of the end datagram: bit 0 flyable, 1 the run's success, 2 every flight ends at its
  /// goal at rest, 3 limits were checked, 4 they were respected.
  std::uint32_t flags() const;
};

/// The checks of one agent's flight `flown` (of an agent of `radius` going to `goal`): where it
/// ends and, when `limits` is given, how close it comes to them (limit_ratio(): the exact peaks).
AgentFlightCheck check_agent_flight(const std::string& name, const Trajectory& flown,
                                    const Vec3& goal, const std::optional<KinematicLimits>& limits);

/// Updates `check` with the smallest clearance between the agent's sphere on `flown` and the box
/// (half-size `half_extent`) of the obstacle drone `crazyflie_id` on `drone`, every 10 ms over the
/// span of both.
void check_drone_clearance(AgentFlightCheck& check, const Trajectory& flown, double radius,
                           const Trajectory& drone, const Vec3& half_extent,
                           std::uint32_t crazyflie_id);

/// The run's verdict and the agents' checks, with the reasons for every failed one.
FlightVerdict flight_verdict(const RunMetrics& metrics, std::vector<AgentFlightCheck> agents,
                             std::vector<std::string> other_reasons);

}  // namespace foresight::crazyswarm
