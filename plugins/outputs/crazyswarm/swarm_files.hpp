// The swarm configuration files that tell Crazyswarm which Crazyflies fly: crazyflies.yaml for
// Crazyswarm (ROS 1: ros_ws/src/crazyswarm/launch/crazyflies.yaml) and the `fileversion: 3` file
// for Crazyswarm2 (crazyflie/config/crazyflies.yaml). Agent i is Crazyflie `first_id + i` on one
// radio channel, at the 2M data rate Crazyswarm assumes (URI radio://0/<channel>/2M/E7E7E7E7<id>),
// standing on the floor below its start.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foresight/output.hpp"

namespace foresight::crazyswarm {

struct SwarmRadio {
  std::int64_t first_id = 1;
  std::int64_t channel = 80;
};

std::string crazyswarm_crazyflies_yaml(const std::vector<AgentDescription>& agents,
                                       const SwarmRadio& radio);
std::string crazyswarm2_crazyflies_yaml(const std::vector<AgentDescription>& agents,
                                        const SwarmRadio& radio);

}  // namespace foresight::crazyswarm
