#include "hold_last.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <vector>

#include "foresight/errors.hpp"
#include "foresight/testing/predictor_conformance.hpp"

namespace foresight::hold_last {
namespace {

Measurement fix(double t, const Vec3& position, const Mat3& covariance = 0.04 * Mat3::Identity()) {
  Measurement m;
  m.obstacle = 3;
  m.time = t;
  m.position = position;
  m.covariance = covariance;
  m.half_extent = Vec3(0.1, 0.2, 0.3);
  return m;
}

HoldLastFilter make_filter(bool measurement_covariance) {
  HoldLastOptions options;
  options.measurement_covariance = measurement_covariance;
  options.horizon = 2.0;
  options.forecast_step = 0.1;
  options.margin = 0.25;
  return HoldLastFilter(options, fix(0.0, Vec3(1, 2, 3)));
}

TEST(HoldLast, Conforms) {
  HoldLastPredictor predictor;
  testing::PredictorConformanceOptions threads;
  threads.another_instance = [] { return std::make_unique<HoldLastPredictor>(); };
  testing::expect_predictor_conforms(predictor, threads);
  HoldLastPredictor with_covariance;
  testing::PredictorConformanceOptions options;
  options.params["covariance"] = std::string("measurement");
  testing::expect_predictor_conforms(with_covariance, options);
}

TEST(HoldLast, HoldsTheLastMeasuredPositionOverTheHorizon) {
  HoldLastFilter filter = make_filter(false);
  ASSERT_EQ(filter.update(fix(0.5, Vec3(4, 5, 6))).result, UpdateResult::accepted);
  Forecast f;
  filter.forecast(0.7, f);
  EXPECT_EQ(f.obstacle, 3);
  EXPECT_DOUBLE_EQ(f.start_time, 0.7);
  EXPECT_DOUBLE_EQ(f.step, 0.1);
  ASSERT_EQ(f.size(), 21u);  // k = 0..20 covers the 2 s horizon
  for (std::size_t k = 0; k < f.size(); ++k) {
    EXPECT_EQ(f.means[k], Vec3(4, 5, 6));
    EXPECT_EQ(f.covariances[k], Mat3::Zero());
  }
  EXPECT_EQ(f.half_extent, Vec3(0.1, 0.2, 0.3));
  EXPECT_DOUBLE_EQ(f.margin, 0.25);
  EXPECT_DOUBLE_EQ(f.inflation_radius(0), 0.25);
}

TEST(HoldLast, MeasurementCovarianceOptionForecastsTheLastR) {
  HoldLastFilter filter = make_filter(true);
  const Mat3 r = Vec3(0.01, 0.02, 0.03).asDiagonal();
  ASSERT_EQ(filter.update(fix(0.5, Vec3(4, 5, 6), r)).result, UpdateResult::accepted);
  Forecast f;
  filter.forecast(0.5, f);
  for (const Mat3& c : f.covariances) EXPECT_EQ(c, r);
  EXPECT_DOUBLE_EQ(f.inflation_radius(0), 0.25 + std::sqrt(0.03));
}

TEST(HoldLast, RejectsAndCountsUnusableAndOutOfOrderMeasurements) {
  HoldLastFilter filter = make_filter(false);
  ASSERT_EQ(filter.update(fix(1.0, Vec3(4, 5, 6))).result, UpdateResult::accepted);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(filter.update(fix(1.1, Vec3(nan, 0, 0))).result, UpdateResult::rejected_invalid);
  EXPECT_EQ(filter.update(fix(1.1, Vec3(1e9, 0, 0))).result, UpdateResult::rejected_invalid);
  Measurement other = fix(1.1, Vec3(0, 0, 0));
  other.obstacle = 4;
  EXPECT_EQ(filter.update(other).result, UpdateResult::rejected_invalid);
  EXPECT_EQ(filter.update(fix(0.9, Vec3(0, 0, 0))).result, UpdateResult::rejected_out_of_order);
  EXPECT_EQ(filter.counts().of(UpdateResult::accepted), 1u);
  EXPECT_EQ(filter.counts().of(UpdateResult::rejected_invalid), 3u);
  EXPECT_EQ(filter.counts().of(UpdateResult::rejected_out_of_order), 1u);
  EXPECT_EQ(filter.estimate().state.head<3>(), Vec3(4, 5, 6));
  EXPECT_DOUBLE_EQ(filter.estimate().time, 1.0);
}

// Issue 15: a horizon of 600 s on a microsecond grid would allocate 6e8 points a forecast.
TEST(HoldLast, RefusesForecastsLongerThanTheRunAllows) {
  HoldLastPredictor predictor;
  std::vector<ParamIssue> issues;
  const auto params =
      resolve(predictor.parameters(), {{"horizon", 2.0}, {"forecast_step", 0.1}}, &issues);
  ASSERT_TRUE(params);
  PluginContext context;
  context.run.limits.max_forecast_samples = 21;  // 2 s / 0.1 s + 1
  EXPECT_NO_THROW(predictor.configure(*params, context));
  context.run.limits.max_forecast_samples = 20;
  EXPECT_THROW(predictor.configure(*params, context), ConfigurationError);
}

TEST(HoldLast, RefusesToMakeFiltersBeforeConfigure) {
  HoldLastPredictor predictor;
  EXPECT_THROW(predictor.create_filter(fix(0.0, Vec3::Zero())), std::logic_error);
}

}  // namespace
}  // namespace foresight::hold_last
