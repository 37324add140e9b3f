#include "udp_sender.hpp"

#include <boost/asio/buffer.hpp>
#include <boost/system/system_error.hpp>
#include <stdexcept>

namespace foresight::crazyswarm {

using boost::asio::ip::udp;

UdpSender::UdpSender(const std::string& host, std::uint16_t port)
    : target_(host + ":" + std::to_string(port)), socket_(io_) {
  boost::system::error_code error;
  udp::resolver resolver(io_);
  const auto endpoints = resolver.resolve(udp::v4(), host, std::to_string(port), error);
  if (error || endpoints.empty())
    throw std::runtime_error("cannot resolve the bridge address " + target_ + ": " +
                             error.message());
  endpoint_ = *endpoints.begin();
  socket_.open(udp::v4(), error);
  if (error)
    throw std::runtime_error("cannot open a UDP socket for " + target_ + ": " + error.message());
}

void UdpSender::send(const std::vector<std::uint8_t>& datagram) {
  boost::system::error_code error;
  socket_.send_to(boost::asio::buffer(datagram), endpoint_, 0, error);
  // ECONNREFUSED from an earlier datagram's ICMP reply only means the bridge is not listening yet.
  if (error && error != boost::asio::error::connection_refused)
    throw std::runtime_error("cannot send to the bridge at " + target_ + ": " + error.message());
}

}  // namespace foresight::crazyswarm
