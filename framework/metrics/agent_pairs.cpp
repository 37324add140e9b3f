#include "metrics/agent_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace foresight::detail {

namespace {

bool all_finite(const std::vector<SweptAgent>& agents) {
  return std::all_of(agents.begin(), agents.end(), [](const SweptAgent& agent) {
    return agent.start.allFinite() && std::isfinite(agent.reach);
  });
}

std::vector<std::pair<std::size_t, std::size_t>> every_pair(std::size_t count) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = i + 1; j < count; ++j) pairs.emplace_back(i, j);
  return pairs;
}

}  // namespace

bool must_scan(const SweptAgent& a, const SweptAgent& b) {
  const double gap = (a.start - b.start).norm() - a.reach - b.reach;
  const double threshold = std::max({a.radius + b.radius, a.closest_approach, b.closest_approach});
  return !(gap > threshold);
}

std::vector<std::pair<std::size_t, std::size_t>> near_agent_pairs(
    const std::vector<SweptAgent>& agents) {
  if (!all_finite(agents)) return every_pair(agents.size());
  double largest_reach = 0.0;
  double largest_radius = 0.0;
  for (const SweptAgent& agent : agents) {
    largest_reach = std::max(largest_reach, agent.reach);
    largest_radius = std::max(largest_radius, agent.radius);
  }
  std::vector<std::size_t> by_x(agents.size());
  std::iota(by_x.begin(), by_x.end(), std::size_t{0});
  std::sort(by_x.begin(), by_x.end(), [&agents](std::size_t a, std::size_t b) {
    return agents[a].start.x() < agents[b].start.x() ||
           (agents[a].start.x() == agents[b].start.x() && a < b);
  });

  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t k = 0; k < by_x.size(); ++k) {
    const SweptAgent& self = agents[by_x[k]];
    const double window =
        self.reach + largest_reach + std::max(self.radius + largest_radius, self.closest_approach);
    for (std::size_t other = k + 1; other < by_x.size(); ++other) {
      const SweptAgent& next = agents[by_x[other]];
      if (next.start.x() - self.start.x() > window) break;
      if (must_scan(self, next))
        pairs.emplace_back(std::min(by_x[k], by_x[other]), std::max(by_x[k], by_x[other]));
    }
    for (std::size_t other = k; other-- > 0;) {
      const SweptAgent& previous = agents[by_x[other]];
      if (self.start.x() - previous.start.x() > window) break;
      if (must_scan(self, previous))
        pairs.emplace_back(std::min(by_x[k], by_x[other]), std::max(by_x[k], by_x[other]));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace foresight::detail
