// The stream over UDP: a receiver on loopback (an ephemeral port) gets every setpoint the plugin
// writes to setpoints.csv, in order, then the end datagram. Every receive has a timeout.
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <cstring>

#include "crazyswarm_test_support.hpp"
#include "setpoint_packet.hpp"

namespace foresight::crazyswarm {
namespace {

using boost::asio::ip::udp;

/// The bridge's side: '<4sII14d' setpoints and '<4sII' ends, decoded from the description in
/// setpoint_packet.hpp.
struct Datagram {
  std::string magic;
  std::uint32_t sequence = 0;
  std::uint32_t crazyflie_id = 0;
  std::vector<double> values;  ///< the 14 doubles of a setpoint
};

template <typename T>
T little_endian_at(const std::uint8_t* bytes) {
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i)
    bits |= static_cast<std::uint64_t>(bytes[i]) << (8 * i);
  T value;
  if constexpr (sizeof(T) == 4) {
    const auto narrow = static_cast<std::uint32_t>(bits);
    std::memcpy(&value, &narrow, sizeof value);
  } else {
    std::memcpy(&value, &bits, sizeof value);
  }
  return value;
}

Datagram decode(const std::vector<std::uint8_t>& bytes) {
  Datagram d;
  d.magic.assign(bytes.begin(), bytes.begin() + 4);
  d.sequence = little_endian_at<std::uint32_t>(bytes.data() + 4);
  d.crazyflie_id = little_endian_at<std::uint32_t>(bytes.data() + 8);
  for (std::size_t offset = 12; offset + 8 <= bytes.size(); offset += 8)
    d.values.push_back(little_endian_at<double>(bytes.data() + offset));
  return d;
}

class LoopbackReceiver {
 public:
  LoopbackReceiver() : socket_(io_, udp::endpoint(boost::asio::ip::make_address("127.0.0.1"), 0)) {
    socket_.set_option(boost::asio::socket_base::receive_buffer_size(1 << 20));
  }
  std::uint16_t port() const { return socket_.local_endpoint().port(); }

  /// The next datagram, or nothing after `timeout`.
  std::optional<std::vector<std::uint8_t>> receive(std::chrono::milliseconds timeout) {
    std::vector<std::uint8_t> buffer(2048);
    std::optional<std::vector<std::uint8_t>> received;
    udp::endpoint sender;
    socket_.async_receive_from(boost::asio::buffer(buffer), sender,
                               [&](const boost::system::error_code& error, std::size_t size) {
                                 if (!error)
                                   received.emplace(buffer.begin(),
                                                    buffer.begin() + static_cast<long>(size));
                               });
    io_.restart();
    io_.run_for(timeout);
    if (!received) {
      socket_.cancel();
      io_.restart();
      io_.run_for(std::chrono::milliseconds(100));
    }
    return received;
  }

 private:
  boost::asio::io_context io_;
  udp::socket socket_;
};

TEST(UdpStream, ALoopbackReceiverGetsEverySetpointInOrderThenTheEnd) {
  testing::ScratchDirectory scratch;
  LoopbackReceiver receiver;
  auto output = testing::configured_output(
      scratch.path(), {{"mode", std::string("stream")},
                       {"bridge_host", std::string("127.0.0.1")},
                       {"bridge_port", static_cast<std::int64_t>(receiver.port())},
                       {"first_crazyflie_id", std::int64_t{7}}});
  const testing::Cubic cubic = testing::Cubic::from_rest(0.05);
  const Trajectory plan = testing::cubic_in_pieces(cubic, 0.05, 4, 0.5);
  testing::fly(*output, cubic.position(0.05), plan, 2.5);

  std::vector<std::vector<double>> rows;
  {
    std::istringstream lines(testing::read_text(scratch.path() / "crazyswarm/cf1/setpoints.csv"));
    std::string line;
    std::getline(lines, line);
    while (std::getline(lines, line)) {
      std::vector<double> row;
      std::istringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
      rows.push_back(row);
    }
  }
  ASSERT_EQ(rows.size(), 251u) << "100 Hz from 0 to 2.5 s";

  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto bytes = receiver.receive(std::chrono::milliseconds(2000));
    ASSERT_TRUE(bytes) << "setpoint " << i << " did not arrive";
    ASSERT_EQ(bytes->size(), kSetpointPacketBytes);
    const Datagram d = decode(*bytes);
    EXPECT_EQ(d.magic, "FSP1");
    EXPECT_EQ(d.sequence, i) << "in order";
    EXPECT_EQ(d.crazyflie_id, 7u);
    ASSERT_EQ(d.values.size(), 14u);
    for (std::size_t c = 0; c < 14; ++c)
      EXPECT_EQ(d.values[c], rows[i][c]) << "row " << i << " column " << c;
  }
  const auto end = receiver.receive(std::chrono::milliseconds(2000));
  ASSERT_TRUE(end);
  ASSERT_EQ(end->size(), kEndPacketBytes);
  EXPECT_EQ(decode(*end).magic, "FSPE");
  EXPECT_EQ(decode(*end).sequence, rows.size());
  EXPECT_FALSE(receiver.receive(std::chrono::milliseconds(50))) << "nothing after the end";
}

}  // namespace
}  // namespace foresight::crazyswarm
