// CommBus: the broadcast channel over which agents share their trajectories (MADER's decentralised
// protocol), with a configurable delay and drop rate per message, and a clock offset per agent.
//
// Every broadcast is delivered to every other agent independently: each copy gets its own delay
// (fixed plus a uniform random part) and its own drop draw. Draws come from the seed, the
// (sender, receiver) pair and the sender's count of broadcasts only, so a run is reproducible and
// two pipelines with the same seed see the same channel.
//
// The draws of the k-th broadcast of a sender to one receiver are outputs 2k and 2k + 1 of a
// SplitMix64 stream seeded by a splitmix64 mix of (seed, sender, receiver), read by position, so
// the bus keeps a count per sender and nothing per pair (a generator per pair, a std::mt19937_64,
// would hold 2.5 KB each: 655 MB for 512 agents all-to-all). A draw in [0, 1) is (x >> 11) * 2^-53,
// which, unlike std::uniform_real_distribution, is the same with every standard library. Every
// copy has its two draws (drop, then jitter) whether or not it is dropped, and they depend on
// nothing but the pair and the sender's own count, so the k-th message of a pair sees the same
// draws under any drop rate, delay or other traffic: A/B runs share their channel noise.
//
// Range: with a finite `range`, a broadcast reaches only the agents within that distance of the
// sender (centre to centre, at the positions last given to place_agents()), as a radio of that
// reach would; the others get no copy and no draw. The receivers are found in a grid of cells of
// side `range` (a hair more, for rounding; a scan of every agent when they are more than a
// million cells from the origin), so a broadcast costs the agents near the sender, not the swarm:
// the bus's work grows with the agents times their neighbours instead of with the square of the
// swarm. The copies a pair does exchange see the same draws as they would with an infinite range.
// The default, infinite, is MADER's all-to-all channel.
//
// Clock offsets: agent i's clock reads the run's time plus clock_offsets[i]. They change the time
// stamps only: a delivered copy's sent_time is in the sender's clock and its received_time in the
// receiver's, so the age a receiver measures (received_time - sent_time) is the true delay plus
// offset(receiver) - offset(sender), and may be negative. When a copy arrives, and the times of the
// trajectories themselves, stay on the run's clock: the agents share one time base for where they
// fly (as with a motion-capture time service), only their message stamps are off.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "foresight/planner.hpp"
#include "foresight/types.hpp"

namespace foresight {

struct CommOptions {
  double delay = 0.0;         ///< s added to every message, >= 0
  double delay_jitter = 0.0;  ///< s, an extra delay uniform in [0, delay_jitter), >= 0
  double drop_rate = 0.0;     ///< probability that one copy of a message is lost, in [0, 1]
  /// s, agent i's clock minus the run's clock, one per agent; empty: every clock is the run's.
  std::vector<double> clock_offsets;
  /// m, how far a broadcast reaches (> 0); infinity: every agent.
  double range = std::numeric_limits<double>::infinity();
};

struct CommCounts {
  std::size_t sent = 0;  ///< copies (one per receiver in range)
  std::size_t dropped = 0;
  std::size_t delivered = 0;
};

class CommBus {
 public:
  /// Throws std::invalid_argument for no agents, options out of range, or clock_offsets neither
  /// empty nor one finite value per agent (naming the field).
  CommBus(std::size_t agent_count, CommOptions options, std::uint64_t seed);

  /// Where the agents are, one finite position per agent: a finite range applies to these until
  /// the next call (the run gives them at every step). Throws std::invalid_argument for a wrong
  /// count or a position that is not finite.
  void place_agents(const std::vector<Vec3>& positions);
  /// Whether the range limits who hears a broadcast (so that place_agents() matters).
  bool range_limited() const { return std::isfinite(options_.range); }

  /// Sends `message` (sender, trajectory, commit flag, sent_time filled in) to every other agent
  /// in range (every other agent before the first place_agents()).
  /// sent_time is the run's time of sending; the copies carry it in the sender's clock. Throws
  /// std::invalid_argument when the sender is not an agent or sent_time is not finite.
  void broadcast(const SharedTrajectory& message);

  /// Messages for `receiver` that have arrived by `now` (the run's time), in arrival order (equal
  /// arrival times in send order), with received_time set to the arrival time in the receiver's
  /// clock.
  std::vector<SharedTrajectory> deliver(AgentIndex receiver, double now);

  const CommCounts& counts() const { return counts_; }

 private:
  struct InFlight {
    double arrival = 0.0;
    std::uint64_t sequence = 0;  ///< broadcast number: orders equal arrival times
    std::shared_ptr<const SharedTrajectory> message;
  };

  using Cell = std::array<std::int64_t, 3>;
  struct Placed {
    Cell cell;
    std::size_t agent;
    bool operator<(const Placed& other) const {
      return cell != other.cell ? cell < other.cell : agent < other.agent;
    }
  };

  std::size_t checked_agent(AgentIndex agent, const char* role) const;
  double cell_side() const;
  Cell cell_of(const Vec3& position) const;
  /// Adds `other` to receivers_ when it is not the sender and is within range of it (every other
  /// agent is, without a range or before the first place_agents()).
  void add_if_in_range(std::size_t sender, std::size_t other);
  /// The agents other than `sender` that its broadcast reaches, in index order.
  const std::vector<std::size_t>& receivers_of(std::size_t sender);
  /// The copy of the sender's broadcast number `nth`, sent at `sent_time` on the run's clock (the
  /// message carries the sender's).
  void send_copy(std::size_t sender, std::size_t receiver, std::uint64_t nth, double sent_time,
                 std::uint64_t sequence, const std::shared_ptr<const SharedTrajectory>& message);
  double clock_offset(std::size_t agent) const;

  std::size_t agent_count_;
  CommOptions options_;
  std::uint64_t seed_;
  std::uint64_t next_sequence_ = 0;
  std::vector<std::uint64_t> broadcasts_;         ///< per sender, its broadcasts so far
  std::vector<std::vector<InFlight>> in_flight_;  ///< per receiver, a min-heap on arrival
  std::vector<Vec3> positions_;                   ///< empty until place_agents()
  /// The placed agents, sorted by cell; empty when the range is infinite or the agents are too
  /// far out in cells (receivers_of() then scans every agent).
  std::vector<Placed> grid_;
  std::vector<std::size_t> receivers_;  ///< receivers_of()'s answer
  CommCounts counts_;
};

}  // namespace foresight
