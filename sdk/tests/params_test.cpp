#include "foresight/params.hpp"

#include <gtest/gtest.h>

namespace foresight {
namespace {

ParamSchema example_schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("accel_noise", 1.0, "q").greater_than(0.0).in("m^2/s^3"));
  schema.add(ParamSpec::integer("min_steps", 10, "L_min").at_least(1).at_most(1000));
  schema.add(ParamSpec::text("mode", "fast", "how").one_of({"fast", "exact"}));
  schema.add(ParamSpec::real_list("variance", {}, "R diagonal").sizes({0, 3}).at_least(0.0));
  schema.add(ParamSpec::text("file", "", "input").required());
  return schema;
}

TEST(Params, ResolveFillsDefaults) {
  std::vector<ParamIssue> issues;
  const auto params = resolve(example_schema(), {{"file", std::string("a.csv")}}, &issues);
  ASSERT_TRUE(params) << issues.front().message;
  EXPECT_DOUBLE_EQ(params->real("accel_noise"), 1.0);
  EXPECT_EQ(params->integer("min_steps"), 10);
  EXPECT_EQ(params->text("file"), "a.csv");
  EXPECT_THROW(params->real("mode"), std::logic_error);
}

TEST(Params, ResolveReportsEveryProblem) {
  std::vector<ParamIssue> issues;
  const auto params = resolve(example_schema(),
                              {{"acel_noise", 2.0},
                               {"min_steps", std::int64_t{0}},
                               {"mode", std::string("slow")},
                               {"variance", std::vector<double>{1.0, 2.0}}},
                              &issues);
  EXPECT_FALSE(params);
  ASSERT_EQ(issues.size(), 5u);
  auto message_for = [&](const std::string& name) {
    for (const auto& issue : issues)
      if (issue.name == name) return issue.message;
    return std::string("<none>");
  };
  EXPECT_NE(message_for("acel_noise").find("did you mean 'accel_noise'"), std::string::npos);
  EXPECT_NE(message_for("min_steps").find("integer in [1, 1000]"), std::string::npos);
  EXPECT_NE(message_for("mode").find("one of: fast, exact"), std::string::npos);
  EXPECT_NE(message_for("variance").find("of length 0 or 3"), std::string::npos);
  EXPECT_NE(message_for("file").find("missing required"), std::string::npos);
}

TEST(Params, ListLengthsPrintConsecutiveRunsAsARange) {
  EXPECT_EQ(ParamSpec::real_list("v", {}, "").sizes({0, 3}).allowed_sizes(), "0 or 3");
  EXPECT_EQ(ParamSpec::real_list("v", {}, "").sizes({0, 1, 4, 9}).allowed_sizes(),
            "0 or 1 or 4 or 9");
  EXPECT_EQ(ParamSpec::real_list("v", {}, "").sizes_up_to(256).allowed_sizes(), "0 to 256");
  const ParamSpec ids = ParamSpec::real_list("ids", {}, "").sizes_up_to(2);
  EXPECT_EQ(ids.allowed(), "list of reals, of length 0 to 2");
  EXPECT_TRUE(ids.problem_with(std::vector<double>{1.0, 2.0}).empty());
  EXPECT_EQ(ids.problem_with(std::vector<double>{1.0, 2.0, 3.0}),
            "wrong length: expected list of reals, of length 0 to 2, got 3 elements");
}

TEST(Params, IntegerBoundsAreWrittenInFull) {
  EXPECT_EQ(ParamSpec::integer("n", 1, "").at_least(1).at_most(1e6).allowed(),
            "integer in [1, 1000000]");
  EXPECT_EQ(ParamSpec::real("x", 1, "").at_least(0.5).at_most(4294967295.0).allowed(),
            "real in [0.5, 4294967295]");
  EXPECT_EQ(ParamSpec::real("x", 1, "").greater_than(0.0).at_most(1e308).allowed(),
            "real in (0, 1e+308]");
}

TEST(Params, ExclusiveMinimumRejectsTheBound) {
  const ParamSpec spec = ParamSpec::real("q", 1.0, "").greater_than(0.0);
  EXPECT_FALSE(spec.problem_with(0.0).empty());
  EXPECT_TRUE(spec.problem_with(1e-9).empty());
  EXPECT_FALSE(spec.problem_with(std::numeric_limits<double>::quiet_NaN()).empty());
}

TEST(Params, ClosestNameSuggestsOnlyPlausibleTypos) {
  EXPECT_EQ(closest_name("kf_vc", {"kf_cv", "hold_last", "oracle"}), "kf_cv");
  EXPECT_EQ(closest_name("zzzzzz", {"kf_cv", "hold_last", "oracle"}), "");
  EXPECT_EQ(name_distance("ab", "ba"), 1u);
  EXPECT_EQ(closest_name("acel_noise", {"accel_noise_density", "gate_probability"}),
            "accel_noise_density");
  EXPECT_EQ(closest_name("gate", {"accel_noise_density", "gate_probability"}), "gate_probability");
  EXPECT_EQ(closest_name("xyz", {"accel_noise_density", "gate_probability"}), "");
}

}  // namespace
}  // namespace foresight
