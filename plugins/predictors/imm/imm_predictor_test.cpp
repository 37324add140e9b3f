// The imm plugin: the SDK's conformance suite, and the configurations its schema cannot refuse
// (models, the transition matrix's shape and rows, the initial probabilities, kf_cv's shared
// combinations), each refused with a message naming the key.
#include "imm_predictor.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "foresight/errors.hpp"
#include "foresight/testing/predictor_conformance.hpp"
#include "imm_test_support.hpp"

namespace foresight::imm {
namespace {

TEST(ImmPredictor, Conforms) {
  ImmPredictor predictor;
  testing::PredictorConformanceOptions options;
  options.another_instance = [] { return std::make_unique<ImmPredictor>(); };
  testing::expect_predictor_conforms(predictor, options);
}

TEST(ImmPredictor, ConformsWithTwoModelsAnExplicitMatrixAndConfiguredNoise) {
  ImmPredictor predictor;
  testing::PredictorConformanceOptions options;
  options.params = {{"models", std::string("ct, cv")},
                    {"transition_matrix", std::vector<double>{0.9, 0.1, 0.05, 0.95}},
                    {"initial_mode_probabilities", std::vector<double>{0.2, 0.8}},
                    {"measurement_noise", std::string("configured")},
                    {"measurement_variance", std::vector<double>{0.01, 0.01, 0.01}}};
  testing::expect_predictor_conforms(predictor, options);
}

/// The message of the ConfigurationError that configuring with `given` throws, or "".
std::string refusal(const std::map<std::string, ParamValue>& given) {
  ImmPredictor predictor;
  std::vector<ParamIssue> issues;
  const std::optional<Params> params = resolve(predictor.parameters(), given, &issues);
  if (!params) return "schema: " + issues.front().message;
  try {
    predictor.configure(*params, PluginContext{});
  } catch (const ConfigurationError& e) {
    return e.what();
  }
  return {};
}

void expect_refused(const std::map<std::string, ParamValue>& given, const std::string& words) {
  const std::string message = refusal(given);
  EXPECT_NE(message.find(words), std::string::npos) << "message: '" << message << "'";
}

TEST(ImmPredictor, RefusesBadModelLists) {
  expect_refused({{"models", std::string("cv, turn")}}, "models names 'turn'");
  expect_refused({{"models", std::string("cv, cv")}}, "twice");
  expect_refused({{"models", std::string(" ")}}, "models is empty");
}

TEST(ImmPredictor, RefusesATransitionMatrixOfTheWrongSizeOrWithRowsNotSummingToOne) {
  expect_refused(
      {{"models", std::string("cv, ct")}, {"transition_matrix", std::vector<double>{1.0}}},
      "transition_matrix has 1 entries; with 2 models it needs 4");
  expect_refused({{"models", std::string("cv, ct")},
                  {"transition_matrix", std::vector<double>{0.9, 0.2, 0.1, 0.8}}},
                 "transition_matrix is not a Markov transition matrix: row 0 sums to 1.1");
  EXPECT_EQ(refusal({{"models", std::string("cv, ct")},
                     {"transition_matrix", std::vector<double>{0.9, 0.1, 0.2, 0.8}}}),
            "");
}

TEST(ImmPredictor, RefusesInitialProbabilitiesThatAreNotADistributionOverTheModels) {
  expect_refused({{"initial_mode_probabilities", std::vector<double>{0.5, 0.5}}},
                 "initial_mode_probabilities has 2 entries for 3 models");
  expect_refused({{"initial_mode_probabilities", std::vector<double>{0.5, 0.5, 0.5}}},
                 "initial_mode_probabilities sum to");
}

TEST(ImmPredictor, RefusesKfCvsSharedCombinationsInItsOwnName) {
  expect_refused({{"l_min", std::int64_t{50}}, {"l_max", std::int64_t{20}}},
                 "imm: l_max (20) is smaller than l_min (50)");
  expect_refused({{"measurement_noise", std::string("configured")},
                  {"measurement_variance", std::vector<double>{}}},
                 "imm: measurement_noise is 'configured' but measurement_variance is empty");
}

TEST(ImmPredictor, DefaultTransitionMatrixHasThePersistenceOnItsDiagonal) {
  const ImmOptions options = test::options_with({{"mode_persistence", 0.9}});
  ASSERT_EQ(options.transition.rows(), 3);
  EXPECT_DOUBLE_EQ(options.transition(0, 0), 0.9);
  EXPECT_DOUBLE_EQ(options.transition(0, 2), 0.05);
  EXPECT_EQ(transition_matrix_problem(options.transition), "");
  EXPECT_DOUBLE_EQ(test::options_with({{"models", std::string("cv")}}).transition(0, 0), 1.0);
}

TEST(ImmPredictor, RefusesToMakeFiltersBeforeConfigure) {
  ImmPredictor predictor;
  EXPECT_THROW(predictor.create_filter(test::position_fix(0, Vec3::Zero(), Mat3::Identity())),
               std::logic_error);
}

TEST(ImmPredictor, MakesNoFilterFromAMeasurementWithoutAnyNoiseCovariance) {
  ImmPredictor predictor;
  std::vector<ParamIssue> issues;
  predictor.configure(
      *resolve(predictor.parameters(), {{"measurement_variance", std::vector<double>{}}}, &issues),
      PluginContext{});
  EXPECT_EQ(predictor.create_filter(test::position_fix(0, Vec3::Zero(), Mat3::Zero())), nullptr);
  EXPECT_NE(predictor.create_filter(test::position_fix(0, Vec3::Zero(), 0.01 * Mat3::Identity())),
            nullptr);
}

}  // namespace
}  // namespace foresight::imm
