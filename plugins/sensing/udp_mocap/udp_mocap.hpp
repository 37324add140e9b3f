// UdpMocap (plugin `udp_mocap`): live obstacle positions from motion capture, received over UDP
// from the bridge script (examples/crazyswarm/bridge.py), for flights with the realtime clock.
//
// activate() binds a UDP socket (address `host`, `port`; port 0 picks a free one, for tests);
// poll(now) reads every datagram waiting, without ever blocking, so a silent bridge never stalls
// the loop: the obstacle's track then lives on through the track manager's grace period.
//
// Clocks: a packet carries the bridge's time t. The offset to the run clock is estimated as the
// smallest (now - t) seen so far, over every packet up to this poll (the least-delayed one), so
// a packet's run time t + offset is never in the future, and a late packet keeps its age instead
// of looking fresh (a backlog read in one poll keeps its spacing). A bridge clock slower than the
// host's makes packets look older by the drift (100 ppm: 0.1 s after 1000 s). A poll that runs
// behind the wall clock (the realtime clock's step time is `now`, whenever the loop gets there)
// lowers the offset, and packets just before it can then fall into the interval already
// delivered: they count as late (about 1 in 10 in the loopback live-loop test on a loaded
// machine), which a 100 Hz feed and the filter absorb. Each datagram is then exactly one of:
//   accepted      a measurement of obstacle `id` at t + offset (position, covariance
//                 diag(variance), half_extent)
//   agent         an id in agent_ids: the own Crazyflie, tracked by mocap but not an obstacle
//                 (the host flies the agents on their committed trajectories)
//   late          at or before the previous poll (that interval was delivered already), older
//                 than max_age, or not newer than the last accepted packet of its id
//   malformed     not a packet (mocap_packet.hpp)
// `missing` counts gaps in the sequence numbers: datagrams the network lost, and malformed ones
// (whose sequence cannot be read). The counts are
// logged at deactivate() and readable through counts().
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "foresight/sensing.hpp"
#include "mocap_packet.hpp"

namespace foresight::udp_mocap {

struct PacketCounts {
  std::uint64_t received = 0;
  std::uint64_t accepted = 0;
  std::uint64_t agent = 0;
  std::uint64_t late = 0;
  std::uint64_t malformed = 0;
  std::uint64_t missing = 0;
};

class UdpMocap final : public Sensing {
 public:
  ParamSchema parameters() const override;
  void configure(const Params& params, const PluginContext& context) override;
  /// Binds the socket; throws std::runtime_error naming the address when it cannot.
  void activate() override;
  void deactivate() override;
  void poll(double now, std::vector<Measurement>& out) override;

  /// The bound port (after activate()).
  std::uint16_t port() const;
  const PacketCounts& counts() const { return counts_; }

 private:
  /// Every datagram waiting on the socket, decoded; malformed ones are counted and left out.
  std::vector<MocapPacket> receive_waiting();
  void count_sequence(std::uint32_t sequence);
  void take(const MocapPacket& packet, double now, std::vector<Measurement>& out);

  std::string host_;
  std::uint16_t requested_port_ = 0;
  double max_age_ = 0.1;
  Mat3 covariance_ = Mat3::Zero();
  Vec3 half_extent_ = Vec3::Zero();
  std::set<ObstacleId> agent_ids_;
  Logger* logger_ = nullptr;
  std::string name_;

  std::unique_ptr<boost::asio::io_context> io_;
  std::unique_ptr<boost::asio::ip::udp::socket> socket_;
  std::optional<double> clock_offset_;
  std::optional<double> previous_poll_;
  std::optional<std::uint32_t> last_sequence_;
  std::map<ObstacleId, double> last_time_;  ///< bridge time of each id's last accepted packet
  PacketCounts counts_;
};

}  // namespace foresight::udp_mocap
