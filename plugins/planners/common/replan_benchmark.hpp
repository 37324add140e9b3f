// Benchmark-only: the family of replanning problems every planner benchmark times, and the
// counters it reports, so that planners are compared on the same problems and the same figures.
//
// The problems are like the paper's: the agent cruising along +x at 8 m/s, obstacles on
// constant-velocity forecasts crossing its route 5 to 10 m ahead when it gets there (nearer
// crossings cannot be dodged: at 8 m/s the first segment is all but fixed by the start state),
// other agents on straight committed trajectories nearby.
#pragma once

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "foresight/planner.hpp"
#include "foresight/run_metrics.hpp"

namespace foresight::planner_benchmark {

/// Seeded problems per configuration; each replan is timed on its own.
constexpr int kProblems = 64;

/// A constant-velocity piece; benchmarks only need the motion over the planning horizon, which
/// the piece covers (a stop after it would break continuity).
inline Trajectory straight_line(double t0, const Vec3& from, const Vec3& velocity,
                                double duration) {
  TrajectoryPiece piece;
  piece.start_time = t0;
  piece.duration = duration;
  piece.position.col(0) = from;
  piece.position.col(1) = velocity;
  return Trajectory({piece});
}

/// A constant-velocity forecast over 2 s whose deviation grows as sigma * sqrt(1 + t^2).
inline Forecast cv_forecast(ObstacleId id, double t0, const Vec3& position, const Vec3& velocity,
                            double sigma) {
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

inline PlanningProblem crossing_problem(int obstacles, int agents, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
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
    other.trajectory =
        straight_line(0.0, from, Vec3(uniform(-2.0, 2.0), uniform(-2.0, 2.0), 0.0), 10.0);
    p.others.push_back(other);
  }
  return p;
}

/// The kProblems problems of one configuration (obstacles = state.range(0), agents = range(1)).
inline std::vector<PlanningProblem> problems_for(const benchmark::State& state) {
  std::vector<PlanningProblem> problems;
  for (int i = 0; i < kProblems; ++i)
    problems.push_back(crossing_problem(static_cast<int>(state.range(0)),
                                        static_cast<int>(state.range(1)),
                                        1000 + static_cast<std::uint64_t>(i)));
  return problems;
}

/// Times every replan and writes the counters: median_ms, p99_ms, solved (share) and, when the
/// planner counts them, iterations per replan; the label holds the first failure's reason.
class ReplanTally {
 public:
  /// Plans `problem` with `plan` (a callable returning PlanResult) and records it.
  template <class Plan>
  void time(Plan&& plan, const PlanningProblem& problem) {
    const auto start = std::chrono::steady_clock::now();
    const PlanResult result = plan(problem);
    seconds_.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    solved_ += has_solution(result.status) ? 1 : 0;
    iterations_ += result.stats.iterations;
    if (!has_solution(result.status) && first_failure_.empty()) first_failure_ = result.message;
    benchmark::DoNotOptimize(result);
  }

  void report(benchmark::State& state, bool with_iterations) const {
    const LatencySummary summary = LatencySummary::of(seconds_);
    const auto count = static_cast<double>(seconds_.size());
    state.counters["median_ms"] = summary.median * 1e3;
    state.counters["p99_ms"] = summary.p99 * 1e3;
    state.counters["solved"] = static_cast<double>(solved_) / count;
    if (with_iterations) state.counters["iterations"] = static_cast<double>(iterations_) / count;
    if (!first_failure_.empty()) state.SetLabel("first failure: " + first_failure_);
  }

 private:
  std::vector<double> seconds_;
  int solved_ = 0;
  long iterations_ = 0;
  std::string first_failure_;
};

/// The sizes every planner benchmark runs: 1, 5, 10 and 20 obstacles alone, then 5 obstacles
/// with 1, 4 and 8 other agents.
inline void crossing_sizes(benchmark::internal::Benchmark* b) {
  for (const int obstacles : {1, 5, 10, 20}) b->Args({obstacles, 0});
  for (const int agents : {1, 4, 8}) b->Args({5, agents});
  b->ArgNames({"obstacles", "agents"})->Unit(benchmark::kMillisecond);
}

}  // namespace foresight::planner_benchmark
