// The UDP datagrams the `crazyswarm` output sends to the bridge script (examples/crazyswarm/
// bridge.py unpacks them with the struct formats given here; docs/crazyswarm.md describes them).
//
//   setpoint  '<4sII14d', 124 bytes: b"FSP1", uint32 sequence, uint32 crazyflie id, then float64
//             t (run time, s), x, y, z (m), vx, vy, vz (m/s), ax, ay, az (m/s^2), yaw (rad),
//             wx, wy, wz (body rates, rad/s): the arguments of cmdFullState.
//   end       '<4sIIIIIdd', 40 bytes: b"FSPE", uint32 sequence, uint32 crazyflie id, then the run's
//             verdict (flight_verdict.hpp): uint32 flags (bit 0 flyable, 1 the run succeeded, 2
//             every flight ends at its goal at rest, 3 limits checked, 4 limits respected), uint32
//             obstacle collisions, uint32 agent collisions, float64 the smallest obstacle
//             clearance (m; inf when none was seen), float64 this Crazyflie's distance from its
//             goal at the stream's end (m; NaN for an obstacle drone): the stream of that
//             Crazyflie is over (the bridge brings it to rest, sends notifySetpointsStop, lands).
// The sequence counts the datagrams sent to the bridge, from 0, across Crazyflies, so the bridge
// can count lost ones.
#pragma once

#include <cstdint>
#include <vector>

#include "full_state_setpoint.hpp"

namespace foresight::crazyswarm {

constexpr std::size_t kSetpointPacketBytes = 124;
constexpr std::size_t kEndPacketBytes = 40;

/// What the end datagram says of the run.
struct EndVerdict {
  std::uint32_t flags = 0;
  std::uint32_t obstacle_collisions = 0;
  std::uint32_t agent_collisions = 0;
  double min_obstacle_clearance = 0.0;
  double end_distance = 0.0;
};

std::vector<std::uint8_t> setpoint_packet(std::uint32_t sequence, std::uint32_t crazyflie_id,
                                          const FullStateSetpoint& setpoint);
std::vector<std::uint8_t> end_packet(std::uint32_t sequence, std::uint32_t crazyflie_id,
                                     const EndVerdict& verdict);

}  // namespace foresight::crazyswarm
