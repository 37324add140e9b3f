#include "udp_mocap.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <boost/asio/buffer.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "foresight/errors.hpp"

namespace foresight::udp_mocap {

using boost::asio::ip::udp;

ParamBinding<UdpMocapOptions> udp_mocap_parameters() {
  ParamBinding<UdpMocapOptions> p;
  p.add("host", &UdpMocapOptions::host, "the address to listen on (0.0.0.0: every interface)");
  p.add("port", &UdpMocapOptions::port,
        "the UDP port the bridge sends positions to (0: any free port)")
      .at_least(0)
      .at_most(65535);
  // Waiting packets are bounded by what arrives within max_age.
  p.add("max_age", &UdpMocapOptions::max_age,
        "a packet older than this when it is read is late, and dropped")
      .greater_than(0.0)
      .at_most(60.0)
      .in("s");
  p.add("variance", &UdpMocapOptions::variance,
        "per-axis variance reported as each measurement's covariance (default: the paper's "
        "measured Crazyflie localisation noise; [] reports zero, i.e. unknown)")
      .at_least(0.0)
      .at_most(1e4)
      .in("m^2");
  p.add("half_extent", &UdpMocapOptions::half_extent,
        "every obstacle's box half-size (default: the paper's 0.15 m drones inflated to 0.3 m)")
      .at_least(0.0)
      .at_most(1000.0)
      .in("m");
  p.add("agent_ids", &UdpMocapOptions::agent_ids,
        "ids of the agents' own Crazyflies: received, counted, not obstacles")
      .sizes_up_to(256)
      .at_least(0.0)
      .at_most(4294967295.0);
  return p;
}

ParamSchema UdpMocap::parameters() const { return udp_mocap_parameters().schema(); }

void UdpMocap::configure(const Params& params, const PluginContext& context) {
  options_ = udp_mocap_parameters().read(params);
  covariance_ = options_.variance ? Mat3(options_.variance->asDiagonal()) : Mat3(Mat3::Zero());
  agent_ids_.clear();
  for (double id : options_.agent_ids) {
    if (id != std::floor(id))
      throw ConfigurationError(
          fmt::format("udp_mocap: agent_ids must be whole radio ids, got {}", id));
    agent_ids_.insert(static_cast<ObstacleId>(id));
  }
  logger_ = context.logger;
  name_ = context.instance_name;
}

void UdpMocap::activate() {
  io_ = std::make_unique<boost::asio::io_context>();
  boost::system::error_code error;
  const auto address = boost::asio::ip::make_address(options_.host, error);
  if (error)
    throw std::runtime_error("udp_mocap: '" + options_.host +
                             "' is not an IP address: " + error.message());
  udp::socket& socket = socket_.emplace(*io_);
  socket.open(address.is_v4() ? udp::v4() : udp::v6(), error);
  if (!error) socket.bind(udp::endpoint(address, options_.port), error);
  if (!error) socket.non_blocking(true, error);
  if (error)
    throw std::runtime_error(fmt::format("udp_mocap: cannot listen on {}:{}: {}", options_.host,
                                         options_.port, error.message()));
  counts_ = {};
  waiting_.clear();
  bridge_to_wall_.reset();
  run_to_wall_.reset();
  previous_poll_.reset();
  last_sequence_.reset();
  last_time_.clear();
}

void UdpMocap::deactivate() {
  if (socket_.has_value() && logger_ != nullptr)
    logger_->log(
        LogLevel::info,
        fmt::format(
            "udp_mocap '{}': {} datagrams, {} accepted, {} from agents, {} late, {} malformed, "
            "{} missing (sequence gaps)",
            name_, counts_.received, counts_.accepted, counts_.agent, counts_.late,
            counts_.malformed, counts_.missing));
  socket_.reset();
  io_.reset();
}

std::uint16_t UdpMocap::port() const { return socket_.in("port()").local_endpoint().port(); }

UdpMocap::UdpMocap(WallClock wall_clock) : wall_clock_(std::move(wall_clock)) {}

double UdpMocap::steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void UdpMocap::receive_waiting() {
  std::array<std::uint8_t, 512> buffer{};
  for (;;) {
    boost::system::error_code error;
    udp::endpoint sender;
    const std::size_t size =
        socket_.in("poll()").receive_from(boost::asio::buffer(buffer), sender, 0, error);
    if (error == boost::asio::error::would_block || error == boost::asio::error::try_again) break;
    // An ICMP error from an earlier send does not concern this socket's input.
    if (error == boost::asio::error::connection_refused) continue;
    if (error) throw std::runtime_error("udp_mocap: receiving failed: " + error.message());
    const double read_at = wall_clock_();
    ++counts_.received;
    const std::optional<MocapPacket> packet = decode_mocap_packet(buffer.data(), size);
    if (!packet) {
      ++counts_.malformed;
      continue;
    }
    count_sequence(packet->sequence);
    bridge_to_wall_ =
        std::min(bridge_to_wall_.value_or(read_at - packet->time), read_at - packet->time);
    waiting_.push_back(*packet);
  }
}

void UdpMocap::count_sequence(std::uint32_t sequence) {
  if (last_sequence_ && sequence > *last_sequence_ + 1)
    counts_.missing += sequence - *last_sequence_ - 1;
  if (!last_sequence_ || sequence > *last_sequence_) last_sequence_ = sequence;
}

void UdpMocap::poll(double now, std::vector<Measurement>& out) {
  socket_.require("poll()");
  if (!std::isfinite(now))
    throw std::invalid_argument("udp_mocap: poll() at a time that is not finite");
  const double polled_at = wall_clock_();
  run_to_wall_ = std::min(run_to_wall_.value_or(polled_at - now), polled_at - now);
  receive_waiting();
  std::vector<Measurement> batch;
  std::vector<MocapPacket> still_waiting;
  for (const MocapPacket& packet : waiting_) {
    const double run_time = packet.time + *bridge_to_wall_ - *run_to_wall_;
    if (!take(packet, run_time, now, batch)) still_waiting.push_back(packet);
  }
  waiting_ = std::move(still_waiting);
  std::stable_sort(batch.begin(), batch.end(), [](const Measurement& a, const Measurement& b) {
    return a.time < b.time || (a.time == b.time && a.obstacle < b.obstacle);
  });
  out.insert(out.end(), batch.begin(), batch.end());
  previous_poll_ = now;
}

bool UdpMocap::take(const MocapPacket& packet, double run_time, double now,
                    std::vector<Measurement>& out) {
  const auto id = static_cast<ObstacleId>(packet.id);
  if (agent_ids_.count(id) != 0) {
    ++counts_.agent;
    return true;
  }
  if (run_time > now) return false;
  // A packet the bridge sent while the previous poll read the socket reaches only this poll, yet
  // its run time may fall just before the previous poll's: with a bridge as fast as the loop,
  // that phase can hold for a whole flight. It is stamped just after the previous poll, an error
  // of less than one poll interval; a packet older than that was delivered late and is dropped.
  if (previous_poll_ && run_time <= *previous_poll_ &&
      *previous_poll_ - run_time <= now - *previous_poll_)
    run_time = std::nextafter(*previous_poll_, std::numeric_limits<double>::infinity());
  const auto last = last_time_.find(id);
  const bool already_delivered = previous_poll_ && run_time <= *previous_poll_;
  const bool stale = now - run_time > options_.max_age ||
                     (last != last_time_.end() && packet.time <= last->second);
  if (already_delivered || stale) {
    ++counts_.late;
    return true;
  }
  last_time_[id] = packet.time;
  ++counts_.accepted;
  Measurement measurement;
  measurement.obstacle = id;
  measurement.time = run_time;
  measurement.position = packet.position;
  measurement.covariance = covariance_;
  measurement.half_extent = options_.half_extent;
  out.push_back(measurement);
  return true;
}

}  // namespace foresight::udp_mocap
