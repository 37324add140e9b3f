// Forecast accuracy of the POF against the simulated world's truth on the paper's four obstacle
// motions (straight, sinusoid, vertical_wave, trefoil; section V-A) at the paper's speeds, with
// hold_last (the obstacle stays where it was seen) alongside as the baseline. Prints the table of
// RMSE at 0.5, 1 and 2 s look-ahead that docs/benchmarks.md quotes.
//
// Setup: measurements at 100 Hz for 20 s with the paper's Crazyflie noise (section IV-D,
// R = diag(0.0197, 0.0215, 0.0034) m^2, zero mean), carried in each measurement; a forecast every
// 0.1 s after a 1 s warm-up; L_min raised to 20 so that every forecast reaches 2 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>

#include "hold_last.hpp"
#include "kf_cv_filter.hpp"
#include "kf_cv_test_options.hpp"
#include "world/motion.hpp"

namespace foresight::kf_cv {
namespace {

constexpr std::uint64_t kSeed = 31337;
constexpr double kRate = 100.0;
constexpr double kDuration = 20.0;
constexpr double kWarmUp = 1.0;
constexpr double kForecastEvery = 0.1;
constexpr double kLookAheads[] = {0.5, 1.0, 2.0};
constexpr int kLookAheadCount = 3;
const Vec3 kNoiseVariance(0.0197, 0.0215, 0.0034);

using FilterFactory = std::function<std::unique_ptr<TrackFilter>(const Measurement&)>;

struct Accuracy {
  double rmse[kLookAheadCount] = {};       ///< sqrt(mean |forecast mean - truth|^2)
  double predicted[kLookAheadCount] = {};  ///< sqrt(mean trace P_pos): the forecast's own claim
  double ideal_cv[kLookAheadCount] = {};   ///< RMS error of a CV extrapolation of the true state
  double max_acceleration = 0.0;           ///< of the truth, by central differences
  int outliers = 0;
  int restarts = 0;  ///< reinitialisations after consecutive outliers
};

std::unique_ptr<Motion> motion_of(MotionKind kind, double speed) {
  ObstacleSpec spec;
  spec.id = 1;
  spec.kind = kind;
  spec.speed = speed;
  spec.heading = Vec3(-1.0, 0.3, 0.0);
  spec.anchor = Vec3(2.0, -1.0, 1.5);
  return make_motion(spec, "");
}

Accuracy accuracy(const Motion& motion, const FilterFactory& make_filter) {
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> normal;
  const Vec3 sigma = kNoiseVariance.cwiseSqrt();
  const Mat3 r = kNoiseVariance.asDiagonal();
  auto measure = [&](double t) {
    const Vec3 noise(sigma.x() * normal(rng), sigma.y() * normal(rng), sigma.z() * normal(rng));
    return test::position_fix(t, motion.position(t) + noise, r, 1);
  };
  std::unique_ptr<TrackFilter> filter = make_filter(measure(0.0));
  Accuracy result;
  double squared[kLookAheadCount] = {};
  double trace[kLookAheadCount] = {};
  double ideal[kLookAheadCount] = {};
  int forecasts = 0;
  Forecast forecast;
  const int measurements = static_cast<int>(kDuration * kRate);
  const int forecast_stride = static_cast<int>(kForecastEvery * kRate);
  for (int k = 1; k <= measurements; ++k) {
    const double t = k / kRate;
    const UpdateResult outcome = filter->update(measure(t)).result;
    result.outliers += outcome == UpdateResult::rejected_outlier ? 1 : 0;
    result.restarts += outcome == UpdateResult::reinitialised ? 1 : 0;
    const Vec3 acceleration = (motion.velocity(t + 1e-4) - motion.velocity(t - 1e-4)) / 2e-4;
    result.max_acceleration = std::max(result.max_acceleration, acceleration.norm());
    if (t < kWarmUp || k % forecast_stride != 0) continue;
    filter->forecast(t, forecast);
    for (int i = 0; i < kLookAheadCount; ++i) {
      const double at = t + kLookAheads[i];
      squared[i] += (forecast.mean_at(at) - motion.position(at)).squaredNorm();
      trace[i] += forecast.covariance_at(at).trace();
      const Vec3 extrapolated = motion.position(t) + kLookAheads[i] * motion.velocity(t);
      ideal[i] += (extrapolated - motion.position(at)).squaredNorm();
    }
    ++forecasts;
  }
  for (int i = 0; i < kLookAheadCount; ++i) {
    result.rmse[i] = std::sqrt(squared[i] / forecasts);
    result.predicted[i] = std::sqrt(trace[i] / forecasts);
    result.ideal_cv[i] = std::sqrt(ideal[i] / forecasts);
  }
  return result;
}

FilterFactory kf_cv_factory(const std::map<std::string, ParamValue>& given) {
  std::map<std::string, ParamValue> all = given;
  all.emplace("l_min", std::int64_t{20});
  const KfCvOptions options = test::options_with(all);
  return
      [options](const Measurement& first) { return std::make_unique<KfCvFilter>(options, first); };
}

FilterFactory hold_last_factory() {
  hold_last::HoldLastOptions options;
  options.horizon = 2.0;
  return [options](const Measurement& first) {
    return std::make_unique<hold_last::HoldLastFilter>(options, first);
  };
}

const char* name_of(MotionKind kind) { return kMotionKindNames[static_cast<int>(kind)]; }

void print_header() {
  std::printf(
      "| motion        | m/s | predictor  | rmse 0.5 s | rmse 1 s | rmse 2 s | sigma 0.5 s | sigma "
      "1 s "
      "| sigma 2 s | ideal-CV 0.5 s | outliers | restarts |\n");
}

void print_row(const char* motion, double speed, const char* predictor, const Accuracy& a) {
  std::printf(
      "| %-13s | %3.0f | %-10s | %10.3f | %8.3f | %8.3f | %11.3f | %9.3f | %9.3f | %14.3f | %8d | "
      "%8d |\n",
      motion, speed, predictor, a.rmse[0], a.rmse[1], a.rmse[2], a.predicted[0], a.predicted[1],
      a.predicted[2], a.ideal_cv[0], a.outliers, a.restarts);
}

TEST(KfCvMotion, ForecastErrorOnThePapersFourMotions) {
  std::printf(
      "Forecast RMSE against truth (m) and the forecast's own sqrt(mean trace P_pos) (m), "
      "seed %llu\n",
      static_cast<unsigned long long>(kSeed));
  print_header();
  Accuracy straight_at_1;
  for (const MotionKind kind : {MotionKind::straight, MotionKind::sinusoid,
                                MotionKind::vertical_wave, MotionKind::trefoil}) {
    for (const double speed : {1.0, 3.0, 5.0, 10.0}) {
      SCOPED_TRACE(std::string(name_of(kind)) + " at " + std::to_string(speed) + " m/s, seed " +
                   std::to_string(kSeed));
      const std::unique_ptr<Motion> motion = motion_of(kind, speed);
      const Accuracy kf = accuracy(*motion, kf_cv_factory({}));
      const Accuracy kf_q1 = accuracy(*motion, kf_cv_factory({{"accel_noise_density", 1.0}}));
      const Accuracy hold = accuracy(*motion, hold_last_factory());
      print_row(name_of(kind), speed, "kf_cv", kf);
      print_row(name_of(kind), speed, "kf_cv q=1", kf_q1);
      print_row(name_of(kind), speed, "hold_last", hold);
      if (kind == MotionKind::straight && speed == 1.0) straight_at_1 = kf;
      for (int i = 0; i < kLookAheadCount; ++i) {
        const double tau = kLookAheads[i];
        SCOPED_TRACE("look-ahead " + std::to_string(tau) + " s");
        ASSERT_TRUE(std::isfinite(kf.rmse[i]));
        // The forecast errs by the CV extrapolation error of the true state (ideal_cv) plus the
        // estimate's error, which is the straight-line error plus the lag of the velocity estimate
        // behind a curving path; the lag term is bounded by another ideal_cv (the path curves as
        // much in the past second as in the next).
        EXPECT_LT(kf.rmse[i], 2.0 * kf.ideal_cv[i] + 1.5 * straight_at_1.rmse[i]);
        if (kind == MotionKind::straight) {
          // The filter is linear and its error does not depend on the true velocity.
          EXPECT_NEAR(kf.rmse[i], straight_at_1.rmse[i], 1e-6 * straight_at_1.rmse[i]);
          // No acceleration in the truth, so the filter's Q over-covers it: conservative.
          EXPECT_LE(kf.rmse[i], kf.predicted[i]);
        }
        // While velocity dominates the motion over the look-ahead (speed / a_max >= tau), the
        // CV forecast beats holding the obstacle still.
        if (speed >= tau * kf.max_acceleration) {
          EXPECT_LT(kf.rmse[i], hold.rmse[i]);
        }
      }
    }
  }
}

TEST(KfCvMotion, OnAStraightLineTheForecastErrorMatchesTheFiltersOwnCovariance) {
  // With q near the truth's (zero), the filter's covariance is its actual error: the RMSE at each
  // look-ahead is sqrt(trace P_pos) up to Monte Carlo scatter (190 correlated forecasts).
  const std::unique_ptr<Motion> motion = motion_of(MotionKind::straight, 3.0);
  const Accuracy kf = accuracy(*motion, kf_cv_factory({{"accel_noise_density", 1e-6}}));
  print_header();
  print_row("straight", 3.0, "q=1e-6", kf);
  for (int i = 0; i < kLookAheadCount; ++i) {
    EXPECT_GT(kf.rmse[i], 0.6 * kf.predicted[i])
        << "look-ahead " << kLookAheads[i] << " s, seed " << kSeed;
    EXPECT_LT(kf.rmse[i], 1.4 * kf.predicted[i])
        << "look-ahead " << kLookAheads[i] << " s, seed " << kSeed;
  }
}

}  // namespace
}  // namespace foresight::kf_cv
