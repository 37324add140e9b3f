#include "replan/rmader_options.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "foresight/errors.hpp"

namespace foresight::mader {
namespace {

using ::testing::HasSubstr;

/// The host's validation against the schema: the first issue, or "accepted".
std::string first_issue(const std::map<std::string, ParamValue>& given) {
  std::vector<ParamIssue> issues;
  return resolve(rmader_parameters().schema(), given, &issues) ? "accepted"
                                                               : issues.front().message;
}

TEST(RmaderOptions, DefaultsAreRmadersAndMadersOwn) {
  std::vector<ParamIssue> issues;
  const std::optional<Params> params = resolve(rmader_parameters().schema(), {}, &issues);
  ASSERT_TRUE(params);
  const RmaderOptions o = rmader_options(*params);
  EXPECT_EQ(o.delay_check, 0.075);
  EXPECT_EQ(o.rechecks, 5);
  EXPECT_FALSE(o.check);
  EXPECT_FALSE(o.adaptive.enabled);
  EXPECT_EQ(o.adaptive.window, 10);
  EXPECT_EQ(o.adaptive.weight, 0.5);
  EXPECT_EQ(o.mader.factor_alpha, MaderOptions().factor_alpha)
      << "the shared settings keep mader's defaults";
}

TEST(RmaderOptions, OutOfRangeValuesNameTheirKey) {
  EXPECT_THAT(first_issue({{"delay_check", 0.0}}), HasSubstr("delay_check"));
  EXPECT_THAT(first_issue({{"delay_check_rechecks", std::int64_t{0}}}),
              HasSubstr("delay_check_rechecks"));
  EXPECT_THAT(first_issue({{"adaptive_weight", 1.5}}), HasSubstr("adaptive_weight"));
  EXPECT_THAT(first_issue({{"adaptive_window", std::int64_t{0}}}), HasSubstr("adaptive_window"));
  EXPECT_THAT(first_issue({{"adaptive_margin", -0.1}}), HasSubstr("adaptive_margin"));
  EXPECT_EQ(first_issue({{"delay_check", 0.35}, {"check", true}}), "accepted");
}

}  // namespace
}  // namespace foresight::mader
