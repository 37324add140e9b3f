// One EGO replan (optimisation, repairs and the final collision check) on problems like the
// paper's, the problems of every planner benchmark (plugins/planners/common/replan_benchmark.hpp),
// so its figures sit beside mader_benchmark's. 64 different problems per configuration (seeded),
// each replan timed on its own; the counters give the median and p99, the share solved and the
// L-BFGS iterations per replan, and the label the first failure's reason.
//
//   ./build/bench/ego_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "core/ego_replanner.hpp"
#include "replan_benchmark.hpp"

namespace foresight::ego {
namespace {

using planner_benchmark::crossing_sizes;
using planner_benchmark::problems_for;
using planner_benchmark::ReplanTally;

/// EGO's defaults with the paper's limits, as configs/scenarios/paper_crossing.yaml sets them.
EgoOptions paper_options() {
  EgoOptions options;
  options.max_vel = 10.0;
  options.max_acc = 20.0;
  return options;
}

void Replan(benchmark::State& state) {
  const std::vector<PlanningProblem> problems = problems_for(state);
  EgoReplanner replanner(paper_options());
  ReplanTally tally;
  std::size_t next = 0;
  for (auto _ : state) {
    tally.time(
        [&](const PlanningProblem& problem) { return replanner.plan(problem, Deadline::never()); },
        problems[next]);
    next = (next + 1) % problems.size();
  }
  tally.report(state, /*with_iterations=*/true);
}

BENCHMARK(Replan)->Apply(crossing_sizes);

}  // namespace
}  // namespace foresight::ego

BENCHMARK_MAIN();
