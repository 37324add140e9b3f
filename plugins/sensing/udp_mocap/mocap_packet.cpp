#include "mocap_packet.hpp"

#include <cmath>
#include <cstring>
#include <limits>

namespace foresight::udp_mocap {
namespace {

static_assert(std::numeric_limits<double>::is_iec559, "the packet's float64 is IEEE-754");

std::uint64_t little_endian(const std::uint8_t* bytes, std::size_t count) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < count; ++i) value |= static_cast<std::uint64_t>(bytes[i]) << (8 * i);
  return value;
}

double float64_at(const std::uint8_t* bytes) {
  const std::uint64_t bits = little_endian(bytes, 8);
  double value = 0.0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

}  // namespace

std::optional<MocapPacket> decode_mocap_packet(const std::uint8_t* bytes, std::size_t size) {
  if (size != kMocapPacketBytes || std::memcmp(bytes, "FMC1", 4) != 0) return std::nullopt;
  MocapPacket packet;
  packet.sequence = static_cast<std::uint32_t>(little_endian(bytes + 4, 4));
  packet.time = float64_at(bytes + 8);
  packet.id = static_cast<std::uint32_t>(little_endian(bytes + 16, 4));
  packet.position = Vec3(float64_at(bytes + 20), float64_at(bytes + 28), float64_at(bytes + 36));
  if (!std::isfinite(packet.time) || !packet.position.allFinite()) return std::nullopt;
  return packet;
}

}  // namespace foresight::udp_mocap
