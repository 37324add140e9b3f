#include "swarm_files.hpp"

#include <fmt/format.h>

namespace foresight::crazyswarm {
namespace {

std::int64_t id_of(const SwarmRadio& radio, std::size_t agent) {
  return radio.first_id + static_cast<std::int64_t>(agent);
}

std::string on_floor(const AgentDescription& agent) {
  return fmt::format("[{}, {}, 0.0]", agent.start.x(), agent.start.y());
}

}  // namespace

std::string crazyswarm_crazyflies_yaml(const std::vector<AgentDescription>& agents,
                                       const SwarmRadio& radio) {
  std::string text =
      "# Written by foresight's crazyswarm output: one Crazyflie per agent.\ncrazyflies:\n";
  for (std::size_t i = 0; i < agents.size(); ++i)
    text +=
        fmt::format("- id: {}  # agent {}\n  channel: {}\n  initialPosition: {}\n  type: default\n",
                    id_of(radio, i), agents[i].name, radio.channel, on_floor(agents[i]));
  return text;
}

std::string crazyswarm2_crazyflies_yaml(const std::vector<AgentDescription>& agents,
                                        const SwarmRadio& radio) {
  std::string text =
      "# Written by foresight's crazyswarm output: one Crazyflie per agent.\nfileversion: "
      "3\nrobots:\n";
  for (std::size_t i = 0; i < agents.size(); ++i)
    text += fmt::format(
        "  cf{0}:  # agent {1}\n    enabled: true\n    uri: radio://0/{2}/2M/E7E7E7E7{0:02X}\n"
        "    initial_position: {3}\n    type: cf21\n",
        id_of(radio, i), agents[i].name, radio.channel, on_floor(agents[i]));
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
