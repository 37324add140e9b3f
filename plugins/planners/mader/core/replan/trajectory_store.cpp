#include "replan/trajectory_store.hpp"

#include <algorithm>

namespace foresight::mader {

const SharedTrajectory* TrajectoryStore::committed_of(AgentIndex agent) const {
  for (const SharedTrajectory& entry : entries_)
    if (entry.agent == agent && entry.committed) return &entry;
  return nullptr;
}

bool TrajectoryStore::holds_candidate(AgentIndex agent, double sent_time) const {
  return std::any_of(entries_.begin(), entries_.end(), [&](const SharedTrajectory& entry) {
    return entry.agent == agent && !entry.committed && entry.sent_time == sent_time;
  });
}

bool TrajectoryStore::add(const SharedTrajectory& message) {
  const SharedTrajectory* committed = committed_of(message.agent);
  if (committed != nullptr && (message.sent_time < committed->sent_time ||
                               (message.committed && message.sent_time == committed->sent_time)))
    return false;
  if (!message.committed) {
    if (holds_candidate(message.agent, message.sent_time)) return false;
    entries_.push_back(message);
    return true;
  }
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [&](const SharedTrajectory& entry) {
                                  return entry.agent == message.agent &&
                                         (entry.committed || entry.sent_time <= message.sent_time);
                                }),
                 entries_.end());
  entries_.push_back(message);
  return true;
}

}  // namespace foresight::mader
