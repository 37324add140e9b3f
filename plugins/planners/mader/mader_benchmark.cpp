// One MADER replan (search, optimisation and checks) on problems like the paper's: the agent
// cruising along +x at 8 m/s, obstacles on constant-velocity forecasts crossing its route 5 to
// 10 m ahead when it gets there (nearer crossings cannot be dodged: at 8 m/s the first segment is
// all but fixed by the start state), other agents on straight committed trajectories nearby. 64 different problems per
// configuration (seeded), each replan timed on its own; the counters give the median and p99 and
// the share solved, and the label the first failure's reason.
//
//   ./build/bench/mader_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>

#include "foresight/run_metrics.hpp"
#include "replan/replanner.hpp"

namespace foresight::mader {
namespace {

constexpr int kProblems = 64;

Trajectory straight_line(double t0, const Vec3& from, const Vec3& velocity, double duration) {
  // A constant-velocity piece then a stop would break continuity; benchmarks only need the motion
  // over the planning horizon, which the piece covers.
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

/// The planner as configs/default.yaml sets it, with MADER's real-time budgets (nlopt_joint is
/// anytime and uses its whole share).
MaderOptions paper_options(OptimizerKind optimizer) {
  MaderOptions options;
  options.realtime_budget = true;
  options.limits = {Vec3::Constant(10.0), Vec3::Constant(20.0), Vec3::Constant(30.0)};
  options.planning_radius = 10.0;
  options.factor_alloc = 1.5;
  options.optimizer = optimizer;
  return options;
}

void replan(benchmark::State& state, OptimizerKind optimizer) {
  const auto obstacles = static_cast<int>(state.range(0));
  const auto agents = static_cast<int>(state.range(1));
  std::vector<PlanningProblem> problems;
  for (int i = 0; i < kProblems; ++i) problems.push_back(make_problem(obstacles, agents, 1000 + i));
  Replanner replanner(paper_options(optimizer), 7);
  std::vector<double> seconds;
  int solved = 0;
  std::string first_failure;
  std::size_t next = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const PlanResult result = replanner.plan(problems[next], Deadline::in_seconds(0.5));
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    solved += has_solution(result.status) ? 1 : 0;
    if (!has_solution(result.status) && first_failure.empty()) first_failure = result.message;
    benchmark::DoNotOptimize(result);
    next = (next + 1) % problems.size();
  }
  const LatencySummary summary = LatencySummary::of(seconds);
  state.counters["median_ms"] = summary.median * 1e3;
  state.counters["p99_ms"] = summary.p99 * 1e3;
  state.counters["solved"] = static_cast<double>(solved) / static_cast<double>(seconds.size());
  if (!first_failure.empty()) state.SetLabel("first failure: " + first_failure);
}

void FixedPlanes(benchmark::State& state) { replan(state, OptimizerKind::fixed_planes); }
void NloptJoint(benchmark::State& state) { replan(state, OptimizerKind::nlopt_joint); }

void Sizes(benchmark::internal::Benchmark* b) {
  for (const int obstacles : {1, 5, 10, 20}) b->Args({obstacles, 0});
  for (const int agents : {1, 4, 8}) b->Args({5, agents});
  b->ArgNames({"obstacles", "agents"})->Unit(benchmark::kMillisecond);
}

BENCHMARK(FixedPlanes)->Apply(Sizes);
BENCHMARK(NloptJoint)->Apply(Sizes);

}  // namespace
}  // namespace foresight::mader

BENCHMARK_MAIN();
