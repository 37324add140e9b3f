// AgentState: the kinematic state of one agent (the vehicle being planned for) at one time.
#pragma once

#include "foresight/types.hpp"

namespace foresight {

struct AgentState {
  AgentIndex agent = 0;
  double time = 0.0;
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  double yaw = 0.0;
};

}  // namespace foresight
