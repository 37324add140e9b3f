#include "kf_cv_predictor.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "foresight/errors.hpp"
#include "foresight/testing/predictor_conformance.hpp"
#include "kf_cv_test_options.hpp"

namespace foresight::kf_cv {
namespace {

TEST(KfCvPredictor, Conforms) {
  KfCvPredictor predictor;
  testing::PredictorConformanceOptions options;
  options.another_instance = [] { return std::make_unique<KfCvPredictor>(); };
  testing::expect_predictor_conforms(predictor, options);
}

TEST(KfCvPredictor, ConformsWithSinglePointInitialisationAndConfiguredNoise) {
  KfCvPredictor predictor;
  testing::PredictorConformanceOptions options;
  options.params = {{"initialisation", std::string("single_point")},
                    {"measurement_noise", std::string("configured")},
                    {"measurement_variance", std::vector<double>{0.01, 0.01, 0.01}}};
  testing::expect_predictor_conforms(predictor, options);
}

TEST(KfCvPredictor, RefusesCombinationsTheSchemaCannotCatch) {
  auto configure = [](const std::map<std::string, ParamValue>& given) {
    KfCvPredictor predictor;
    std::vector<ParamIssue> issues;
    predictor.configure(*resolve(predictor.parameters(), given, &issues), PluginContext{});
  };
  EXPECT_THROW(configure({{"measurement_noise", std::string("configured")},
                          {"measurement_variance", std::vector<double>{}}}),
               ConfigurationError);
  EXPECT_THROW(configure({{"l_min", std::int64_t{50}}, {"l_max", std::int64_t{20}}}),
               ConfigurationError);
  EXPECT_NO_THROW(configure({{"l_min", std::int64_t{20}}, {"l_max", std::int64_t{20}}}));
}

// Issue 15: the samples of one forecast are bounded by the run's limits.max_forecast_samples.
TEST(KfCvPredictor, RefusesForecastsLongerThanTheRunAllows) {
  auto configure = [](std::int64_t l_max, std::int64_t limit) {
    KfCvPredictor predictor;
    std::vector<ParamIssue> issues;
    PluginContext context;
    context.run.limits.max_forecast_samples = limit;
    predictor.configure(*resolve(predictor.parameters(), {{"l_max", l_max}}, &issues), context);
  };
  EXPECT_NO_THROW(configure(200, 201));
  try {
    configure(200, 200);
    FAIL() << "no ConfigurationError";
  } catch (const ConfigurationError& error) {
    EXPECT_STREQ(error.what(),
                 "kf_cv: l_max 200 makes forecasts of up to 201 points, more than "
                 "limits.max_forecast_samples (200)");
  }
}

TEST(KfCvPredictor, SchemaRejectsOutOfRangeValuesWithTheirNames) {
  KfCvPredictor predictor;
  std::vector<ParamIssue> issues;
  EXPECT_FALSE(resolve(predictor.parameters(),
                       {{"accel_noise_density", -1.0},
                        {"gate_probability", 1.5},
                        {"measurement_variance", std::vector<double>{0.1, 0.1}},
                        {"initialisation", std::string("three_point")}},
                       &issues));
  EXPECT_EQ(issues.size(), 4u);
}

TEST(KfCvPredictor, RefusesToMakeFiltersBeforeConfigure) {
  KfCvPredictor predictor;
  EXPECT_THROW(predictor.create_filter(test::position_fix(0, Vec3::Zero(), Mat3::Identity())),
               std::logic_error);
}

}  // namespace
}  // namespace foresight::kf_cv

namespace foresight::kf_cv {
namespace {

TEST(KfCvPredictor, MakesNoFilterFromAMeasurementWithoutAnyNoiseCovariance) {
  KfCvPredictor predictor;
  std::vector<ParamIssue> issues;
  predictor.configure(
      *resolve(predictor.parameters(), {{"measurement_variance", std::vector<double>{}}}, &issues),
      PluginContext{});
  EXPECT_EQ(predictor.create_filter(test::position_fix(0, Vec3::Zero(), Mat3::Zero())), nullptr);
  EXPECT_NE(predictor.create_filter(test::position_fix(0, Vec3::Zero(), 0.01 * Mat3::Identity())),
            nullptr);
}

}  // namespace
}  // namespace foresight::kf_cv
