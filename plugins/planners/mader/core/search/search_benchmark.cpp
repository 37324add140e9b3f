// One octopus search per iteration on a mid-flight replan of the paper's setup (v_max 10 m/s,
// a_max 20, j_max 30; agent radius 0.15 m, 0.3 m obstacle boxes) with 0 to 20 obstacles whose
// constant-velocity forecasts cross the route, at MADER's and RMADER's voxel fractions.
// Counters: expansions and Separator calls per search, and whether the guess is collision-free.
// BM_FailingSearch: a search that fails, with and without the boxes HullCores finds in its hulls.
#include <benchmark/benchmark.h>

#include <cmath>

#include "search/octopus_search.hpp"
#include "separation/interval_hulls.hpp"
#include "spline/spline_basis.hpp"
#include "spline/time_allocation.hpp"

namespace foresight::mader {
namespace {

constexpr int kNumPol = 4;
constexpr double kOwnRadius = 0.15;
/// MADER's time allocation ignores the jerk; with j_max = 30 the spline needs about twice the
/// double integrator's time to stop near the sub-goal.
constexpr double kFactorAlloc = 2.0;

/// Obstacle k of n crosses the route (the x axis) at x_k in [1.5, 3.8] m, at a time spread over
/// [0.3, 1.5] s (golden-ratio steps), moving sideways at 2 m/s; its forecast's covariance grows
/// as a CV filter's does.
Forecast crossing_forecast(int k, int n) {
  const double x = 1.5 + 2.3 * (k + 0.5) / n;
  const double z = 0.4 * ((k % 3) - 1);
  const Vec3 velocity(0.0, (k % 2 == 0) ? 2.0 : -2.0, 0.0);
  const double golden = 0.6180339887498949 * k;
  const double crossing_time = 0.3 + 1.2 * (golden - std::floor(golden));
  Forecast forecast;
  forecast.obstacle = k;
  forecast.step = 0.1;
  forecast.half_extent = Vec3::Constant(0.15);
  forecast.margin = 0.05;
  for (int i = 0; i <= 30; ++i) {
    const double t = forecast.time_at(static_cast<std::size_t>(i));
    forecast.means.push_back(Vec3(x, 0.0, z) + (t - crossing_time) * velocity);
    forecast.covariances.push_back(Mat3::Identity() * (0.0004 + 0.002 * t * t));
  }
  return forecast;
}

struct Replan {
  planners::SplineBasis basis{kNumPol};
  SplineProblem problem;

  explicit Replan(int obstacles) {
    problem.basis = &basis;
    problem.p0 = Vec3::Zero();
    problem.v0 = Vec3(3.0, 0.0, 0.0);
    problem.goal = Vec3(4.0, 0.0, 0.0);  // the sub-goal on the planning sphere
    problem.sphere_radius = 4.0;
    problem.limits.v_max = Vec3::Constant(10.0);
    problem.limits.a_max = Vec3::Constant(20.0);
    problem.limits.j_max = Vec3::Constant(30.0);
    const double total = kFactorAlloc * planners::min_time_double_integrator(
                                            problem.p0, problem.v0, problem.goal,
                                            problem.limits.v_max, problem.limits.a_max);
    problem.grid = {0.0, total / kNumPol, kNumPol};
    for (int k = 0; k < obstacles; ++k) {
      problem.obstacles.push_back(
          obstacle_hulls(crossing_forecast(k, obstacles), problem.grid, kOwnRadius));
    }
  }
};

/// range(0) obstacles, range(1) fraction_voxel_size in percent (MADER 50, RMADER 10).
void BM_OctopusSearch(benchmark::State& state) {
  const Replan replan(static_cast<int>(state.range(0)));
  OctopusOptions options;
  options.fraction_voxel_size = static_cast<double>(state.range(1)) / 100.0;
  OctopusSearch search(options);
  bool collision_free = false;
  for (auto _ : state) {
    auto solution = search.run(replan.problem, Deadline::never(), 42);
    collision_free = solution && solution->collision_free;
    benchmark::DoNotOptimize(solution);
  }
  state.counters["expansions"] = static_cast<double>(search.stats().expansions);
  state.counters["separations"] = static_cast<double>(search.stats().separations);
  state.counters["collision_free"] = collision_free ? 1.0 : 0.0;
}

BENCHMARK(BM_OctopusSearch)
    ->ArgsProduct({{0, 1, 5, 10, 20}, {50, 10}})
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

/// The search of a replan that fails (a forecast whose uncertainty covers the route from the second
/// interval on, as a failed replan's first attempt sees it), with range(0) = 1 the obstacle's
/// hulls as the replanner builds them (runs of boxes: HullCores certifies the intersections and
/// the pruning refuses nodes at once) and range(0) = 0 the same hulls with an interior vertex
/// added (no cores found: every refusal is a GJK run), so the two show what the certificates save.
void BM_FailingSearch(benchmark::State& state) {
  Replan replan(0);
  Forecast covering = crossing_forecast(0, 1);
  for (Mat3& p : covering.covariances) p = Mat3::Identity() * 4.0;  // 2 m, one sigma
  for (Vec3& mean : covering.means) mean = Vec3(2.5, 0.0, 0.0);
  IntervalHulls hulls = obstacle_hulls(covering, replan.problem.grid, kOwnRadius);
  hulls[0] = hulls[0].colwise() + Vec3(0.0, 0.0, 50.0);  // the first interval is clear
  if (state.range(0) == 0)
    for (Eigen::Matrix3Xd& hull : hulls) {
      const Vec3 inside = hull.rowwise().mean();
      hull.conservativeResize(Eigen::NoChange, hull.cols() + 1);
      hull.col(hull.cols() - 1) = inside;
    }
  replan.problem.obstacles.push_back(hulls);
  OctopusSearch search({});
  for (auto _ : state) benchmark::DoNotOptimize(search.run(replan.problem, Deadline::never(), 42));
  state.counters["expansions"] = static_cast<double>(search.stats().expansions);
  state.counters["separations"] = static_cast<double>(search.stats().separations);
  state.counters["pruned"] = static_cast<double>(search.stats().pruned);
}

BENCHMARK(BM_FailingSearch)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace foresight::mader

BENCHMARK_MAIN();
