#include "metrics/agent_pairs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace foresight::detail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

Pairs brute_force(const std::vector<SweptAgent>& agents) {
  Pairs pairs;
  for (std::size_t i = 0; i < agents.size(); ++i)
    for (std::size_t j = i + 1; j < agents.size(); ++j)
      if (must_scan(agents[i], agents[j])) pairs.emplace_back(i, j);
  return pairs;
}

TEST(MustScan, SkipsAPairOnlyWhenItsGapBeatsContactAndBothClosestApproaches) {
  // 5 m apart, each within 0.1 m of its start: gap 4.8 m.
  const SweptAgent a{Vec3::Zero(), 0.1, 0.15, kInfinity};
  SweptAgent b{Vec3(5, 0, 0), 0.1, 0.15, 4.0};
  EXPECT_TRUE(must_scan(a, b)) << "a has no closest approach yet";
  const SweptAgent near{Vec3::Zero(), 0.1, 0.15, 4.0};
  EXPECT_FALSE(must_scan(near, b));
  b.closest_approach = 5.0;
  EXPECT_TRUE(must_scan(near, b)) << "the pair could set b's closest approach";
  const SweptAgent big{Vec3::Zero(), 0.1, 2.5, 1.0};
  const SweptAgent other{Vec3(5, 0, 0), 0.1, 2.5, 1.0};
  EXPECT_TRUE(must_scan(big, other)) << "5 m contact distance: they can touch";
}

TEST(NearAgentPairs, AgentsOnALineScanOnlyTheirNeighbours) {
  // 200 agents 5 m apart, each with a closest approach of 5 m: only the 199 neighbour pairs (gap
  // 4.8 m) can set one; the next ones (gap 9.8 m) cannot.
  std::vector<SweptAgent> agents;
  for (int i = 0; i < 200; ++i) agents.push_back({Vec3(5.0 * i, 0, 0), 0.1, 0.15, 5.0});
  const Pairs pairs = near_agent_pairs(agents);
  ASSERT_EQ(pairs.size(), 199U);
  for (std::size_t k = 0; k < pairs.size(); ++k) EXPECT_EQ(pairs[k], std::make_pair(k, k + 1));
}

TEST(NearAgentPairs, AreTheBruteForcePairsInLexicographicOrder) {
  std::mt19937_64 generator(3);
  std::uniform_real_distribution<double> place(-20.0, 20.0);
  std::uniform_real_distribution<double> reach(0.0, 0.5);
  std::uniform_real_distribution<double> radius(0.05, 1.0);
  std::uniform_real_distribution<double> closest(0.0, 8.0);
  std::bernoulli_distribution none_yet(0.05);
  for (const std::size_t count : {0U, 1U, 2U, 17U, 150U}) {
    std::vector<SweptAgent> agents;
    for (std::size_t i = 0; i < count; ++i)
      agents.push_back({Vec3(place(generator), place(generator), place(generator)),
                        reach(generator), radius(generator),
                        none_yet(generator) ? kInfinity : closest(generator)});
    if (count > 3) agents[2].start.x() = agents[1].start.x();  // a tie in the sweep's order
    EXPECT_EQ(near_agent_pairs(agents), brute_force(agents)) << count << " agents";
  }
}

TEST(NearAgentPairs, ANonFiniteMotionGivesEveryPairForTheScanToReport) {
  std::vector<SweptAgent> agents(4, SweptAgent{Vec3::Zero(), 0.1, 0.15, 1.0});
  for (std::size_t i = 0; i < agents.size(); ++i)
    agents[i].start.x() = 100.0 * static_cast<double>(i);
  agents[3].start.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(near_agent_pairs(agents).size(), 6U);
}

}  // namespace
}  // namespace foresight::detail
