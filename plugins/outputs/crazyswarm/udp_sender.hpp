// UdpSender: datagrams to one host and port (the bridge), over Boost.Asio.
//
// Sending never waits for the receiver: a UDP send only queues the datagram, and a bridge that is
// not running just does not get it. Resolution and socket errors throw std::runtime_error naming
// the target.
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace foresight::crazyswarm {

class UdpSender {
 public:
  UdpSender(const std::string& host, std::uint16_t port);
  void send(const std::vector<std::uint8_t>& datagram);

 private:
  std::string target_;
  boost::asio::io_context io_;
  boost::asio::ip::udp::socket socket_;
  boost::asio::ip::udp::endpoint endpoint_;
};

}  // namespace foresight::crazyswarm
