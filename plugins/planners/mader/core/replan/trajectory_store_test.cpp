#include "replan/trajectory_store.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace foresight::mader {
namespace {

SharedTrajectory message(AgentIndex agent, bool committed, double sent_time) {
  SharedTrajectory m;
  m.agent = agent;
  m.radius = 0.15;
  m.committed = committed;
  m.sent_time = sent_time;
  m.received_time = sent_time + 0.1;
  m.trajectory = Trajectory::hold(sent_time, Vec3(agent, sent_time, 0.0));
  return m;
}

/// (agent, committed, sent_time) of every entry, in order.
struct Key {
  AgentIndex agent;
  bool committed;
  double sent_time;
  bool operator==(const Key& other) const {
    return agent == other.agent && committed == other.committed && sent_time == other.sent_time;
  }
};
std::vector<Key> keys(const TrajectoryStore& store) {
  std::vector<Key> out;
  for (const SharedTrajectory& entry : store.entries())
    out.push_back({entry.agent, entry.committed, entry.sent_time});
  return out;
}

TEST(TrajectoryStore, CandidatesAreKeptAlongsideTheCommittedTrajectory) {
  TrajectoryStore store;
  EXPECT_TRUE(store.add(message(1, true, 0.0)));
  EXPECT_TRUE(store.add(message(1, false, 0.5)));
  EXPECT_TRUE(store.add(message(1, false, 0.9)));
  EXPECT_EQ(keys(store), (std::vector<Key>{{1, true, 0.0}, {1, false, 0.5}, {1, false, 0.9}}));
}

TEST(TrajectoryStore, ACommittedMessageReplacesThatAgentsTrajectoriesOnly) {
  TrajectoryStore store;
  store.add(message(1, true, 0.0));
  store.add(message(1, false, 0.5));
  store.add(message(2, true, 0.0));
  store.add(message(2, false, 0.4));
  EXPECT_TRUE(store.add(message(1, true, 0.6)));
  EXPECT_EQ(keys(store), (std::vector<Key>{{2, true, 0.0}, {2, false, 0.4}, {1, true, 0.6}}));
}

TEST(TrajectoryStore, ACandidateSentAfterALateCommittedMessageSurvivesIt) {
  // Jitter delivered agent 1's candidate of t = 0.8 before its commit of t = 0.6.
  TrajectoryStore store;
  store.add(message(1, true, 0.0));
  store.add(message(1, false, 0.5));
  store.add(message(1, false, 0.8));
  store.add(message(1, true, 0.6));
  EXPECT_EQ(keys(store), (std::vector<Key>{{1, false, 0.8}, {1, true, 0.6}}));
}

TEST(TrajectoryStore, RepeatedAndStaleMessagesChangeNothing) {
  TrajectoryStore store;
  store.add(message(1, true, 0.6));
  store.add(message(1, false, 0.7));
  EXPECT_FALSE(store.add(message(1, true, 0.6))) << "the same committed message again";
  EXPECT_FALSE(store.add(message(1, false, 0.7))) << "the same candidate again";
  EXPECT_FALSE(store.add(message(1, false, 0.5)))
      << "a candidate older than the committed trajectory";
  EXPECT_FALSE(store.add(message(1, true, 0.2))) << "an older committed trajectory";
  EXPECT_EQ(keys(store), (std::vector<Key>{{1, true, 0.6}, {1, false, 0.7}}));
}

}  // namespace
}  // namespace foresight::mader
