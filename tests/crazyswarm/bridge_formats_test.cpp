// examples/crazyswarm/bridge.py and the C++ side agree on every datagram byte: Python unpacks a
// C++ setpoint and end datagram with the bridge's own struct formats, and the C++ decoder reads a
// mocap datagram the bridge's format packed.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "mocap_packet.hpp"
#include "setpoint_packet.hpp"

namespace foresight {
namespace {

const char* const kPython = "/usr/bin/python3";

std::string hex(const std::vector<std::uint8_t>& bytes) {
  std::string text;
  char cell[3];
  for (std::uint8_t byte : bytes) {
    std::snprintf(cell, sizeof cell, "%02x", byte);
    text += cell;
  }
  return text;
}

/// The standard output of `code` run by python3 with examples/crazyswarm importable (-B: no
/// bytecode files in the source tree).
std::string python(const std::string& code) {
  const std::string command = std::string(kPython) +
                              " -B -c \"import sys; sys.path.insert(0, '" FORESIGHT_SOURCE_DIR
                              "/examples/crazyswarm'); import bridge; " +
                              code + "\"";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {};
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  pclose(pipe);
  return output;
}

class BridgeFormats : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kPython)) GTEST_SKIP() << "no " << kPython;
  }
};

TEST_F(BridgeFormats, TheBridgeUnpacksTheSetpointAndEndDatagrams) {
  crazyswarm::FullStateSetpoint setpoint;
  setpoint.time = 1.25;
  setpoint.position = Vec3(-2.5, 0.125, 1.1);
  setpoint.velocity = Vec3(0.5, -0.25, 0.0625);
  setpoint.acceleration = Vec3(1.5, 0.0, -0.75);
  setpoint.yaw = 0.3;
  setpoint.omega = Vec3(0.01, -0.02, 0.3);
  const std::string fields = python("print(repr(bridge.SETPOINT.unpack(bytes.fromhex('" +
                                    hex(crazyswarm::setpoint_packet(41, 3, setpoint)) + "'))))");
  EXPECT_EQ(fields,
            "(b'FSP1', 41, 3, 1.25, -2.5, 0.125, 1.1, 0.5, -0.25, 0.0625, 1.5, 0.0, -0.75, 0.3, "
            "0.01, -0.02, 0.3)\n");
  crazyswarm::EndVerdict verdict;
  verdict.flags = 1 | 4 | 8 | 16;
  verdict.obstacle_collisions = 2;
  verdict.agent_collisions = 1;
  verdict.min_obstacle_clearance = -0.125;
  verdict.end_distance = 0.0078125;
  EXPECT_EQ(python("print(repr(bridge.END.unpack(bytes.fromhex('" +
                   hex(crazyswarm::end_packet(42, 3, verdict)) + "'))))"),
            "(b'FSPE', 42, 3, 29, 2, 1, -0.125, 0.0078125)\n");
}

TEST_F(BridgeFormats, TheMocapDatagramTheBridgePacksDecodes) {
  const std::string packed =
      python("print(bridge.MOCAP.pack(b'FMC1', 7, 1234.5, 2, -1.25, 0.5, 1.75).hex())");
  ASSERT_EQ(packed.size(), 2 * udp_mocap::kMocapPacketBytes + 1) << packed;
  std::vector<std::uint8_t> bytes;
  for (std::size_t i = 0; i + 1 < packed.size(); i += 2)
    bytes.push_back(static_cast<std::uint8_t>(std::stoi(packed.substr(i, 2), nullptr, 16)));
  const auto packet = udp_mocap::decode_mocap_packet(bytes.data(), bytes.size());
  ASSERT_TRUE(packet);
  EXPECT_EQ(packet->sequence, 7u);
  EXPECT_EQ(packet->time, 1234.5);
  EXPECT_EQ(packet->id, 2u);
  EXPECT_EQ(packet->position, Vec3(-1.25, 0.5, 1.75));
}

}  // namespace
}  // namespace foresight
