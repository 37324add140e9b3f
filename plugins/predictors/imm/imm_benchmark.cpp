// The IMM's cost per obstacle and replan: one measurement update plus a 20-step forecast with
// covariances (l_min = l_max = 20, so 21 grid points), the work the host does for every tracked
// obstacle before each replan, as kf_cv_benchmark measures it for kf_cv. Target: <= 5
// microseconds with the three models in an optimised build.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "foresight/params.hpp"
#include "imm_filter.hpp"

namespace foresight::imm {
namespace {

ImmOptions benchmark_options(const std::string& models) {
  std::vector<ParamIssue> issues;
  const auto params = resolve(
      imm_parameters().schema(),
      {{"models", models}, {"l_min", std::int64_t{20}}, {"l_max", std::int64_t{20}}}, &issues);
  return imm_options(*params);
}

/// A target on a circle of radius 5 m at 5 m/s (so the ct mode has a turn to follow).
Measurement noisy_fix(double t, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 0.1);
  Measurement m;
  m.obstacle = 1;
  m.time = t;
  m.position =
      Vec3(5.0 * std::cos(t), 5.0 * std::sin(t), 1.5) + Vec3(normal(rng), normal(rng), normal(rng));
  m.covariance = 0.01 * Mat3::Identity();
  m.half_extent = Vec3::Constant(0.15);
  return m;
}

std::vector<Measurement> fixes(double period) {
  std::mt19937_64 rng(7);
  std::vector<Measurement> all;
  for (int k = 0; k < 4096; ++k) all.push_back(noisy_fix(period * k, rng));
  return all;
}

void run_update_and_forecast(benchmark::State& state, const std::string& models,
                             bool forecast_too) {
  constexpr double kPeriod = 0.01;
  const std::vector<Measurement> all = fixes(kPeriod);
  ImmFilter filter(benchmark_options(models), all.front());
  Forecast forecast;
  std::size_t k = 1;
  double time_offset = 0.0;
  for (auto _ : state) {
    Measurement m = all[k];
    m.time += time_offset;
    benchmark::DoNotOptimize(filter.update(m));
    if (forecast_too) {
      filter.forecast(m.time, forecast);
      benchmark::DoNotOptimize(forecast.covariances.data());
    }
    benchmark::ClobberMemory();
    if (++k == all.size()) {  // wrap around in time without going backwards
      k = 1;
      time_offset += kPeriod * static_cast<double>(all.size());
    }
  }
  state.counters["grid_points"] = static_cast<double>(forecast.size());
}

void BM_ImmUpdateAndForecast20Steps(benchmark::State& state) {
  run_update_and_forecast(state, "cv, ca, ct", true);
}
BENCHMARK(BM_ImmUpdateAndForecast20Steps);

void BM_ImmUpdateOnly(benchmark::State& state) {
  run_update_and_forecast(state, "cv, ca, ct", false);
}
BENCHMARK(BM_ImmUpdateOnly);

void BM_ImmForecast20Steps(benchmark::State& state) {
  const std::vector<Measurement> all = fixes(0.01);
  ImmFilter filter(benchmark_options("cv, ca, ct"), all.front());
  for (int k = 1; k < 100; ++k) filter.update(all[static_cast<std::size_t>(k)]);
  Forecast forecast;
  for (auto _ : state) {
    filter.forecast(1.0, forecast);
    benchmark::DoNotOptimize(forecast.covariances.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ImmForecast20Steps);

void BM_ImmCvOnlyUpdateAndForecast20Steps(benchmark::State& state) {
  run_update_and_forecast(state, "cv", true);
}
BENCHMARK(BM_ImmCvOnlyUpdateAndForecast20Steps);

}  // namespace
}  // namespace foresight::imm

BENCHMARK_MAIN();
