// The swarm configuration files that tell Crazyswarm which Crazyflies fly: crazyflies.yaml for
// Crazyswarm (ROS 1: ros_ws/src/crazyswarm/launch/crazyflies.yaml) and the `fileversion: 3` file
// for Crazyswarm2 (crazyflie/config/crazyflies.yaml). Every Crazyflie (the agents', then the
// obstacle drones') is on one radio channel, at the 2M data rate Crazyswarm assumes (URI
// radio://0/<channel>/2M/E7E7E7E7<id>), standing on the floor below where its flight starts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foresight/types.hpp"

namespace foresight::crazyswarm {

struct SwarmRadio {
  std::int64_t first_id = 1;
  std::int64_t channel = 80;
};

/// One Crazyflie of the swarm file.
struct SwarmCrazyflie {
  std::int64_t id = 0;
  std::string role;  ///< a comment: "agent cf1", "obstacle 2"
  Vec3 start = Vec3::Zero();
};

std::string crazyswarm_crazyflies_yaml(const std::vector<SwarmCrazyflie>& crazyflies,
                                       std::int64_t channel);
std::string crazyswarm2_crazyflies_yaml(const std::vector<SwarmCrazyflie>& crazyflies,
                                        std::int64_t channel);

}  // namespace foresight::crazyswarm
