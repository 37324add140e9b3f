// The separator on MADER's shapes (4 own MINVO vertices against an obstacle hull of 16 to 128
// vertices: 2 to 16 inflated boxes), separated and intersecting, and the obstacle hulls of one
// 21-point constant-velocity forecast over MADER's 4 intervals. Target: single-digit
// microseconds per separate() call.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "separation/interval_hulls.hpp"
#include "separation/separator.hpp"

namespace foresight::mader {
namespace {

/// `boxes` boxes of half-size 0.4 m strung along x from `start`, as obstacle hulls are.
Eigen::Matrix3Xd box_chain(int boxes, double start, std::mt19937_64& rng) {
  std::normal_distribution<double> jitter(0.0, 0.05);
  Eigen::Matrix3Xd corners(3, 8 * boxes);
  for (int b = 0; b < boxes; ++b)
    for (int c = 0; c < 8; ++c) {
      const Vec3 centre(start + 0.1 * b + jitter(rng), jitter(rng), 1.0 + jitter(rng));
      const Vec3 sign((c & 1) ? 1.0 : -1.0, (c & 2) ? 1.0 : -1.0, (c & 4) ? 1.0 : -1.0);
      corners.col(8 * b + c) = centre + 0.4 * sign;
    }
  return corners;
}

/// A curved own segment's tetrahedron near the origin, one per candidate (the search varies it).
std::vector<Eigen::Matrix<double, 3, 4>> own_tetrahedra(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 0.3);
  std::vector<Eigen::Matrix<double, 3, 4>> tetrahedra(256);
  for (auto& t : tetrahedra)
    for (int i = 0; i < 4; ++i)
      t.col(i) = Vec3(0.3 * i + normal(rng), normal(rng), 1.0 + normal(rng));
  return tetrahedra;
}

/// range(0): obstacle vertices (multiple of 8); range(1): 1 = separated (gap ~1 m), 0 =
/// overlapping.
void BM_Separate(benchmark::State& state) {
  std::mt19937_64 rng(11);
  const int boxes = static_cast<int>(state.range(0)) / 8;
  const bool separated = state.range(1) == 1;
  const Eigen::Matrix3Xd obstacle = box_chain(boxes, separated ? 2.4 : 0.3, rng);
  const auto own = own_tetrahedra(rng);
  Separator separator;
  std::size_t i = 0;
  std::size_t planes = 0;
  for (auto _ : state) {
    const std::optional<Plane> plane = separator.separate(obstacle, own[i++ & 255]);
    planes += plane.has_value() ? 1 : 0;
    benchmark::DoNotOptimize(plane);
  }
  state.counters["separated_fraction"] =
      static_cast<double>(planes) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Separate)
    ->ArgNames({"obstacle_vertices", "separated"})
    ->ArgsProduct({{16, 64, 128}, {1, 0}});

void BM_ObstacleHullsCvForecast(benchmark::State& state) {
  Forecast forecast;
  forecast.start_time = 0.0;
  forecast.step = 0.1;
  forecast.half_extent = Vec3::Constant(0.4);
  forecast.margin = 0.05;
  for (int k = 0; k < 21; ++k) {
    const double t = 0.1 * k;
    forecast.means.push_back(Vec3(5.0 - 2.0 * t, 1.0 + 0.5 * t, 1.5));
    forecast.covariances.push_back((0.01 + 2.0 * t * t * t / 3.0) * Mat3::Identity());
  }
  const IntervalGrid grid{0.05, 0.3, 4};
  for (auto _ : state) {
    IntervalHulls hulls = obstacle_hulls(forecast, grid, 0.05);
    benchmark::DoNotOptimize(hulls.data());
  }
}
BENCHMARK(BM_ObstacleHullsCvForecast);

}  // namespace
}  // namespace foresight::mader

BENCHMARK_MAIN();
