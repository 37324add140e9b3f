// The optimiser backends on replans like the planner's: num_pol 4, obstacles whose constant-
// velocity forecasts cross the route (0 to 20 of them), and a collision-free guess with the
// Separator's planes (optimization_test_support.hpp). Each iteration solves the next of 16
// problems; the counters give the median and 99th percentile of the time per call, the share of
// calls that returned a solution and the mean over the problems of its cost relative to the
// guess's (lower is better).
//
//   FixedPlanes        the fixed_planes backend (interior-point solver), end to end
//   FixedPlanesSlsqp   the same convex problem with NLopt's LD_SLSQP (the library alternative)
//   NloptJoint         MADER's NLopt backend (AUGLAG + LD_MMA, MADER's tolerances), 50 ms budget
//   NloptJointSlsqp    the same with LD_SLSQP inside AUGLAG
//
// Run: build/bench/mader_optimization_benchmark
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <vector>

#include "foresight/run_metrics.hpp"
#include "optimization/fixed_planes.hpp"
#include "optimization/optimization_test_support.hpp"
#include "optimization/optimizer.hpp"

namespace foresight::mader {
namespace {

constexpr int kProblems = 16;
constexpr double kNloptBudget = 0.05;

const std::vector<testing::Scenario>& scenarios(int obstacles) {
  static std::map<int, std::vector<testing::Scenario>> cache;
  auto& list = cache[obstacles];
  if (list.empty()) {
    testing::ScenarioOptions options;
    options.obstacles = obstacles;
    for (int i = 0; i < kProblems; ++i) {
      list.push_back(testing::crossing_scenario(options, static_cast<std::uint64_t>(i + 1)));
    }
  }
  return list;
}

double guess_cost(const testing::Scenario& scenario) {
  const SplineModel model(scenario.problem);
  return model.cost(model.free_variables(scenario.guess.control_points));
}

/// Times each call of `solve` (returning the cost, or nullopt when it did not solve) and reports
/// the median and p99 time, the share solved, and the mean cost relative to the guess's.
template <typename Solve>
void measure(benchmark::State& state, Solve solve) {
  const auto& problems = scenarios(static_cast<int>(state.range(0)));
  std::vector<double> micros;
  std::size_t solved = 0;
  std::vector<std::optional<double>> relative_cost(problems.size());
  std::size_t next = 0;
  for (auto _ : state) {
    const std::size_t index = next++ % problems.size();
    const testing::Scenario& scenario = problems[index];
    const auto start = std::chrono::steady_clock::now();
    const std::optional<double> cost = solve(scenario);
    micros.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
    if (cost) {
      ++solved;
      relative_cost[index] = *cost / guess_cost(scenario);
    }
  }
  double cost_sum = 0.0;
  int costs = 0;
  for (const std::optional<double>& cost : relative_cost) {
    if (!cost) continue;
    cost_sum += *cost;
    ++costs;
  }
  const LatencySummary summary = LatencySummary::of(micros);
  state.counters["median_us"] = summary.median;
  state.counters["p99_us"] = summary.p99;
  state.counters["solved"] = static_cast<double>(solved) / static_cast<double>(micros.size());
  state.counters["cost_vs_guess"] = costs > 0 ? cost_sum / costs : 0.0;
}

std::optional<double> cost_if_solved(const OptimizerResult& result) {
  return result.solved ? std::optional<double>(result.cost) : std::nullopt;
}

void FixedPlanes(benchmark::State& state) {
  const auto optimizer = make_fixed_planes_optimizer();
  measure(state, [&](const testing::Scenario& scenario) {
    return cost_if_solved(
        optimizer->optimize(scenario.problem, scenario.guess, Deadline::in_seconds(0.1)));
  });
}

void FixedPlanesSlsqp(benchmark::State& state) {
  measure(state, [&](const testing::Scenario& scenario) {
    const SplineModel model(scenario.problem);
    std::string reason;
    const auto fixed = fix_planes(model, scenario.guess, reason);
    if (!fixed) return std::optional<double>();
    const QcqpSolution solution =
        solve_qcqp_slsqp(fixed->qcqp, fixed->start, Deadline::in_seconds(0.1));
    return solution.converged ? std::optional<double>(model.cost(solution.x)) : std::nullopt;
  });
}

void joint(benchmark::State& state, const char* local_algorithm) {
  NloptJointOptions options;
  options.local_algorithm = local_algorithm;
  const auto optimizer = make_nlopt_joint_optimizer(options);
  measure(state, [&](const testing::Scenario& scenario) {
    return cost_if_solved(
        optimizer->optimize(scenario.problem, scenario.guess, Deadline::in_seconds(kNloptBudget)));
  });
}

void NloptJoint(benchmark::State& state) { joint(state, "LD_MMA"); }
void NloptJointSlsqp(benchmark::State& state) { joint(state, "LD_SLSQP"); }

void Obstacles(benchmark::internal::Benchmark* benchmark) {
  for (const int obstacles : {0, 1, 5, 10, 20}) benchmark->Arg(obstacles);
  benchmark->ArgName("obstacles")->Unit(benchmark::kMicrosecond);
}

BENCHMARK(FixedPlanes)->Apply(Obstacles);
BENCHMARK(FixedPlanesSlsqp)->Apply(Obstacles);
BENCHMARK(NloptJoint)->Apply(Obstacles)->Iterations(48);
BENCHMARK(NloptJointSlsqp)->Apply(Obstacles)->Iterations(48);

}  // namespace
}  // namespace foresight::mader

BENCHMARK_MAIN();
