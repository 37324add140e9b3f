// How long one direct plan() takes, from hover and from a flight in progress.
#include <benchmark/benchmark.h>

#include "direct_planner.hpp"

namespace foresight {
namespace {

DirectPlanner& planner() {
  static DirectPlanner instance;
  static const bool configured = [] {
    Params params;
    params.set("v_max", 10.0);
    params.set("a_max", 20.0);
    instance.configure(params, PluginContext{});
    return true;
  }();
  (void)configured;
  return instance;
}

void BM_PlanFromHover(benchmark::State& state) {
  PlanningProblem problem;
  problem.committed = Trajectory::hold(0.0, Vec3::Zero());
  problem.goal = Vec3(90.0, 3.0, 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(planner().plan(problem, Deadline::never()));
}
BENCHMARK(BM_PlanFromHover);

void BM_PlanFromAFlightInProgress(benchmark::State& state) {
  const FlightStart launch{Vec3::Zero(), Vec3(3.0, 1.0, 0.0), Vec3(1.0, 0.0, 0.0)};
  PlanningProblem problem;
  problem.earliest_start = 1.0;
  problem.committed = Trajectory({minimum_jerk_piece(0.0, launch, Vec3(30.0, 0.0, 2.0), 8.0)});
  problem.goal = Vec3(50.0, -20.0, 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(planner().plan(problem, Deadline::never()));
}
BENCHMARK(BM_PlanFromAFlightInProgress);

}  // namespace
}  // namespace foresight

BENCHMARK_MAIN();
