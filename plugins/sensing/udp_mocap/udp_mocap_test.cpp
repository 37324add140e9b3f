// udp_mocap on loopback: a sender in the test packs '<4sIdIddd' datagrams as the bridge does; the
// plugin turns them into measurements on the run clock and counts what it drops. Every wait for a
// datagram has a deadline.
#include "udp_mocap.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <cstring>
#include <thread>

#include "foresight/errors.hpp"
#include "foresight/testing/sensing_conformance.hpp"

namespace foresight::udp_mocap {
namespace {

using boost::asio::ip::udp;

std::vector<std::uint8_t> packet_bytes(std::uint32_t sequence, double t, std::uint32_t id,
                                       const Vec3& p, const char* magic = "FMC1") {
  std::vector<std::uint8_t> bytes(magic, magic + 4);
  auto append = [&bytes](const void* value, std::size_t size) {
    const auto* raw = static_cast<const std::uint8_t*>(value);
    // The test runs on little-endian hosts only (x86-64, aarch64), like the bridge's '<' format.
    bytes.insert(bytes.end(), raw, raw + size);
  };
  append(&sequence, 4);
  append(&t, 8);
  append(&id, 4);
  for (int axis = 0; axis < 3; ++axis) append(&p(axis), 8);
  return bytes;
}

class UdpMocapTest : public ::testing::Test {
 protected:
  UdpMocapTest() : mocap_([this] { return wall_; }) {}

  void SetUp() override {
    std::vector<ParamIssue> issues;
    const auto params = resolve(
        mocap_.parameters(),
        {{"port", std::int64_t{0}}, {"agent_ids", std::vector<double>{1.0}}, {"max_age", 0.5}},
        &issues);
    ASSERT_TRUE(params) << issues.front().message;
    mocap_.configure(*params, PluginContext{});
    mocap_.activate();
    socket_.open(udp::v4());
    target_ = udp::endpoint(boost::asio::ip::make_address("127.0.0.1"), mocap_.port());
  }
  void TearDown() override { mocap_.deactivate(); }

  void send(const std::vector<std::uint8_t>& bytes) {
    socket_.send_to(boost::asio::buffer(bytes), target_);
  }

  /// Polls at `now` until `received` datagrams have been read in all (loopback delivers at once,
  /// but the deadline keeps a lost datagram from hanging the test).
  std::vector<Measurement> poll_until_received(double now, std::uint64_t received) {
    std::vector<Measurement> out;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    do {
      mocap_.poll(now, out);
      if (mocap_.counts().received >= received) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    } while (std::chrono::steady_clock::now() < deadline);
    return out;
  }

  double wall_ = 0.0;  ///< the host's wall clock, as the plugin sees it
  UdpMocap mocap_;
  boost::asio::io_context io_;
  udp::socket socket_{io_};
  udp::endpoint target_;
};

TEST_F(UdpMocapTest, PacketsBecomeMeasurementsOnTheRunClockInTimeOrder) {
  // Bridge clock 100 s ahead of the run clock. Sent at bridge times 100.00 (obstacle 5), 100.02
  // (obstacle 7) and 100.01 (obstacle 5): one poll at run time 0.05, on time, reads them all.
  wall_ = 0.05;
  send(packet_bytes(0, 100.00, 5, Vec3(1, 2, 1)));
  send(packet_bytes(1, 100.02, 7, Vec3(-1, 0, 1.5)));
  send(packet_bytes(2, 100.01, 5, Vec3(1.1, 2, 1)));
  const std::vector<Measurement> out = poll_until_received(0.05, 3);
  ASSERT_EQ(out.size(), 3u);
  // The least-delayed packet (100.02 read at 0.05) fixes the offset: run = bridge - 99.97.
  EXPECT_NEAR(out[0].time, 0.03, 1e-12);
  EXPECT_EQ(out[0].obstacle, 5);
  EXPECT_NEAR(out[1].time, 0.04, 1e-12);
  EXPECT_EQ(out[1].position, Vec3(1.1, 2, 1));
  EXPECT_NEAR(out[2].time, 0.05, 1e-12);
  EXPECT_EQ(out[2].obstacle, 7);
  EXPECT_EQ(out[2].covariance, Mat3(Vec3(0.0197, 0.0215, 0.0034).asDiagonal()))
      << "the paper's Crazyflie R";
  EXPECT_EQ(out[2].half_extent, Vec3::Constant(0.15));
  EXPECT_EQ(mocap_.counts().accepted, 3u);
}

TEST_F(UdpMocapTest, MalformedLateAgentAndMissingPacketsAreCountedAndDropped) {
  wall_ = 1.0;
  send(packet_bytes(0, 10.0, 5, Vec3(1, 2, 1)));
  ASSERT_EQ(poll_until_received(1.0, 1).size(), 1u);  // run time = bridge time - 9
  wall_ = 1.05;

  std::vector<std::uint8_t> short_packet = packet_bytes(1, 10.01, 5, Vec3(1, 2, 1));
  short_packet.pop_back();
  send(short_packet);                                         // malformed: 43 bytes
  send(packet_bytes(2, 10.01, 5, Vec3(1, 2, 1), "XXXX"));     // malformed: magic
  send(packet_bytes(3, 10.01, 5, Vec3(std::nan(""), 2, 1)));  // malformed: not finite
  send(packet_bytes(4, 10.02, 1, Vec3(0, 0, 1)));             // the agent's own Crazyflie
  send(packet_bytes(5, 9.94, 5, Vec3(1, 2, 1)));  // late: run time 0.94, a poll interval before 1.0
  send(packet_bytes(9, 10.03, 5, Vec3(1, 2, 1.2)));   // accepted; 6-8 lost on the way
  send(packet_bytes(10, 10.03, 5, Vec3(1, 2, 1.2)));  // late: not newer than its id's last
  const std::vector<Measurement> out = poll_until_received(1.05, 8);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].time, 1.03, 1e-12);
  const PacketCounts& counts = mocap_.counts();
  EXPECT_EQ(counts.received, 8u);
  EXPECT_EQ(counts.malformed, 3u);
  EXPECT_EQ(counts.agent, 1u);
  EXPECT_EQ(counts.late, 2u);
  EXPECT_EQ(counts.accepted, 2u);
  EXPECT_EQ(counts.missing, 6u) << "1-3 (malformed: their sequence is unreadable) and 6-8";
}

// The bridge sends as fast as the loop polls, and a packet leaves it as the poll of 1.0 reads the
// socket: it reaches the poll of 1.01, mapped just before 1.0. It is delivered then, stamped just
// after 1.0, not dropped as late; one mapped a whole poll interval before 1.0 is late.
TEST_F(UdpMocapTest, APacketSentAsThePreviousPollReadIsStampedJustAfterIt) {
  wall_ = 1.0;
  send(packet_bytes(0, 10.0, 5, Vec3(1, 2, 1)));
  ASSERT_EQ(poll_until_received(1.0, 1).size(), 1u);  // run time = bridge time - 9
  wall_ = 1.01;
  send(packet_bytes(1, 9.9999, 6, Vec3(1, 2, 1.1)));  // run time 0.9999
  send(packet_bytes(2, 9.98, 7, Vec3(1, 2, 1.2)));    // run time 0.98: 0.02 before 1.0
  // Both in the socket before the poll of 1.01 reads it: that poll is the first to see them.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const std::vector<Measurement> out = poll_until_received(1.01, 3);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].obstacle, 6);
  EXPECT_GT(out[0].time, 1.0) << "inside the poll's interval (1.0, 1.01]";
  EXPECT_LT(out[0].time, 1.0 + 1e-12);
  EXPECT_EQ(mocap_.counts().late, 1u) << "obstacle 7's packet, 0.02 s before the last poll";
}

TEST_F(UdpMocapTest, APacketOlderThanMaxAgeIsLate) {
  send(packet_bytes(0, 50.0, 5, Vec3(1, 2, 1)));
  ASSERT_EQ(poll_until_received(0.0, 1).size(), 1u);  // run time = bridge time - 50
  wall_ = 0.8;
  send(packet_bytes(1, 50.2, 5, Vec3(1, 2, 1)));
  EXPECT_TRUE(poll_until_received(0.8, 2).empty()) << "0.6 s old at 0.8 with max_age 0.5";
  EXPECT_EQ(mocap_.counts().late, 1u);
}

TEST_F(UdpMocapTest, AStalledLoopNeitherAgesNorLosesPackets) {
  const double h = 1.0 / 64.0;  // the step: times are exact in binary, so the sums below are too
  send(packet_bytes(0, 16.0, 5, Vec3(1, 2, 1)));
  ASSERT_EQ(poll_until_received(0.0, 1).size(), 1u);  // on time: run time = bridge time - 16
  // A replan blocks the loop: the poll of run time h happens at wall time 20 h, and reads what
  // the bridge sent meanwhile, up to bridge time 16 + 20 h.
  wall_ = 20 * h;
  for (std::uint32_t k = 1; k <= 20; ++k) send(packet_bytes(k, 16.0 + k * h, 5, Vec3(1, 2, 1)));
  const std::vector<Measurement> first = poll_until_received(h, 21);
  ASSERT_EQ(first.size(), 1u) << "only run time h is due; the rest waits";
  EXPECT_EQ(first[0].time, h);
  // The loop catches up without sleeping: each later step delivers its packet, none late.
  std::vector<Measurement> rest;
  for (int k = 2; k <= 20; ++k) mocap_.poll(k * h, rest);
  ASSERT_EQ(rest.size(), 19u);
  for (std::size_t i = 0; i < rest.size(); ++i)
    EXPECT_EQ(rest[i].time, static_cast<double>(i + 2) * h);
  EXPECT_EQ(mocap_.counts().late, 0u);
}

TEST(UdpMocap, AgentIdsAreWholeNumbers) {
  UdpMocap mocap;
  std::vector<ParamIssue> issues;
  const auto params =
      resolve(mocap.parameters(), {{"agent_ids", std::vector<double>{1.5}}}, &issues);
  ASSERT_TRUE(params);
  EXPECT_THAT([&] { mocap.configure(*params, PluginContext{}); },
              ::testing::ThrowsMessage<ConfigurationError>(
                  ::testing::HasSubstr("whole radio ids, got 1.5")));
}

TEST_F(UdpMocapTest, ASilentBridgeNeverBlocksAPoll) {
  std::vector<Measurement> out;
  for (int k = 0; k < 100; ++k) mocap_.poll(0.01 * k, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(mocap_.counts().received, 0u);
}

// A live feed through the SDK's sensing suite: before each poll the test sends the obstacle's
// position stamped with the poll's time, the wall clock running with the run clock. What arrives
// when is up to the network, so the two cycles need not deliver the same measurements.
TEST(UdpMocap, ConformsToTheSensingContract) {
  double wall = 0.0;
  UdpMocap mocap([&wall] { return wall; });
  boost::asio::io_context io;
  udp::socket sender(io);
  sender.open(udp::v4());
  std::uint32_t sequence = 0;
  testing::SensingConformanceOptions options;
  options.params = {{"port", std::int64_t{0}}};
  options.polls = 20;
  options.deterministic = false;
  options.before_poll = [&](double now) {
    wall = now;
    const udp::endpoint target(boost::asio::ip::make_address("127.0.0.1"), mocap.port());
    sender.send_to(boost::asio::buffer(packet_bytes(++sequence, now, 5, Vec3(now, 0.0, 1.0))),
                   target);
  };
  testing::expect_sensing_conforms(mocap, options);
}

}  // namespace
}  // namespace foresight::udp_mocap
