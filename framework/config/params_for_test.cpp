// params_for(): raw plugin parameters converted by the plugin's schema, each problem located.
#include <gtest/gtest.h>

#include "config/config_test_support.hpp"
#include "config/pipeline_spec.hpp"

namespace foresight {
namespace {

using config_testing::expect_diagnostic;
using config_testing::kMinimalPipeline;

ParamSchema kf_schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("accel_noise_density", 1.0, "q").greater_than(0.0).in("m/s^2.5"));
  schema.add(ParamSpec::integer("min_steps", 10, "L_min").at_least(1).at_most(1000));
  schema.add(ParamSpec::boolean("adaptive", true, "adaptive horizon"));
  schema.add(ParamSpec::text("mode", "fast", "how").one_of({"fast", "exact"}));
  schema.add(ParamSpec::real_list("variance", {0.1, 0.1, 0.1}, "R diagonal").sizes({3}));
  schema.add(ParamSpec::real("gate", 0.0, "chi^2 gate").required());
  return schema;
}

/// The `pof` predictor instance of a pipeline whose `pof` line, `pof_line`, is line 3.
PluginInstanceSpec pof_instance(const std::string& pof_line) {
  const PipelineSpec spec = config_testing::parse(
      "sensing: {plugin: sim_mocap}\n"
      "predictors:\n" +
      pof_line +
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - {name: uav0, start: [0, 0, 1], goal: [90, 0, 1], predictor: pof, planner: straight}\n");
  return spec.predictors.at(0);
}

std::vector<Diagnostic> params_diagnostics(const PluginInstanceSpec& instance) {
  try {
    params_for(instance, kf_schema());
  } catch (const ConfigError& error) {
    return error.diagnostics();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return {};
}

TEST(ParamsFor, ConvertsEachTypeAndFillsDefaults) {
  const Params params = params_for(
      pof_instance(
          "  pof: {plugin: kf_cv, accel_noise_density: 2, min_steps: 20, adaptive: false,\n"
          "        mode: exact, variance: [0.2, 0.3, 0.4], gate: 9.21}\n"),
      kf_schema());
  EXPECT_DOUBLE_EQ(params.real("accel_noise_density"), 2.0);
  EXPECT_EQ(params.integer("min_steps"), 20);
  EXPECT_FALSE(params.boolean("adaptive"));
  EXPECT_EQ(params.text("mode"), "exact");
  EXPECT_EQ(params.real_list("variance"), (std::vector<double>{0.2, 0.3, 0.4}));
  EXPECT_DOUBLE_EQ(params.real("gate"), 9.21);

  const Params defaults =
      params_for(pof_instance("  pof: {plugin: kf_cv, gate: 3}\n"), kf_schema());
  EXPECT_DOUBLE_EQ(defaults.real("accel_noise_density"), 1.0);
  EXPECT_EQ(defaults.integer("min_steps"), 10);
  EXPECT_TRUE(defaults.boolean("adaptive"));
  EXPECT_EQ(defaults.real_list("variance"), (std::vector<double>{0.1, 0.1, 0.1}));
}

TEST(ParamsFor, UnknownParameterAtItsLineWithSuggestion) {
  const auto diagnostics = params_diagnostics(
      pof_instance("  pof:\n    plugin: kf_cv\n    gate: 1\n    acel_noise_density: 2\n"));
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(format_diagnostic(diagnostics[0]),
            "test.yaml:6:25: predictors.pof.acel_noise_density: unknown parameter "
            "'acel_noise_density' (did you mean 'accel_noise_density'?); known parameters: "
            "accel_noise_density, min_steps, adaptive, mode, variance, gate");
}

TEST(ParamsFor, MissingRequiredAtTheInstanceMapping) {
  const auto diagnostics = params_diagnostics(pof_instance("  pof:\n    plugin: kf_cv\n"));
  ASSERT_EQ(diagnostics.size(), 1u);
  expect_diagnostic(diagnostics, "predictors.pof.gate", 3,
                    {"missing required parameter 'gate'", "chi^2 gate"});
}

TEST(ParamsFor, TypeErrors) {
  const auto diagnostics =
      params_diagnostics(pof_instance("  pof:\n"                        // 3
                                      "    plugin: kf_cv\n"             // 4
                                      "    gate: 1\n"                   // 5
                                      "    min_steps: 2.5\n"            // 6
                                      "    adaptive: maybe\n"           // 7
                                      "    accel_noise_density: inf\n"  // 8
                                      "    variance: 0.2\n"             // 9
                                      "    mode: [fast]\n"));           // 10
  ASSERT_EQ(diagnostics.size(), 5u);
  expect_diagnostic(diagnostics, "predictors.pof.min_steps", 6,
                    {"parameter 'min_steps': expected integer in [1, 1000], got 2.5"});
  expect_diagnostic(diagnostics, "predictors.pof.adaptive", 7, {"expected bool, got \"maybe\""});
  expect_diagnostic(diagnostics, "predictors.pof.accel_noise_density", 8, {"must be finite"});
  expect_diagnostic(diagnostics, "predictors.pof.variance", 9,
                    {"expected list of reals, of length 3, got the single value 0.2 (write a "
                     "list of 3, e.g. [0.2, 0.2, 0.2])"});
  expect_diagnostic(diagnostics, "predictors.pof.mode", 10, {"got the list [fast]"});
}

TEST(ParamsFor, RangeChoiceAndLengthFromTheSchema) {
  const auto diagnostics =
      params_diagnostics(pof_instance("  pof:\n"
                                      "    plugin: kf_cv\n"
                                      "    gate: 1\n"
                                      "    accel_noise_density: 0\n"  // 6
                                      "    mode: slow\n"              // 7
                                      "    variance: [1, 2]\n"));     // 8
  ASSERT_EQ(diagnostics.size(), 3u);
  expect_diagnostic(diagnostics, "predictors.pof.accel_noise_density", 6,
                    {"out of range: expected real in (0, inf) (m/s^2.5), got 0"});
  expect_diagnostic(diagnostics, "predictors.pof.mode", 7, {"one of: fast, exact"});
  expect_diagnostic(diagnostics, "predictors.pof.variance", 8, {"of length 3, got 2 elements"});
}

TEST(ParamsFor, AnUnconvertibleRequiredValueIsNotAlsoReportedMissing) {
  const auto diagnostics = params_diagnostics(pof_instance("  pof: {plugin: kf_cv, gate: high}\n"));
  ASSERT_EQ(diagnostics.size(), 1u);
  expect_diagnostic(diagnostics, "predictors.pof.gate", 3, {"expected real, got \"high\""});
}

TEST(ParamsFor, NoParametersForAnEmptySchema) {
  const PipelineSpec spec = config_testing::parse(kMinimalPipeline);
  EXPECT_TRUE(params_for(spec.sensing, ParamSchema()).values().empty());
  try {
    params_for(pof_instance("  pof: {plugin: kf_cv, rate: 1}\n"), ParamSchema());
    FAIL() << "no ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("known parameters: none"), std::string::npos);
  }
}

}  // namespace
}  // namespace foresight
