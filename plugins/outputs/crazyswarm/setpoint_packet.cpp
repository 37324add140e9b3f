#include "setpoint_packet.hpp"

#include "little_endian.hpp"

namespace foresight::crazyswarm {
namespace {

void append_header(const char (&magic)[5], std::uint32_t sequence, std::uint32_t crazyflie_id,
                   std::vector<std::uint8_t>& out) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(magic[i]));
  append_little_endian(sequence, out);
  append_little_endian(crazyflie_id, out);
}

}  // namespace

std::vector<std::uint8_t> setpoint_packet(std::uint32_t sequence, std::uint32_t crazyflie_id,
                                          const FullStateSetpoint& setpoint) {
  std::vector<std::uint8_t> packet;
  packet.reserve(kSetpointPacketBytes);
  append_header("FSP1", sequence, crazyflie_id, packet);
  append_little_endian(setpoint.time, packet);
  for (const Vec3* vector : {&setpoint.position, &setpoint.velocity, &setpoint.acceleration})
    for (int axis = 0; axis < 3; ++axis) append_little_endian((*vector)(axis), packet);
  append_little_endian(setpoint.yaw, packet);
  for (int axis = 0; axis < 3; ++axis) append_little_endian(setpoint.omega(axis), packet);
  return packet;
}

std::vector<std::uint8_t> end_packet(std::uint32_t sequence, std::uint32_t crazyflie_id,
                                     const EndVerdict& verdict) {
  std::vector<std::uint8_t> packet;
  packet.reserve(kEndPacketBytes);
  append_header("FSPE", sequence, crazyflie_id, packet);
  append_little_endian(verdict.flags, packet);
  append_little_endian(verdict.obstacle_collisions, packet);
  append_little_endian(verdict.agent_collisions, packet);
  append_little_endian(verdict.min_obstacle_clearance, packet);
  append_little_endian(verdict.end_distance, packet);
  return packet;
}

}  // namespace foresight::crazyswarm
