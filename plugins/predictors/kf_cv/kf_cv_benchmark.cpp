// The POF's cost per obstacle and replan: one measurement update plus a 20-step forecast with
// covariances (l_min = l_max = 20, so 21 grid points), the work the host does for every tracked
// obstacle before each replan. Target: <= 1 microsecond in an optimised build.
#include <benchmark/benchmark.h>

#include <map>
#include <random>
#include <string>
#include <vector>

#include "foresight/params.hpp"
#include "kf_cv_filter.hpp"

namespace foresight::kf_cv {
namespace {

/// The process noise the update benchmark runs with: the paper's fixed q, q adapted on the
/// innovations, or on the residual over a 0.2 s adaptation window.
enum class Noise : std::int64_t { fixed, adaptive, adaptive_window };

KfCvOptions benchmark_options(Noise noise = Noise::fixed) {
  std::map<std::string, ParamValue> given = {{"l_min", std::int64_t{20}},
                                             {"l_max", std::int64_t{20}}};
  if (noise != Noise::fixed) given["process_noise"] = std::string("adaptive");
  if (noise == Noise::adaptive_window) given["adaptation_window"] = 0.2;
  std::vector<ParamIssue> issues;
  const auto params = resolve(kf_cv_parameters().schema(), given, &issues);
  return kf_cv_options(*params);
}

Measurement noisy_fix(double t, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 0.1);
  Measurement m;
  m.obstacle = 1;
  m.time = t;
  m.position = Vec3(3.0 * t, 1.0 - 0.5 * t, 1.5) + Vec3(normal(rng), normal(rng), normal(rng));
  m.covariance = 0.01 * Mat3::Identity();
  m.half_extent = Vec3::Constant(0.15);
  return m;
}

void BM_UpdateAndForecast20Steps(benchmark::State& state) {
  constexpr double kPeriod = 0.01;
  std::mt19937_64 rng(7);
  std::vector<Measurement> fixes;
  for (int k = 0; k < 4096; ++k) fixes.push_back(noisy_fix(kPeriod * k, rng));
  KfCvFilter filter(benchmark_options(), fixes.front());
  Forecast forecast;
  std::size_t k = 1;
  double time_offset = 0.0;
  for (auto _ : state) {
    Measurement m = fixes[k];
    m.time += time_offset;
    benchmark::DoNotOptimize(filter.update(m));
    filter.forecast(m.time, forecast);
    benchmark::DoNotOptimize(forecast.covariances.data());
    benchmark::ClobberMemory();
    if (++k == fixes.size()) {  // wrap around in time without going backwards
      k = 1;
      time_offset += kPeriod * static_cast<double>(fixes.size());
    }
  }
  state.counters["grid_points"] = static_cast<double>(forecast.size());
}
BENCHMARK(BM_UpdateAndForecast20Steps);

void BM_UpdateOnly(benchmark::State& state) {
  const auto noise = static_cast<Noise>(state.range(0));
  state.SetLabel(noise == Noise::fixed      ? "fixed q"
                 : noise == Noise::adaptive ? "adaptive, innovations"
                                            : "adaptive, 0.2 s window");
  std::mt19937_64 rng(7);
  std::vector<Measurement> fixes;
  for (int k = 0; k < 4096; ++k) fixes.push_back(noisy_fix(0.01 * k, rng));
  KfCvFilter filter(benchmark_options(noise), fixes.front());
  std::size_t k = 1;
  double time_offset = 0.0;
  for (auto _ : state) {
    Measurement m = fixes[k];
    m.time += time_offset;
    benchmark::DoNotOptimize(filter.update(m));
    if (++k == fixes.size()) {
      k = 1;
      time_offset += 0.01 * static_cast<double>(fixes.size());
    }
  }
}
BENCHMARK(BM_UpdateOnly)->Arg(0)->Arg(1)->Arg(2);

void BM_Forecast20Steps(benchmark::State& state) {
  std::mt19937_64 rng(7);
  KfCvFilter filter(benchmark_options(), noisy_fix(0.0, rng));
  for (int k = 1; k < 100; ++k) filter.update(noisy_fix(0.01 * k, rng));
  Forecast forecast;
  for (auto _ : state) {
    filter.forecast(1.0, forecast);
    benchmark::DoNotOptimize(forecast.covariances.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Forecast20Steps);

}  // namespace
}  // namespace foresight::kf_cv

BENCHMARK_MAIN();
