#include "process_noise_adapter.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace foresight::kf_cv
