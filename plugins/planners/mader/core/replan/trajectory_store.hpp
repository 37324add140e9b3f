// TrajectoryStore: what an RMADER agent knows of the other agents' trajectories, kept by RMADER's
// storing rules (the RMADER paper's trajectory-storing-and-checking approach).
//
//   - a committed message replaces that agent's stored committed trajectory and every candidate
//     it sent no later than the message: the candidate it confirms, and older ones it abandoned;
//   - an uncommitted message (a candidate) is stored alongside the agent's committed trajectory
//     and its other candidates, so that the agent avoids both the trajectory the other flies and
//     the one it may switch to.
// Upstream replaces every entry on a committed message; keeping the candidates sent after it
// differs only when the channel reorders one agent's messages (jitter), where upstream would
// forget a candidate still in its delay check.
//
// Messages are told apart by sender, commit flag and sent_time (the sender's clock, so the order
// of one sender's messages is right whatever the clock offsets). A message seen twice, or older
// than the sender's stored committed trajectory, changes nothing.
#pragma once

#include <vector>

#include "foresight/planner.hpp"

namespace foresight::mader {

class TrajectoryStore {
 public:
  /// Stores `message` by the rules above; false when it changes nothing.
  bool add(const SharedTrajectory& message);

  /// Every stored trajectory, committed or not, in the order stored.
  const std::vector<SharedTrajectory>& entries() const { return entries_; }

 private:
  const SharedTrajectory* committed_of(AgentIndex agent) const;
  bool holds_candidate(AgentIndex agent, double sent_time) const;

  std::vector<SharedTrajectory> entries_;
};

}  // namespace foresight::mader
