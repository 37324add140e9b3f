#include "process_noise_adapter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "kf_cv_filter.hpp"
#include "kf_cv_test_options.hpp"

namespace foresight::kf_cv {
namespace {

constexpr double kQ = 2.0;
constexpr double kDt = 0.01;
const Vec3 kPriorVariance = Vec3::Constant(0.003);
const Vec3 kNoiseVariance = Vec3::Constant(0.001);

ProcessNoiseAdaptation adaptive() {
  ProcessNoiseAdaptation adaptation;
  adaptation.enabled = true;
  return adaptation;
}

/// A residual whose normalised square on each axis is `nis` (S_ii = 0.004 here).
Vec3 residual_with_nis(const Vec3& nis) { return (nis * 0.004).cwiseSqrt(); }

TEST(ProcessNoiseAdapter, FixedKeepsTheConfiguredDensityWhateverTheInnovations) {
  ProcessNoiseAdapter adapter(kQ, ProcessNoiseAdaptation{});
  for (int i = 0; i < 100; ++i)
    adapter.observe(residual_with_nis(Vec3::Constant(50.0)), kPriorVariance, kNoiseVariance, kDt);
  EXPECT_EQ(adapter.density(), Vec3::Constant(kQ));
}

TEST(ProcessNoiseAdapter, ConsistentInnovationsLeaveItAlone) {
  ProcessNoiseAdapter adapter(kQ, adaptive());
  for (int i = 0; i < 100; ++i)
    adapter.observe(residual_with_nis(Vec3::Ones()), kPriorVariance, kNoiseVariance, kDt);
  EXPECT_TRUE(adapter.density().isApprox(Vec3::Constant(kQ), 1e-12))
      << adapter.density().transpose();
}

TEST(ProcessNoiseAdapter, RaisesOnlyTheAxisWhoseInnovationsAreTooLargeUpToItsCap) {
  ProcessNoiseAdaptation adaptation = adaptive();
  adaptation.max_scale = 50.0;
  ProcessNoiseAdapter adapter(kQ, adaptation);
  adapter.observe(residual_with_nis(Vec3(1.0, 1.0, 9.0)), kPriorVariance, kNoiseVariance, kDt);
  // After one update the mean NIS of z is 1 + w (9 - 1), w = 1 - exp(-dt / tau); log q moves by
  // gain dt / tau (mean - 1) (under the per-update bound of 1).
  const double w = 1.0 - std::exp(-kDt / adaptation.time_constant);
  const double step = std::min(1.0, adaptation.gain * kDt / adaptation.time_constant * w * 8.0);
  EXPECT_NEAR(adapter.density().z(), kQ * std::exp(step), 1e-12);
  EXPECT_DOUBLE_EQ(adapter.density().x(), kQ);
  for (int i = 0; i < 200; ++i)
    adapter.observe(residual_with_nis(Vec3(1.0, 1.0, 9.0)), kPriorVariance, kNoiseVariance, kDt);
  EXPECT_DOUBLE_EQ(adapter.density().z(), kQ * 50.0);
  EXPECT_DOUBLE_EQ(adapter.density().y(), kQ);
}

TEST(ProcessNoiseAdapter, FallsBackToTheConfiguredDensityAndResets) {
  ProcessNoiseAdapter adapter(kQ, adaptive());
  for (int i = 0; i < 50; ++i)
    adapter.observe(residual_with_nis(Vec3(1.0, 9.0, 1.0)), kPriorVariance, kNoiseVariance, kDt);
  ASSERT_GT(adapter.density().y(), 10.0 * kQ);
  for (int i = 0; i < 2000; ++i) adapter.observe(Vec3::Zero(), kPriorVariance, kNoiseVariance, kDt);
  EXPECT_DOUBLE_EQ(adapter.density().y(), kQ);  // never below the configured q
  for (int i = 0; i < 50; ++i)
    adapter.observe(residual_with_nis(Vec3(9.0, 1.0, 1.0)), kPriorVariance, kNoiseVariance, kDt);
  adapter.reset();
  EXPECT_EQ(adapter.density(), Vec3::Constant(kQ));
}

TEST(ProcessNoiseAdapter, AnAdaptiveFilterForecastsAVerticalManoeuvreAsUncertainVerticallyOnly) {
  // An obstacle flying along x at 3 m/s while oscillating in z as the paper's vertical wave does at
  // 5 m/s (1.5 m, 5.2 rad/s: up to 41 m/s^2), measured with the configured R: around each turn of
  // the wave the adaptive filter's forecast widens in z, never in x, while the fixed one's stays
  // round.
  const auto widest_ratio = [](const std::string& mode, double* widest_x) {
    const KfCvOptions options = test::options_with({{"initialisation", std::string("single_point")},
                                                    {"accel_noise_density", 1.0},
                                                    {"process_noise", mode}});
    const Mat3 r = Vec3(0.0197, 0.0215, 0.0034).asDiagonal();
    const auto truth = [](double t) { return Vec3(3.0 * t, 0.0, 1.5 * std::sin(5.2 * t)); };
    KfCvFilter filter(options, test::position_fix(0.0, truth(0.0), r));
    double ratio = 0.0;
    *widest_x = 0.0;
    for (int k = 1; k <= 200; ++k) {
      const double t = 0.01 * k;
      filter.update(test::position_fix(t, truth(t), r));
      Forecast forecast;
      filter.forecast(t, forecast);
      const Mat3 p = forecast.covariance_at(t + 0.5);
      ratio = std::max(ratio, p(2, 2) / p(0, 0));
      if (k > 50) *widest_x = std::max(*widest_x, p(0, 0));  // after the start-up transient
    }
    return ratio;
  };
  double fixed_x = 0.0;
  double adapted_x = 0.0;
  const double fixed = widest_ratio("fixed", &fixed_x);
  const double adapted = widest_ratio("adaptive", &adapted_x);
  EXPECT_LT(fixed, 1.0);  // R_z is the smallest, so z is the best known axis
  EXPECT_GT(adapted, 50.0);
  EXPECT_DOUBLE_EQ(adapted_x, fixed_x);
}

/// The forecast 0.5 s ahead of a filter that has followed an obstacle at rest until t = 1 s, then
/// accelerating along x at 12 m/s^2 (the start of a stop-and-go obstacle's dash), measured at
/// 100 Hz with the configured R, up to t = 1.3 s: its normalised error (z-score) on x at 1.8 s.
double forecast_z_score_after_a_dash(double window) {
  const KfCvOptions options = test::options_with({{"initialisation", std::string("single_point")},
                                                  {"process_noise", std::string("adaptive")},
                                                  {"adaptation_window", window}});
  const Mat3 r = Vec3(0.0197, 0.0215, 0.0034).asDiagonal();
  const auto truth = [](double t) {
    const double run = std::max(t - 1.0, 0.0);
    return Vec3(6.0 * run * run, 0.0, 1.0);
  };
  KfCvFilter filter(options, test::position_fix(0.0, truth(0.0), r));
  for (int k = 1; k <= 130; ++k) {
    const double t = 0.01 * k;
    EXPECT_EQ(filter.update(test::position_fix(t, truth(t), r)).result, UpdateResult::accepted);
  }
  Forecast forecast;
  filter.forecast(1.3, forecast);
  const double error = forecast.mean_at(1.8).x() - truth(1.8).x();
  return error / std::sqrt(forecast.covariance_at(1.8)(0, 0));
}

TEST(ProcessNoiseAdapter, TheOpenLoopResidualShowsADashThatTheInnovationsHide) {
  // Over 0.01 s the dash moves an obstacle 0.6 mm off its constant-velocity prediction, against
  // R's 14 cm: the innovations barely tell it from noise, so q hardly moves and the forecast is
  // confidently wrong. Over a 0.2 s window the same dash puts the obstacle 0.24 m off, against
  // about 0.2 m of predicted spread, and q rises until the forecast holds the truth within
  // 2 sigma (the innovations leave it 3.7 sigma off).
  EXPECT_LT(forecast_z_score_after_a_dash(0.0), -3.0);
  EXPECT_LT(std::abs(forecast_z_score_after_a_dash(0.2)), 2.0);
}

/// The largest ratio, over 20 s of a constant-velocity obstacle measured at 100 Hz with noise
/// drawn from R, of the adaptive filter's forecast variance 1 s ahead to the fixed filter's.
double widest_noise_driven_ratio(const std::string& initialisation, double window,
                                 double time_constant) {
  const auto filter_of = [&](const std::string& mode) {
    return KfCvFilter(test::options_with({{"initialisation", initialisation},
                                          {"process_noise", mode},
                                          {"adaptation_time", time_constant},
                                          {"adaptation_window", mode == "fixed" ? 0.0 : window}}),
                      test::position_fix(0.0, Vec3(0.0, 0.0, 1.0), 0.02 * Mat3::Identity()));
  };
  KfCvFilter adapted = filter_of("adaptive");
  KfCvFilter fixed = filter_of("fixed");
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, std::sqrt(0.02));
  double widest = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    const double t = 0.01 * k;
    const Vec3 z = Vec3(3.0 * t, -1.0 * t, 1.0) + Vec3(noise(rng), noise(rng), noise(rng));
    const Measurement m = test::position_fix(t, z, 0.02 * Mat3::Identity());
    adapted.update(m);
    fixed.update(m);
    if (t < 1.0) continue;  // past the start-up transient
    Forecast a;
    Forecast f;
    adapted.forecast(t, a);
    fixed.forecast(t, f);
    widest = std::max(widest, a.covariance_at(t + 1.0).trace() / f.covariance_at(t + 1.0).trace());
  }
  return widest;
}

TEST(ProcessNoiseAdapter, NoiseAloneRaisesQLittleWhenTheMeanSpansTheWindow) {
  // A constant-velocity obstacle measured with the noise the filter expects. Each residual is
  // consistent, but log q follows their running mean with a floor under it, so the mean's
  // fluctuations ratchet q up. Over a window the residuals of successive updates overlap: a mean
  // over 0.05 s holds about one independent one, a mean over the window several. With the time
  // constant as long as the window the forecast stays within a small factor of the fixed
  // filter's, with either initialisation (two_point restarts the window from its two-point
  // belief); on a 0.05 s mean it reaches 8.6 times (measured on this seed), and on each update's
  // innovation, the window 0, 760 times.
  EXPECT_LT(widest_noise_driven_ratio("single_point", 0.2, 0.2), 2.0);
  EXPECT_LT(widest_noise_driven_ratio("two_point", 0.2, 0.2), 2.0);
  EXPECT_GT(widest_noise_driven_ratio("single_point", 0.0, 0.05), 100.0);
}

}  // namespace
}  // namespace foresight::kf_cv
