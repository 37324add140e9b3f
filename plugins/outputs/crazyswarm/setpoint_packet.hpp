// The UDP datagrams the `crazyswarm` output sends to the bridge script (examples/crazyswarm/
// bridge.py unpacks them with the struct formats given here; docs/crazyswarm.md describes them).
//
//   setpoint  '<4sII14d', 124 bytes: b"FSP1", uint32 sequence, uint32 crazyflie id, then float64
//             t (run time, s), x, y, z (m), vx, vy, vz (m/s), ax, ay, az (m/s^2), yaw (rad),
//             wx, wy, wz (body rates, rad/s): the arguments of cmdFullState.
//   end       '<4sII', 12 bytes: b"FSPE", uint32 sequence, uint32 crazyflie id: the stream of that
//             Crazyflie is over (the bridge sends notifySetpointsStop, then lands it).
// The sequence counts the datagrams sent to the bridge, from 0, across Crazyflies, so the bridge
// can count lost ones.
#pragma once

#include <cstdint>
#include <vector>

#include "full_state_setpoint.hpp"

namespace foresight::crazyswarm {

constexpr std::size_t kSetpointPacketBytes = 124;
constexpr std::size_t kEndPacketBytes = 12;

std::vector<std::uint8_t> setpoint_packet(std::uint32_t sequence, std::uint32_t crazyflie_id,
                                          const FullStateSetpoint& setpoint);
std::vector<std::uint8_t> end_packet(std::uint32_t sequence, std::uint32_t crazyflie_id);

}  // namespace foresight::crazyswarm
