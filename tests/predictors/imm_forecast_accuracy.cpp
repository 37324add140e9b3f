// imm_forecast_accuracy: forecast RMSE against the simulated world's truth, kf_cv against imm, at
// 0.5, 1 and 2 s look-ahead on the paper's four obstacle motions (straight, sinusoid,
// vertical_wave, trefoil; section V-A) at 1, 3, 5 and 10 m/s. Prints the Markdown table that
// docs/benchmarks.md quotes ("IMM").
//
// Setup, as kf_cv_motion_test's: measurements at 100 Hz for 20 s with the paper's Crazyflie noise
// (section IV-D, R = diag(0.0197, 0.0215, 0.0034) m^2, zero mean), carried in each measurement;
// a forecast every 0.1 s after a 1 s warm-up; l_min 20 so that every forecast reaches 2 s. Each
// cell is the RMSE over kSeeds noise seeds. The predictors are configured as in
// configs/scenarios/paper_crossing.yaml: pof (kf_cv, single_point), pof_adaptive and imm (its
// default three models, and cv + ct only).
//
//   build/bench/imm_forecast_accuracy
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "foresight/testing/plugin_inputs.hpp"
#include "imm_filter.hpp"
#include "kf_cv_filter.hpp"
#include "world/motion.hpp"

namespace foresight {
namespace {

constexpr int kSeeds = 5;
constexpr double kRate = 100.0;
constexpr double kDuration = 20.0;
constexpr double kWarmUp = 1.0;
constexpr double kForecastEvery = 0.1;
constexpr double kLookAheads[] = {0.5, 1.0, 2.0};
constexpr int kLookAheadCount = 3;

using FilterFactory = std::function<std::unique_ptr<TrackFilter>(const Measurement&)>;

template <typename Options>
Options options_from(const ParamSchema& schema, Options (*translate)(const Params&),
                     std::map<std::string, ParamValue> given) {
  given.emplace("l_min", std::int64_t{20});
  return translate(testing::resolved_params(schema, given));
}

FilterFactory kf_cv_factory(const std::map<std::string, ParamValue>& given) {
  const kf_cv::KfCvOptions options =
      options_from(kf_cv::kf_cv_parameters().schema(), kf_cv::kf_cv_options, given);
  return [options](const Measurement& first) {
    return std::make_unique<kf_cv::KfCvFilter>(options, first);
  };
}

FilterFactory imm_factory(const std::map<std::string, ParamValue>& given) {
  const imm::ImmOptions options =
      options_from(imm::imm_parameters().schema(), imm::imm_options, given);
  return [options](const Measurement& first) {
    return std::make_unique<imm::ImmFilter>(options, first);
  };
}

std::unique_ptr<Motion> motion_of(MotionKind kind, double speed) {
  ObstacleSpec spec;
  spec.id = 1;
  spec.kind = kind;
  spec.speed = speed;
  spec.heading = Vec3(-1.0, 0.3, 0.0);
  spec.anchor = Vec3(2.0, -1.0, 1.5);
  return make_motion(spec, "");
}

struct Rmse {
  double at[kLookAheadCount] = {};
};

Rmse forecast_rmse(const Motion& motion, const FilterFactory& make_filter) {
  const Vec3 variance(0.0197, 0.0215, 0.0034);
  const Vec3 sigma = variance.cwiseSqrt();
  double squared[kLookAheadCount] = {};
  int forecasts = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    std::normal_distribution<double> normal;
    auto measure = [&](double t) {
      Measurement m;
      m.obstacle = 1;
      m.time = t;
      m.position = motion.position(t) +
                   Vec3(sigma.x() * normal(rng), sigma.y() * normal(rng), sigma.z() * normal(rng));
      m.covariance = variance.asDiagonal();
      m.half_extent = Vec3::Constant(0.15);
      return m;
    };
    const std::unique_ptr<TrackFilter> filter = make_filter(measure(0.0));
    Forecast forecast;
    const int measurements = static_cast<int>(kDuration * kRate);
    const int stride = static_cast<int>(kForecastEvery * kRate);
    for (int k = 1; k <= measurements; ++k) {
      const double t = k / kRate;
      filter->update(measure(t));
      if (t < kWarmUp || k % stride != 0) continue;
      filter->forecast(t, forecast);
      for (int i = 0; i < kLookAheadCount; ++i) {
        const double at = t + kLookAheads[i];
        squared[i] += (forecast.mean_at(at) - motion.position(at)).squaredNorm();
      }
      ++forecasts;
    }
  }
  Rmse result;
  for (int i = 0; i < kLookAheadCount; ++i) result.at[i] = std::sqrt(squared[i] / forecasts);
  return result;
}

int run() {
  struct Named {
    const char* name;
    FilterFactory factory;
  };
  const std::vector<Named> predictors = {
      {"kf_cv (pof)", kf_cv_factory({{"initialisation", std::string("single_point")}})},
      {"kf_cv adaptive", kf_cv_factory({{"initialisation", std::string("single_point")},
                                        {"accel_noise_density", 1.0},
                                        {"process_noise", std::string("adaptive")}})},
      {"imm", imm_factory({})},
      {"imm cv+ct", imm_factory({{"models", std::string("cv, ct")}})},
  };
  std::printf(
      "Forecast RMSE against truth (m), 100 Hz Crazyflie noise, %d seeds x 20 s per cell\n\n",
      kSeeds);
  std::printf("| motion | m/s | predictor | 0.5 s | 1 s | 2 s |\n|---|---:|---|---:|---:|---:|\n");
  for (const MotionKind kind : {MotionKind::straight, MotionKind::sinusoid,
                                MotionKind::vertical_wave, MotionKind::trefoil}) {
    for (const double speed : {1.0, 3.0, 5.0, 10.0}) {
      const std::unique_ptr<Motion> motion = motion_of(kind, speed);
      for (const Named& predictor : predictors) {
        const Rmse r = forecast_rmse(*motion, predictor.factory);
        std::printf("| %s | %.0f | %s | %.3f | %.3f | %.3f |\n", motion_kind_name(kind), speed,
                    predictor.name, r.at[0], r.at[1], r.at[2]);
      }
    }
  }
  return 0;
}

}  // namespace
}  // namespace foresight

int main() { return foresight::run(); }
