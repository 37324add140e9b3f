// One MADER replan (search, optimisation and checks) on the problems of every planner benchmark
// (plugins/planners/common/replan_benchmark.hpp: like the paper's). 64 different problems per
// configuration (seeded), each replan timed on its own; the counters give the median and p99 and
// the share solved, and the label the first failure's reason.
//
//   ./build/bench/mader_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "replan/replanner.hpp"
#include "replan_benchmark.hpp"

namespace foresight::mader {
namespace {

using planner_benchmark::crossing_sizes;
using planner_benchmark::problems_for;
using planner_benchmark::ReplanTally;

/// The planner as configs/default.yaml sets it (four collision intervals a segment unless
/// `pieces` says otherwise, uncertainty retries down to 0.05 m), with MADER's real-time budgets
/// (nlopt_joint is anytime and uses its whole share).
MaderOptions paper_options(OptimizerKind optimizer, int pieces = 4) {
  MaderOptions options;
  options.separation_pieces = pieces;
  options.uncertainty_cap = 0.05;
  options.realtime_budget = true;
  options.limits = {Vec3::Constant(10.0), Vec3::Constant(20.0), Vec3::Constant(30.0)};
  options.planning_radius = 10.0;
  options.factor_alloc = 1.5;
  options.optimizer = optimizer;
  return options;
}

void replan(benchmark::State& state, OptimizerKind optimizer, int pieces = 4) {
  const std::vector<PlanningProblem> problems = problems_for(state);
  Replanner replanner(paper_options(optimizer, pieces), 7);
  ReplanTally tally;
  std::size_t next = 0;
  for (auto _ : state) {
    tally.time(
        [&](const PlanningProblem& problem) {
          return replanner.plan(problem, Deadline::in_seconds(0.5));
        },
        problems[next]);
    next = (next + 1) % problems.size();
  }
  tally.report(state, /*with_iterations=*/false);
}

void FixedPlanes(benchmark::State& state) { replan(state, OptimizerKind::fixed_planes); }
void NloptJoint(benchmark::State& state) { replan(state, OptimizerKind::nlopt_joint); }
/// MADER's own formulation, one collision interval a segment, for comparison.
void FixedPlanesOnePiece(benchmark::State& state) { replan(state, OptimizerKind::fixed_planes, 1); }

BENCHMARK(FixedPlanes)->Apply(crossing_sizes);
BENCHMARK(FixedPlanesOnePiece)->Apply(crossing_sizes);
BENCHMARK(NloptJoint)->Apply(crossing_sizes);

}  // namespace
}  // namespace foresight::mader

BENCHMARK_MAIN();
