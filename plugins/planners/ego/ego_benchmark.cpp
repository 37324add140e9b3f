// One EGO replan (optimisation, repairs and the final collision check) on problems like the
// paper's, the same family as mader_benchmark: the agent cruising along +x at 8 m/s, obstacles on
// constant-velocity forecasts crossing its route 5 to 10 m ahead when it gets there, other agents
// on straight trajectories nearby. 64 different problems per configuration (seeded), each replan
// timed on its own; the counters give the median and p99, the share solved and the L-BFGS
// iterations per replan, and the label the first failure's reason.
//
//   ./build/bench/ego_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <random>

#include "core/ego_replanner.hpp"
#include "foresight/run_metrics.hpp"

namespace foresight::ego {
namespace {

constexpr int kProblems = 64;

Trajectory straight_line(double t0, const Vec3& from, const Vec3& velocity, double duration) {
  // Only the motion over the planning horizon matters here, which the piece covers.
  TrajectoryPiece piece;
  piece.start_time = t0;
  piece.duration = duration;
  piece.position.col(0) = from;
  piece.position.col(1) = velocity;
  return Trajectory({piece});
}

Forecast cv_forecast(ObstacleId id, double t0, const Vec3& position, const Vec3& velocity, double sigma) {
  Forecast f;
  f.obstacle = id;
  f.start_time = t0;
  f.step = 0.1;
  f.half_extent = Vec3::Constant(0.15);
  for (int k = 0; k <= 20; ++k) {
    const double ahead = 0.1 * k;
    f.means.push_back(position + velocity * ahead);
    f.covariances.push_back(Mat3::Identity() * (sigma * sigma * (1.0 + ahead * ahead)));
  }
  return f;
}

PlanningProblem make_problem(int obstacles, int agents, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  PlanningProblem p;
  p.now = 0.0;
  p.earliest_start = 0.05;
  p.radius = 0.15;
  p.goal = Vec3(90.0, 0.0, 1.0);
  p.committed = straight_line(0.0, Vec3(0.0, 0.0, 1.0), Vec3(8.0, 0.0, 0.0), 10.0);
  p.state.position = Vec3(0.0, 0.0, 1.0);
  p.state.velocity = Vec3(8.0, 0.0, 0.0);
  for (int i = 0; i < obstacles; ++i) {
    const Vec3 crossing(uniform(5.0, 10.0), uniform(-1.0, 1.0), 1.0 + uniform(-0.5, 0.5));
    const Vec3 velocity = Vec3(uniform(-5.0, 0.0), uniform(-3.0, 3.0), uniform(-1.0, 1.0));
    const double arrival = crossing.x() / 8.0;
    p.obstacles.push_back(cv_forecast(i + 1, 0.0, crossing - velocity * arrival, velocity, 0.1));
  }
  for (int i = 0; i < agents; ++i) {
    SharedTrajectory other;
    other.agent = i + 1;
    other.radius = 0.15;
    other.committed = true;
    const Vec3 from(uniform(3.0, 9.0), uniform(-4.0, 4.0), 1.0);
    other.trajectory = straight_line(0.0, from, Vec3(uniform(-2.0, 2.0), uniform(-2.0, 2.0), 0.0), 10.0);
    p.others.push_back(other);
  }
  return p;
}

/// EGO's defaults with the paper's limits, as configs/scenarios/paper_crossing.yaml sets them.
EgoOptions paper_options() {
  EgoOptions options;
  options.max_vel = 10.0;
  options.max_acc = 20.0;
  return options;
}

void Replan(benchmark::State& state) {
  const auto obstacles = static_cast<int>(state.range(0));
  const auto agents = static_cast<int>(state.range(1));
  std::vector<PlanningProblem> problems;
  for (int i = 0; i < kProblems; ++i) problems.push_back(make_problem(obstacles, agents, 1000 + static_cast<std::uint64_t>(i)));
  EgoReplanner replanner(paper_options());
  std::vector<double> seconds;
  int solved = 0;
  long iterations = 0;
  std::string first_failure;
  std::size_t next = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const PlanResult result = replanner.plan(problems[next], Deadline::never());
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    solved += has_solution(result.status) ? 1 : 0;
    iterations += result.stats.iterations;
    if (!has_solution(result.status) && first_failure.empty()) first_failure = result.message;
    benchmark::DoNotOptimize(result);
    next = (next + 1) % problems.size();
  }
  const LatencySummary summary = LatencySummary::of(seconds);
  state.counters["median_ms"] = summary.median * 1e3;
  state.counters["p99_ms"] = summary.p99 * 1e3;
  state.counters["solved"] = static_cast<double>(solved) / static_cast<double>(seconds.size());
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(seconds.size());
  if (!first_failure.empty()) state.SetLabel("first failure: " + first_failure);
}

void Sizes(benchmark::internal::Benchmark* b) {
  for (const int obstacles : {1, 5, 10, 20}) b->Args({obstacles, 0});
  for (const int agents : {1, 4, 8}) b->Args({5, agents});
  b->ArgNames({"obstacles", "agents"})->Unit(benchmark::kMillisecond);
}

BENCHMARK(Replan)->Apply(Sizes);

}  // namespace
}  // namespace foresight::ego

BENCHMARK_MAIN();
