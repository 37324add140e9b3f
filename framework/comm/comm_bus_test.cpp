#include "comm/comm_bus.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace foresight {
namespace {

constexpr std::uint64_t kSeed = 20240611;

CommOptions channel(double delay, double delay_jitter, double drop_rate) {
  CommOptions options;
  options.delay = delay;
  options.delay_jitter = delay_jitter;
  options.drop_rate = drop_rate;
  return options;
}

SharedTrajectory message_from(AgentIndex sender, double sent_time) {
  SharedTrajectory m;
  m.agent = sender;
  m.radius = 0.15;
  m.trajectory = Trajectory::hold(sent_time, Vec3(sender, 0, 0));
  m.committed = true;
  m.sent_time = sent_time;
  return m;
}

std::vector<double> latencies_of_pair_0_to_1(CommBus& bus, int messages, bool with_other_traffic) {
  std::vector<double> latencies;
  for (int k = 0; k < messages; ++k) {
    const double t = 0.1 * k;
    if (with_other_traffic) bus.broadcast(message_from(2, t));
    bus.broadcast(message_from(0, t));
    for (const SharedTrajectory& m : bus.deliver(1, t + 100.0))
      if (m.agent == 0) latencies.push_back(m.received_time - m.sent_time);
  }
  return latencies;
}

TEST(CommBus, ZeroDelayDeliversAtTheSendTime) {
  CommBus bus(2, {}, kSeed);
  bus.broadcast(message_from(0, 1.5));
  const std::vector<SharedTrajectory> got = bus.deliver(1, 1.5);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].agent, 0);
  EXPECT_EQ(got[0].received_time, 1.5);
  EXPECT_TRUE(got[0].committed);
  EXPECT_EQ(got[0].trajectory.position(2.0), Vec3(0, 0, 0));
  EXPECT_TRUE(bus.deliver(1, 1.5).empty()) << "a message is delivered once";
}

TEST(CommBus, FixedDelayArrivesExactlyThen) {
  CommBus bus(2, channel(0.25, 0.0, 0.0), kSeed);
  bus.broadcast(message_from(1, 1.0));
  EXPECT_TRUE(bus.deliver(0, 1.2499).empty());
  const std::vector<SharedTrajectory> got = bus.deliver(0, 1.25);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].received_time, 1.25);
  EXPECT_EQ(got[0].sent_time, 1.0);
}

TEST(CommBus, SenderNeverReceivesItsOwnMessage) {
  CommBus bus(3, {}, kSeed);
  bus.broadcast(message_from(1, 0.0));
  EXPECT_TRUE(bus.deliver(1, 10.0).empty());
  EXPECT_EQ(bus.deliver(0, 10.0).size(), 1u);
  EXPECT_EQ(bus.deliver(2, 10.0).size(), 1u);
  EXPECT_EQ(bus.counts().sent, 2u);
  EXPECT_EQ(bus.counts().delivered, 2u);
}

TEST(CommBus, JitterStaysInBoundsAndIsDeterministicPerSeed) {
  const CommOptions options = channel(0.1, 0.05, 0.0);
  CommBus bus(3, options, kSeed);
  const std::vector<double> latencies = latencies_of_pair_0_to_1(bus, 2000, false);
  ASSERT_EQ(latencies.size(), 2000u);
  double sum = 0.0;
  for (double latency : latencies) {
    EXPECT_GE(latency, 0.1 - 1e-12);
    EXPECT_LT(latency, 0.15 + 1e-12);
    sum += latency;
  }
  // Mean of U[0.1, 0.15): 0.125 with sd 0.05/sqrt(12) per draw; 99.9% band over 2000 draws.
  const double band = 3.29 * 0.05 / std::sqrt(12.0) / std::sqrt(2000.0);
  EXPECT_NEAR(sum / 2000.0, 0.125, band) << "seed " << kSeed;

  CommBus same(3, options, kSeed);
  EXPECT_EQ(latencies_of_pair_0_to_1(same, 2000, false), latencies) << "seed " << kSeed;
  CommBus other(3, options, kSeed + 1);
  EXPECT_NE(latencies_of_pair_0_to_1(other, 2000, false), latencies) << "seed " << kSeed + 1;
}

TEST(CommBus, PairDrawsDoNotDependOnOtherTraffic) {
  const CommOptions options = channel(0.1, 0.05, 0.2);
  CommBus quiet(3, options, kSeed);
  CommBus busy(3, options, kSeed);
  EXPECT_EQ(latencies_of_pair_0_to_1(quiet, 500, false), latencies_of_pair_0_to_1(busy, 500, true))
      << "seed " << kSeed;
}

TEST(CommBus, DropRateMatchesItsProbability) {
  const double p = 0.3;
  const int broadcasts = 10000;
  CommBus bus(3, channel(0.0, 0.0, p), kSeed);
  for (int k = 0; k < broadcasts; ++k) bus.broadcast(message_from(k % 3, 0.01 * k));
  const double copies = 2.0 * broadcasts;
  // Binomial(copies, p): 99.9% two-sided normal band.
  const double band = 3.29 * std::sqrt(copies * p * (1.0 - p));
  EXPECT_NEAR(static_cast<double>(bus.counts().dropped), copies * p, band) << "seed " << kSeed;
  EXPECT_EQ(bus.counts().sent, 2u * broadcasts);

  std::size_t delivered = 0;
  for (AgentIndex receiver = 0; receiver < 3; ++receiver)
    delivered += bus.deliver(receiver, 1e9).size();
  EXPECT_EQ(delivered, bus.counts().delivered);
  EXPECT_EQ(bus.counts().delivered + bus.counts().dropped, bus.counts().sent);
}

TEST(CommBus, DropRateExtremesAreExact) {
  CommBus never(2, channel(0.0, 0.0, 0.0), kSeed);
  CommBus always(2, channel(0.0, 0.0, 1.0), kSeed);
  for (int k = 0; k < 1000; ++k) {
    never.broadcast(message_from(0, k));
    always.broadcast(message_from(0, k));
  }
  EXPECT_EQ(never.counts().dropped, 0u);
  EXPECT_EQ(always.counts().dropped, 1000u);
  EXPECT_TRUE(always.deliver(1, 1e9).empty());
}

TEST(CommBus, DeliversInArrivalOrderThenSendOrder) {
  CommBus jittery(2, channel(0.0, 1.0, 0.0), kSeed);
  for (int k = 0; k < 200; ++k) jittery.broadcast(message_from(0, 0.01 * k));
  const std::vector<SharedTrajectory> got = jittery.deliver(1, 100.0);
  ASSERT_EQ(got.size(), 200u);
  bool some_overtaking = false;
  for (std::size_t i = 1; i < got.size(); ++i) {
    EXPECT_LE(got[i - 1].received_time, got[i].received_time);
    some_overtaking = some_overtaking || got[i].sent_time < got[i - 1].sent_time;
  }
  EXPECT_TRUE(some_overtaking) << "jitter 1 s over 2 s of sends must reorder; seed " << kSeed;

  // Equal arrival times: send order.
  CommBus fixed(3, channel(0.5, 0.0, 0.0), kSeed);
  fixed.broadcast(message_from(2, 1.0));
  fixed.broadcast(message_from(1, 1.0));
  const std::vector<SharedTrajectory> tied = fixed.deliver(0, 1.5);
  ASSERT_EQ(tied.size(), 2u);
  EXPECT_EQ(tied[0].agent, 2);
  EXPECT_EQ(tied[1].agent, 1);
}

TEST(CommBus, OnlyMessagesArrivedByNowAreDelivered) {
  CommBus bus(2, channel(0.3, 0.0, 0.0), kSeed);
  bus.broadcast(message_from(0, 0.0));
  bus.broadcast(message_from(0, 0.5));
  ASSERT_EQ(bus.deliver(1, 0.5).size(), 1u);
  EXPECT_TRUE(bus.deliver(1, 0.7).empty());
  EXPECT_EQ(bus.deliver(1, 0.8).size(), 1u);
}

// Offsets: sender 0 at +0.5 s, receiver 1 at -0.2 s, delay 0.1 s. Sent at run time 1.0: stamped
// 1.5 in the sender's clock; arrives at run time 1.1, stamped 0.9 in the receiver's; the measured
// age is 0.1 + (-0.2 - 0.5) = -0.6 s. Arrival itself is on the run's clock.
TEST(CommBus, ClockOffsetsShiftTheStampsButNotTheArrival) {
  CommOptions options;
  options.delay = 0.1;
  options.clock_offsets = {0.5, -0.2, 0.0};
  CommBus bus(3, options, kSeed);
  bus.broadcast(message_from(0, 1.0));
  EXPECT_TRUE(bus.deliver(1, 1.0999).empty());
  const std::vector<SharedTrajectory> got = bus.deliver(1, 1.1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_DOUBLE_EQ(got[0].sent_time, 1.5);
  EXPECT_DOUBLE_EQ(got[0].received_time, 0.9);
  EXPECT_DOUBLE_EQ(got[0].received_time - got[0].sent_time, -0.6);
  EXPECT_EQ(got[0].trajectory.start_time(), 1.0) << "trajectory times stay on the run's clock";
  const std::vector<SharedTrajectory> third = bus.deliver(2, 1.1);
  ASSERT_EQ(third.size(), 1u);
  EXPECT_DOUBLE_EQ(third[0].received_time - third[0].sent_time, 0.1 - 0.5);
}

TEST(CommBus, ZeroOffsetsAreTheRunsClock) {
  CommOptions zero;
  zero.delay = 0.2;
  zero.delay_jitter = 0.05;
  zero.clock_offsets = {0.0, 0.0};
  CommBus with(2, zero, kSeed);
  CommBus without(2, channel(0.2, 0.05, 0.0), kSeed);
  for (int k = 0; k < 50; ++k) {
    with.broadcast(message_from(0, 0.1 * k));
    without.broadcast(message_from(0, 0.1 * k));
  }
  const std::vector<SharedTrajectory> a = with.deliver(1, 100.0);
  const std::vector<SharedTrajectory> b = without.deliver(1, 100.0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].sent_time, b[i].sent_time);
    EXPECT_EQ(a[i].received_time, b[i].received_time);
  }
}

/// `action` throws std::invalid_argument whose message mentions `mentions`.
#define EXPECT_INVALID(action, mentions) \
  EXPECT_THAT([&] { action; },           \
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(mentions)))

TEST(CommBus, RejectsBadOptionsAndIndices) {
  EXPECT_INVALID(CommBus(2, channel(-0.1, 0.0, 0.0), kSeed), "delay");
  EXPECT_INVALID(CommBus(2, channel(0.0, -1.0, 0.0), kSeed), "delay_jitter");
  EXPECT_INVALID(CommBus(2, channel(std::nan(""), 0.0, 0.0), kSeed), "delay");
  EXPECT_INVALID(CommBus(2, channel(0.0, 0.0, 1.5), kSeed), "drop_rate");
  EXPECT_INVALID(CommBus(2, channel(0.0, 0.0, std::nan("")), kSeed), "drop_rate");
  EXPECT_INVALID(CommBus(0, {}, kSeed), "agent_count");
  CommOptions short_offsets;
  short_offsets.clock_offsets = {0.1};
  EXPECT_INVALID(CommBus(2, short_offsets, kSeed),
                 "clock_offsets must hold one offset per agent (2), got 1");
  CommOptions infinite_offset;
  infinite_offset.clock_offsets = {0.0, std::numeric_limits<double>::infinity()};
  EXPECT_INVALID(CommBus(2, infinite_offset, kSeed), "clock_offsets[1]");
  CommBus bus(2, {}, kSeed);
  EXPECT_INVALID(bus.broadcast(message_from(2, 0.0)), "sender 2");
  EXPECT_INVALID(bus.broadcast(message_from(-1, 0.0)), "sender -1");
  SharedTrajectory undated = message_from(0, 0.0);
  undated.sent_time = std::nan("");
  EXPECT_INVALID(bus.broadcast(undated), "sent_time");
  EXPECT_INVALID(bus.deliver(5, 0.0), "receiver 5");
}

CommOptions with_range(double range) {
  CommOptions options = channel(0.0, 0.5, 0.3);
  options.range = range;
  return options;
}

/// Who got agent `sender`'s message sent at t, in index order.
std::vector<std::size_t> receivers(CommBus& bus, std::size_t agents, AgentIndex sender, double t) {
  bus.broadcast(message_from(sender, t));
  std::vector<std::size_t> got;
  for (std::size_t receiver = 0; receiver < agents; ++receiver)
    for (const SharedTrajectory& m : bus.deliver(static_cast<AgentIndex>(receiver), t + 100.0))
      if (m.agent == sender) got.push_back(receiver);
  return got;
}

TEST(CommBus, ARangeReachesTheAgentsWithinItInclusively) {
  CommOptions reliable;
  reliable.range = 2.0;
  CommBus bus(4, reliable, kSeed);
  bus.place_agents({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2.001, 0), Vec3(-1, -1, -1)});
  EXPECT_EQ(receivers(bus, 4, 0, 0.0), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(bus.counts().sent, 2u) << "no copy for an agent out of range";
  bus.place_agents({Vec3(0, 0, 0), Vec3(50, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)});
  EXPECT_EQ(receivers(bus, 4, 0, 1.0), (std::vector<std::size_t>{2, 3})) << "the latest places";
}

TEST(CommBus, WithoutPlacesOrRangeEveryAgentHears) {
  CommOptions reliable;
  reliable.range = 1.0;
  CommBus unplaced(3, reliable, kSeed);
  EXPECT_EQ(receivers(unplaced, 3, 1, 0.0), (std::vector<std::size_t>{0, 2}));
  CommBus unlimited(3, {}, kSeed);
  unlimited.place_agents({Vec3(0, 0, 0), Vec3(1e5, 0, 0), Vec3(0, -1e5, 0)});
  EXPECT_FALSE(unlimited.range_limited());
  EXPECT_EQ(receivers(unlimited, 3, 1, 0.0), (std::vector<std::size_t>{0, 2}));
}

/// Checks that every agent's broadcast reaches exactly the agents a scan of every pair finds.
void expect_receivers_as_a_scan_finds(const std::vector<Vec3>& places, double range) {
  CommOptions reliable;
  reliable.range = range;
  CommBus bus(places.size(), reliable, kSeed);
  bus.place_agents(places);
  for (std::size_t sender = 0; sender < places.size(); ++sender) {
    std::vector<std::size_t> expected;
    for (std::size_t other = 0; other < places.size(); ++other)
      if (other != sender && (places[other] - places[sender]).norm() <= range)
        expected.push_back(other);
    EXPECT_EQ(receivers(bus, places.size(), static_cast<AgentIndex>(sender), 0.0), expected)
        << "range " << range << ", sender " << sender;
  }
}

// The grid must find exactly the agents a scan of every pair finds, wherever the cells fall.
TEST(CommBus, TheGridFindsWhatAScanOfEveryPairFinds) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coordinate(-20.0, 20.0);
  for (const double range : {0.5, 3.0, 7.3, 100.0}) {
    std::vector<Vec3> places;
    for (int i = 0; i < 60; ++i)
      places.emplace_back(coordinate(random), coordinate(random), coordinate(random));
    places[1] = places[0] + Vec3(range, 0, 0);  // exactly at the range, across a cell's face
    expect_receivers_as_a_scan_finds(places, range);
  }
  // A rounded distance of exactly the range from just below a cell's face to the next-but-one
  // face (cells of side exactly `range` would part them).
  for (const double range : {1.0, 10.0})
    expect_receivers_as_a_scan_finds({Vec3(-1e-17, 0, 0), Vec3(range, 0, 0)}, range);
  // 1e7 cells out, where the grid gives way to a scan of every pair.
  expect_receivers_as_a_scan_finds(
      {Vec3(1e5, 0, 0), Vec3(1e5 + 0.01, 0, 0), Vec3(1e5, 0.02, 0), Vec3(-1e5, 0, 0)}, 0.01);
}

// The draws follow the sender's own broadcasts: a pair out of range for a while sees, once back,
// the draws it sees without a range.
TEST(CommBus, APairInRangeSeesTheDrawsItSeesWithoutARange) {
  CommBus limited(2, with_range(1.0), kSeed);
  CommBus unlimited(2, with_range(std::numeric_limits<double>::infinity()), kSeed);
  std::vector<double> with_range_latencies;
  std::vector<double> without_range_latencies;
  for (int k = 0; k < 60; ++k) {
    const double t = 0.1 * k;
    const bool apart = k >= 20 && k < 40;
    limited.place_agents({Vec3::Zero(), Vec3(apart ? 5.0 : 0.5, 0, 0)});
    limited.broadcast(message_from(0, t));
    unlimited.broadcast(message_from(0, t));
    for (const SharedTrajectory& m : limited.deliver(1, t + 100.0))
      with_range_latencies.push_back(m.received_time - m.sent_time);
    for (const SharedTrajectory& m : unlimited.deliver(1, t + 100.0))
      if (!apart) without_range_latencies.push_back(m.received_time - m.sent_time);
  }
  ASSERT_FALSE(with_range_latencies.empty());
  EXPECT_EQ(with_range_latencies, without_range_latencies);
}

TEST(CommBus, RejectsABadRangeOrPlaces) {
  EXPECT_INVALID(CommBus(2, with_range(0.0), kSeed), "range must be > 0 m");
  EXPECT_INVALID(CommBus(2, with_range(std::nan("")), kSeed), "range");
  CommBus bus(2, with_range(1.0), kSeed);
  EXPECT_INVALID(bus.place_agents({Vec3::Zero()}), "1 positions for 2 agents");
  EXPECT_INVALID(bus.place_agents({Vec3::Zero(), Vec3(std::nan(""), 0, 0)}),
                 "agent 1's position is not finite");
}

}  // namespace
}  // namespace foresight
