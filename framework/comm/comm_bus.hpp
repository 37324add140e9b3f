// CommBus: the broadcast channel over which agents share their trajectories (MADER's decentralised
// protocol), with a configurable delay and drop rate per message.
//
// Every broadcast is delivered to every other agent independently: each copy gets its own delay
// (fixed plus a uniform random part) and its own drop draw. Draws come from the seed and the
// (sender, receiver) pair only, so a run is reproducible and two pipelines with the same seed see
// the same channel.
#pragma once

#include <cstdint>
#include <vector>

#include "foresight/planner.hpp"

namespace foresight {

struct CommOptions {
  double delay = 0.0;         ///< s added to every message
  double delay_jitter = 0.0;  ///< s, an extra delay uniform in [0, delay_jitter]
  double drop_rate = 0.0;     ///< probability that one copy of a message is lost, in [0, 1]
};

struct CommCounts {
  std::size_t sent = 0;       ///< copies (one per receiver)
  std::size_t dropped = 0;
  std::size_t delivered = 0;
};

class CommBus {
 public:
  CommBus(std::size_t agent_count, CommOptions options, std::uint64_t seed);

  /// Sends `message` (sender, trajectory, commit flag, sent_time filled in) to every other agent.
  void broadcast(const SharedTrajectory& message);

  /// Messages for `receiver` that have arrived by `now`, in arrival order, with received_time set.
  std::vector<SharedTrajectory> deliver(AgentIndex receiver, double now);

  const CommCounts& counts() const { return counts_; }
};

}  // namespace foresight
