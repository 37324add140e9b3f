// MocapPacket and decode_mocap_packet(): one tracked position as the bridge script
// (examples/crazyswarm/bridge.py) sends it from Crazyswarm's motion capture.
//
// Layout, little-endian, Python struct '<4sIdIddd', 44 bytes:
//   b"FMC1", uint32 sequence (counts the bridge's datagrams from 0), float64 t (the bridge's clock,
//   s), uint32 id (the Crazyflie's radio id), float64 x, y, z (m, world frame).
// Anything else (another size or magic, a time or position that is not finite) is malformed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "foresight/types.hpp"

namespace foresight::udp_mocap {

constexpr std::size_t kMocapPacketBytes = 44;

struct MocapPacket {
  std::uint32_t sequence = 0;
  double time = 0.0;
  std::uint32_t id = 0;
  Vec3 position = Vec3::Zero();
};

/// The packet in `bytes[0, size)`, or nothing when it is malformed.
std::optional<MocapPacket> decode_mocap_packet(const std::uint8_t* bytes, std::size_t size);

}  // namespace foresight::udp_mocap
