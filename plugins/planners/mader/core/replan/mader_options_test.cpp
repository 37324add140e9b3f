#include "replan/mader_options.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include "foresight/errors.hpp"

namespace foresight::mader {
namespace {

using ::testing::HasSubstr;

/// The options for `given` on top of the schema's defaults (the host's validation, then the
/// plugin's).
MaderOptions options_for(const std::map<std::string, ParamValue>& given) {
  std::vector<ParamIssue> issues;
  const std::optional<Params> params = resolve(mader_parameters().schema(), given, &issues);
  if (!params) throw ConfigurationError(issues.front().message);
  return mader_options(*params);
}

std::string configuration_error(const std::map<std::string, ParamValue>& given) {
  try {
    options_for(given);
  } catch (const ConfigurationError& error) {
    return error.what();
  }
  return "accepted";
}

TEST(MaderOptions, TheWorkspaceIsUnboundedByDefault) {
  EXPECT_FALSE(options_for({}).workspace.has_value());
}

TEST(MaderOptions, TheWorkspaceIsTheBoxOfItsTwoCorners) {
  const MaderOptions o = options_for({{"workspace_min", std::vector<double>{-3.115, -1.8, 0.0}},
                                      {"workspace_max", std::vector<double>{3.115, 1.8, 2.2}}});
  ASSERT_TRUE(o.workspace.has_value());
  EXPECT_EQ(o.workspace->min(), Vec3(-3.115, -1.8, 0.0));
  EXPECT_EQ(o.workspace->max(), Vec3(3.115, 1.8, 2.2));
}

TEST(MaderOptions, OneCornerAloneIsRefusedByName) {
  EXPECT_THAT(configuration_error({{"workspace_min", std::vector<double>{0, 0, 0}}}),
              HasSubstr("workspace_min and workspace_max must be given together (3 values each); "
                        "got only workspace_min"));
  EXPECT_THAT(configuration_error({{"workspace_max", std::vector<double>{1, 1, 1}}}),
              HasSubstr("got only workspace_max"));
}

TEST(MaderOptions, ACornerNotBelowTheOtherIsRefusedWithItsAxis) {
  EXPECT_THAT(
      configuration_error({{"workspace_min", std::vector<double>{0, 0, 2}},
                           {"workspace_max", std::vector<double>{1, 1, 2}}}),
      HasSubstr(
          "workspace_min must be below workspace_max on every axis (axis z: 2 is not below 2)"));
}

TEST(MaderOptions, ACornerOfTheWrongLengthIsRefusedByTheSchema) {
  EXPECT_THAT(configuration_error({{"workspace_min", std::vector<double>{0, 0}},
                                   {"workspace_max", std::vector<double>{1, 1, 1}}}),
              HasSubstr("parameter 'workspace_min': wrong length"));
}

TEST(MaderOptions, ASearchThatCouldOutgrowItsNodeLimitIsRefusedNamingItsKeys) {
  EXPECT_EQ(configuration_error({{"max_expansions", std::int64_t{80000}}}), "accepted")
      << "5 x 5 x 5 samples and 80000 expansions: 10^7 nodes";
  EXPECT_THAT(configuration_error({{"max_expansions", std::int64_t{80001}}}),
              HasSubstr("samples_x * samples_y * samples_z * max_expansions is 1.00001e+07"));
  EXPECT_THAT(configuration_error({{"samples_x", std::int64_t{50}}}),
              HasSubstr("lower max_expansions or the samples"));
}

}  // namespace
}  // namespace foresight::mader
