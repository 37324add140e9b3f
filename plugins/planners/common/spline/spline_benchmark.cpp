// Per-segment costs of the spline conversions the planner runs in its inner loops: the committed
// trajectory, and the position and velocity vertices the collision and limit constraints use.
#include <benchmark/benchmark.h>

#include <random>

#include "spline/spline_basis.hpp"

namespace foresight::planners {
namespace {

ControlPoints random_control_points(int count) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  ControlPoints q(3, count);
  for (Eigen::Index i = 0; i < q.size(); ++i) q(i) = coordinate(rng);
  return q;
}

void BM_ToTrajectory(benchmark::State& state) {
  const SplineBasis basis(static_cast<int>(state.range(0)));
  const ControlPoints q = random_control_points(basis.num_control_points());
  for (auto _ : state) benchmark::DoNotOptimize(to_trajectory(q, basis, 0.0, 0.3));
  state.SetItemsProcessed(state.iterations() * basis.num_pol());  // items = segments
}
BENCHMARK(BM_ToTrajectory)->Arg(4)->Arg(8);

void BM_PositionVertices(benchmark::State& state) {
  const auto basis_kind = static_cast<Basis>(state.range(0));
  const SplineBasis basis(4);
  const ControlPoints q = random_control_points(basis.num_control_points());
  for (auto _ : state)
    for (int j = 0; j < basis.num_pol(); ++j) {
      Eigen::Matrix<double, 3, 4> v = q.middleCols<4>(j) * basis.position_vertices(j, basis_kind);
      benchmark::DoNotOptimize(v);
    }
  state.SetItemsProcessed(state.iterations() * basis.num_pol());
  state.SetLabel(to_string(basis_kind));
}
BENCHMARK(BM_PositionVertices)->DenseRange(0, kBasisCount - 1);

void BM_VelocityVertices(benchmark::State& state) {
  const auto basis_kind = static_cast<Basis>(state.range(0));
  const SplineBasis basis(4);
  const ControlPoints q = random_control_points(basis.num_control_points());
  for (auto _ : state)
    for (int j = 0; j < basis.num_pol(); ++j) {
      Eigen::Matrix3d v = q.middleCols<4>(j) * basis.velocity_vertices(j, basis_kind) / 0.3;
      benchmark::DoNotOptimize(v);
    }
  state.SetItemsProcessed(state.iterations() * basis.num_pol());
  state.SetLabel(to_string(basis_kind));
}
BENCHMARK(BM_VelocityVertices)->DenseRange(0, kBasisCount - 1);

void BM_SplineBasisConstruction(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(SplineBasis(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_SplineBasisConstruction)->Arg(4)->Arg(8);

}  // namespace
}  // namespace foresight::planners

BENCHMARK_MAIN();
