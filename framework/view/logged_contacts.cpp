#include "view/logged_contacts.hpp"

#include <algorithm>
#include <tuple>

#include "foresight/geometry.hpp"
#include "view/view_error.hpp"

namespace foresight {
namespace {

/// Runs of consecutive true values of in_contact(i), i over the logged steps, as contacts.
template <typename InContact>
void add_contact_runs(const std::vector<double>& times, LoggedContact pattern,
                      const InContact& in_contact, std::vector<LoggedContact>& out) {
  bool touching = false;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const bool now = in_contact(i);
    if (now && !touching) {
      pattern.start = times[i];
      out.push_back(pattern);
    }
    if (now) out.back().end = times[i];
    touching = now;
  }
}

}  // namespace

std::vector<LoggedContact> logged_contacts(const RecordedRun& run) {
  std::vector<LoggedContact> contacts;
  if (run.agents.empty()) return contacts;
  const std::vector<double>& times = run.agents.front().truth.times;
  auto same_times = [&](const TimedPath& path) { return path.times == times; };
  // Obstacles known only by forecasts (no simulated world) have no truth to touch.
  auto truthless = [](const RecordedObstacle& o) { return o.truth.times.empty(); };
  const bool aligned =
      std::all_of(run.agents.begin(), run.agents.end(),
                  [&](const RecordedAgent& a) { return same_times(a.truth); }) &&
      std::all_of(run.obstacles.begin(), run.obstacles.end(),
                  [&](const RecordedObstacle& o) { return truthless(o) || same_times(o.truth); });
  if (!aligned)
    throw ViewError(run.directory +
                    "/run.csv: the agents and obstacles are not logged at the same steps");
  for (std::size_t a = 0; a < run.agents.size(); ++a) {
    const RecordedAgent& agent = run.agents[a];
    for (std::size_t o = 0; o < run.obstacles.size(); ++o) {
      const RecordedObstacle& obstacle = run.obstacles[o];
      if (truthless(obstacle)) continue;
      add_contact_runs(
          times, LoggedContact{a, false, o, 0.0, 0.0},
          [&](std::size_t i) {
            const AxisAlignedBox box{obstacle.truth.positions[i], obstacle.half_extent};
            return sphere_intersects_box(agent.truth.positions[i], agent.radius, box);
          },
          contacts);
    }
    for (std::size_t b = a + 1; b < run.agents.size(); ++b) {
      const RecordedAgent& other = run.agents[b];
      add_contact_runs(
          times, LoggedContact{a, true, b, 0.0, 0.0},
          [&](std::size_t i) {
            return (agent.truth.positions[i] - other.truth.positions[i]).norm() <=
                   agent.radius + other.radius;
          },
          contacts);
    }
  }
  std::stable_sort(contacts.begin(), contacts.end(),
                   [](const LoggedContact& x, const LoggedContact& y) {
                     return std::tie(x.start, x.agent, x.with_agent, x.other) <
                            std::tie(y.start, y.agent, y.with_agent, y.other);
                   });
  return contacts;
}

}  // namespace foresight
