// UdpMocap (plugin `udp_mocap`): live obstacle positions from motion capture, received over UDP
// from the bridge script (examples/crazyswarm/bridge.py), for flights with the realtime clock.
//
// activate() binds a UDP socket (address `host`, `port`; port 0 picks a free one, for tests);
// poll(now) reads every datagram waiting, without ever blocking, so a silent bridge never stalls
// the loop: the obstacle's track then lives on through the track manager's grace period.
//
// Clocks: a packet carries the bridge's time t; the plugin notes the host's wall-clock time w at
// which it reads each datagram, and at each poll the wall-clock time of that poll. The run clock
// is mapped to the wall clock by the smallest (w_poll - now) seen (the poll nearest its step
// time: the realtime loop never runs ahead of the wall clock, and runs behind while a replan
// blocks it), and the bridge's clock to the wall clock by the smallest (w - t) (the least-delayed
// packet). So a packet's run time is t + min(w - t) - min(w_poll - now): never later than it
// arrived, and unaffected by a stalled loop, which only reads packets late. A packet whose run
// time is after `now` (the loop is behind the wall clock) waits for the poll that reaches it. A
// bridge clock slower than the host's makes packets look older by the drift (100 ppm: 0.1 s after
// 1000 s). Each datagram is then exactly one of:
//   accepted      a measurement of obstacle `id` at its run time (position, covariance
//                 diag(variance), half_extent)
//   agent         an id in agent_ids: the own Crazyflie, tracked by mocap but not an obstacle
//                 (the host flies the agents on their committed trajectories)
//   late          before the previous poll by more than one poll interval (that interval was
//                 delivered already), older than max_age, or not newer than the last accepted
//                 packet of its id. One before the previous poll by less (the bridge sent it as
//                 that poll read the socket, so only this poll sees it) is accepted at a time
//                 just after the previous poll.
//   malformed     not a packet (mocap_packet.hpp)
// `missing` counts gaps in the sequence numbers: datagrams the network lost, and malformed ones
// (whose sequence cannot be read). The counts are logged at deactivate() and readable through
// counts().
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "foresight/configured.hpp"
#include "foresight/param_binding.hpp"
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

/// The parameters, as udp_mocap_parameters() declares them; the initialisers are their defaults.
struct UdpMocapOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 50200;  ///< 0: any free port
  double max_age = 0.1;        ///< s
  /// m^2 per axis, each measurement's covariance diagonal; none: zero (unknown)
  std::optional<Vec3> variance = Vec3(0.0197, 0.0215, 0.0034);
  Vec3 half_extent = Vec3::Constant(0.15);  ///< m
  std::vector<double> agent_ids;            ///< whole radio ids
};

ParamBinding<UdpMocapOptions> udp_mocap_parameters();

class UdpMocap final : public Sensing {
 public:
  ParamSchema parameters() const override;
  void configure(const Params& params, const PluginContext& context) override;
  /// Binds the socket; throws std::runtime_error naming the address when it cannot.
  void activate() override;
  void deactivate() override;
  void poll(double now, std::vector<Measurement>& out) override;

  /// Seconds on a monotonic wall clock; the default is std::chrono::steady_clock. Tests give their
  /// own, to play a loop that stalls.
  using WallClock = std::function<double()>;
  explicit UdpMocap(WallClock wall_clock = steady_seconds);
  static double steady_seconds();

  /// The bound port (after activate()).
  std::uint16_t port() const;
  const PacketCounts& counts() const { return counts_; }

 private:
  /// Every datagram waiting on the socket, decoded, with the wall time it was read; malformed
  /// ones are counted and left out.
  void receive_waiting();
  void count_sequence(std::uint32_t sequence);
  /// Delivers or drops `packet`; false when its run time is after `now` (it waits).
  bool take(const MocapPacket& packet, double run_time, double now, std::vector<Measurement>& out);

  UdpMocapOptions options_;
  Mat3 covariance_ = Mat3::Zero();
  std::set<ObstacleId> agent_ids_;
  Logger* logger_ = nullptr;
  std::string name_;

  WallClock wall_clock_;
  std::unique_ptr<boost::asio::io_context> io_;
  Configured<boost::asio::ip::udp::socket> socket_{"udp_mocap", LifecycleWindow::active};
  std::vector<MocapPacket> waiting_;      ///< read, not yet delivered or dropped
  std::optional<double> bridge_to_wall_;  ///< min over packets of (wall read time - t)
  std::optional<double> run_to_wall_;     ///< min over polls of (wall poll time - now)
  std::optional<double> previous_poll_;
  std::optional<std::uint32_t> last_sequence_;
  std::map<ObstacleId, double> last_time_;  ///< bridge time of each id's last accepted packet
  PacketCounts counts_;
};

}  // namespace foresight::udp_mocap
