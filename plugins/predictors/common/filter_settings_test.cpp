#include "filter_settings.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "foresight/errors.hpp"
#include "foresight/testing/plugin_inputs.hpp"

namespace foresight::predictors {
namespace {

/// A plugin's options holding the settings as a member, as the IMM's do.
struct WithSettings {
  FilterSettings shared;
};

ParamBinding<WithSettings> settings_binding() {
  ParamBinding<WithSettings> p;
  add_filter_settings(p, &WithSettings::shared);
  return p;
}

FilterSettings settings_with(const std::map<std::string, ParamValue>& given) {
  const ParamBinding<WithSettings> p = settings_binding();
  FilterSettings settings = p.read(testing::resolved_params(p.schema(), given)).shared;
  complete_filter_settings(settings, "some_filter");
  return settings;
}

std::string refusal(const std::map<std::string, ParamValue>& given) {
  try {
    settings_with(given);
  } catch (const ConfigurationError& e) {
    return e.what();
  }
  return "";
}

TEST(FilterSettings, GateThresholdIsTheChiSquareQuantileWith3Dof) {
  EXPECT_NEAR(nis_gate_threshold(0.95), 7.814728, 1e-6);
  EXPECT_NEAR(nis_gate_threshold(0.99), 11.344867, 1e-6);
  EXPECT_NEAR(settings_with({}).gate_threshold, 21.107513, 1e-6);  // the default 0.9999
  EXPECT_EQ(nis_gate_threshold(1.0), std::numeric_limits<double>::infinity());
}

TEST(FilterSettings, AdaptiveHorizonFollowsEquation19) {
  // L = clamp(max(L_min, ceil(|v| T_plan / d_step)), L_min, L_max), T_plan = 2 s, d_step = 0.5 m.
  const FilterSettings settings = settings_with({});
  EXPECT_EQ(adaptive_horizon_steps(0.0, settings), 10u);    // L_min
  EXPECT_EQ(adaptive_horizon_steps(1.0, settings), 10u);    // ceil(4) < L_min
  EXPECT_EQ(adaptive_horizon_steps(2.6, settings), 11u);    // ceil(10.4)
  EXPECT_EQ(adaptive_horizon_steps(3.3, settings), 14u);    // ceil(13.2)
  EXPECT_EQ(adaptive_horizon_steps(10.0, settings), 40u);   // ceil(40)
  EXPECT_EQ(adaptive_horizon_steps(99.9, settings), 200u);  // ceil(399.6) capped at L_max
  EXPECT_EQ(adaptive_horizon_steps(1e300, settings), 200u);
  const FilterSettings other =
      settings_with({{"t_plan", 1.5}, {"d_step", 0.25}, {"l_min", std::int64_t{3}}});
  EXPECT_EQ(adaptive_horizon_steps(0.7, other), 5u);  // ceil(4.2)
}

TEST(FilterSettings, MeasurementNoiseIsTheMeasurementsOwnUnlessConfiguredOrAbsent) {
  Measurement m;
  m.covariance = Mat3::Zero();
  const FilterSettings sensing = settings_with({});
  ASSERT_TRUE(measurement_noise(sensing, m));
  EXPECT_EQ(*measurement_noise(sensing, m), Mat3(Vec3(0.0197, 0.0215, 0.0034).asDiagonal()));

  m.covariance << 0.04, 0.01, 0.0, 0.03, 0.05, 0.0, 0.0, 0.0, 0.06;  // symmetrised: 0.02 off
  Mat3 symmetric;
  symmetric << 0.04, 0.02, 0.0, 0.02, 0.05, 0.0, 0.0, 0.0, 0.06;
  EXPECT_TRUE(measurement_noise(sensing, m)->isApprox(symmetric, 1e-15));
  const FilterSettings configured =
      settings_with({{"measurement_noise", std::string("configured")}});
  EXPECT_EQ(*measurement_noise(configured, m), Mat3(configured.measurement_variance->asDiagonal()));

  const FilterSettings sensing_only =
      settings_with({{"measurement_variance", std::vector<double>{}}});
  EXPECT_TRUE(measurement_noise(sensing_only, m));
  m.covariance.setZero();
  EXPECT_FALSE(measurement_noise(sensing_only, m)) << "no R anywhere";
  m.covariance = -Mat3::Identity();
  EXPECT_FALSE(measurement_noise(sensing_only, m)) << "an R that is not positive definite";
}

TEST(FilterSettings, EveryKeyIsDeclaredWithItsMembersDefault) {
  const ParamSchema schema = settings_binding().schema();
  EXPECT_EQ(schema.names(),
            (std::vector<std::string>{"measurement_variance", "measurement_noise",
                                      "initial_velocity_sigma", "gate_probability",
                                      "max_consecutive_outliers", "forecast_step", "l_min", "l_max",
                                      "t_plan", "d_step", "margin"}));
  EXPECT_EQ(*schema.find("gate_probability")->default_value, ParamValue(0.9999));
  EXPECT_EQ(*schema.find("measurement_variance")->default_value,
            ParamValue(std::vector<double>{0.0197, 0.0215, 0.0034}));
}

TEST(FilterSettings, RefusesCombinationsTheSchemaCannotCatchInThePluginsName) {
  EXPECT_THAT(refusal({{"l_min", std::int64_t{50}}, {"l_max", std::int64_t{20}}}),
              ::testing::StartsWith("some_filter: l_max (20) is smaller than l_min (50)"));
  EXPECT_THAT(refusal({{"measurement_noise", std::string("configured")},
                       {"measurement_variance", std::vector<double>{}}}),
              ::testing::StartsWith("some_filter: measurement_noise is 'configured' but "
                                    "measurement_variance is empty"));
  EXPECT_EQ(refusal({{"l_min", std::int64_t{20}}, {"l_max", std::int64_t{20}}}), "");
}

}  // namespace
}  // namespace foresight::predictors
