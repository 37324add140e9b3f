#include "swarm_files.hpp"

#include <fmt/format.h>

namespace foresight::crazyswarm {
namespace {

std::string on_floor(const SwarmCrazyflie& crazyflie) {
  return fmt::format("[{}, {}, 0.0]", crazyflie.start.x(), crazyflie.start.y());
}

constexpr const char* kHeader =
    "# Written by foresight's crazyswarm output: the agents' Crazyflies, then the obstacle "
    "drones'.\n";

}  // namespace

std::string crazyswarm_crazyflies_yaml(const std::vector<SwarmCrazyflie>& crazyflies,
                                       std::int64_t channel) {
  std::string text = std::string(kHeader) + "crazyflies:\n";
  for (const SwarmCrazyflie& crazyflie : crazyflies)
    text += fmt::format("- id: {}  # {}\n  channel: {}\n  initialPosition: {}\n  type: default\n",
                        crazyflie.id, crazyflie.role, channel, on_floor(crazyflie));
  return text;
}

std::string crazyswarm2_crazyflies_yaml(const std::vector<SwarmCrazyflie>& crazyflies,
                                        std::int64_t channel) {
  std::string text = std::string(kHeader) + "fileversion: 3\nrobots:\n";
  for (const SwarmCrazyflie& crazyflie : crazyflies)
    text += fmt::format(
        "  cf{0}:  # {1}\n    enabled: true\n    uri: radio://0/{2}/2M/E7E7E7E7{0:02X}\n"
        "    initial_position: {3}\n    type: cf21\n",
        crazyflie.id, crazyflie.role, channel, on_floor(crazyflie));
  text +=
      "robot_types:\n"
      "  cf21:\n"
      "    motion_capture: {tracking: librigidbodytracker, marker: default_single_marker, "
      "dynamics: default}\n"
      "    big_quad: false\n"
      "    battery: {voltage_warning: 3.8, voltage_critical: 3.7}\n"
      "all:\n"
      "  firmware_logging: {enabled: true, default_topics: {pose: {frequency: 10}, status: "
      "{frequency: 1}}}\n"
      "  firmware_params:\n"
      "    commander: {enHighLevel: 1}\n"
      "    stabilizer: {estimator: 2, controller: 2}\n"
      "  reference_frame: world\n"
      "  broadcasts: {num_repeats: 15, delay_between_repeats_ms: 1}\n";
  return text;
}

}  // namespace foresight::crazyswarm
