// Cost of one step of a swarm's broadcasts: N agents spread evenly through a cube of 2 m per
// agent^(1/3) side (a density that stays the same as the swarm grows), each broadcasting one
// trajectory, then each receiving what arrived. All-to-all (no range) is N - 1 copies a broadcast,
// quadratic per step; with a 6 m range the bus places the agents in its grid and each broadcast
// reaches its neighbours only, so the time per agent stays flat.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "comm/comm_bus.hpp"

namespace foresight {
namespace {

std::vector<Vec3> spread(std::size_t count) {
  std::mt19937_64 random(11);
  const double side = 2.0 * std::cbrt(static_cast<double>(count));
  std::uniform_real_distribution<double> coordinate(0.0, side);
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < count; ++i)
    points.emplace_back(coordinate(random), coordinate(random), coordinate(random));
  return points;
}

void broadcast_step(benchmark::State& state, double range) {
  const auto count = static_cast<std::size_t>(state.range(0));
  const std::vector<Vec3> places = spread(count);
  CommOptions options;
  options.range = range;
  CommBus bus(count, options, 5);
  SharedTrajectory message;
  message.radius = 0.15;
  message.committed = true;
  double t = 0.0;
  std::size_t delivered = 0;
  for (auto _ : state) {
    if (bus.range_limited()) bus.place_agents(places);
    for (std::size_t i = 0; i < count; ++i) {
      message.agent = static_cast<AgentIndex>(i);
      message.trajectory = Trajectory::hold(t, places[i]);
      message.sent_time = t;
      bus.broadcast(message);
    }
    for (std::size_t i = 0; i < count; ++i)
      delivered += bus.deliver(static_cast<AgentIndex>(i), t).size();
    t += 0.01;
  }
  state.counters["copies_per_agent"] =
      benchmark::Counter(static_cast<double>(delivered) / static_cast<double>(count),
                         benchmark::Counter::kAvgIterations);
  state.counters["per_agent"] =
      benchmark::Counter(static_cast<double>(count), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

void BM_AllToAll(benchmark::State& state) {
  broadcast_step(state, std::numeric_limits<double>::infinity());
}
void BM_Range6m(benchmark::State& state) { broadcast_step(state, 6.0); }

BENCHMARK(BM_AllToAll)->RangeMultiplier(4)->Range(8, 512)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Range6m)->RangeMultiplier(4)->Range(8, 512)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace foresight

BENCHMARK_MAIN();
