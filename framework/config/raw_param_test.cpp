#include "config/raw_param.hpp"

#include <gtest/gtest.h>

namespace foresight::detail {
namespace {

RawParam scalar(const std::string& text) { return RawParam{false, {text}, {}}; }
RawParam list(std::vector<std::string> items) { return RawParam{true, std::move(items), {}}; }

/// A spec of `type` with any value allowed (a list of any length).
ParamSpec spec_of(ParamType type) {
  ParamSpec spec;
  spec.type = type;
  return spec;
}

/// The converted value; a test failure (with the problem) when the conversion fails.
ParamValue converted(const RawParam& raw, ParamType type) {
  std::string problem;
  auto value = convert_raw_param(raw, spec_of(type), &problem);
  if (!value) {
    ADD_FAILURE() << format_raw(raw) << " as " << to_string(type) << ": " << problem;
    return ParamValue(false);
  }
  return std::move(*value);
}

/// Why the conversion fails; a test failure when it does not.
std::string problem_of(const RawParam& raw, const ParamSpec& spec) {
  std::string problem;
  EXPECT_FALSE(convert_raw_param(raw, spec, &problem)) << format_raw(raw);
  return problem;
}

std::string problem_of(const RawParam& raw, ParamType type) {
  return problem_of(raw, spec_of(type));
}

TEST(ConvertRawParam, Booleans) {
  EXPECT_EQ(converted(scalar("true"), ParamType::boolean), ParamValue(true));
  EXPECT_EQ(converted(scalar("False"), ParamType::boolean), ParamValue(false));
  EXPECT_EQ(problem_of(scalar("yes"), ParamType::boolean), "got \"yes\"");
  EXPECT_EQ(problem_of(scalar("1"), ParamType::boolean), "got \"1\"");
}

TEST(ConvertRawParam, IntegersAreWholeNumbersWithoutDecimalPoint) {
  EXPECT_EQ(converted(scalar("42"), ParamType::integer), ParamValue(std::int64_t{42}));
  EXPECT_EQ(converted(scalar("-7"), ParamType::integer), ParamValue(std::int64_t{-7}));
  EXPECT_EQ(converted(scalar("+7"), ParamType::integer), ParamValue(std::int64_t{7}));
  EXPECT_NE(problem_of(scalar("3.0"), ParamType::integer).find("without a decimal point"),
            std::string::npos);
  EXPECT_NE(problem_of(scalar("1e3"), ParamType::integer).find("without a decimal point"),
            std::string::npos);
  EXPECT_EQ(problem_of(scalar("ten"), ParamType::integer), "got \"ten\"");
  EXPECT_NE(problem_of(scalar("99999999999999999999"), ParamType::integer).find("64-bit"),
            std::string::npos);
}

TEST(ConvertRawParam, RealsAcceptIntegersAndRejectNonFinite) {
  EXPECT_EQ(converted(scalar("2"), ParamType::real), ParamValue(2.0));
  EXPECT_EQ(converted(scalar("-0.25"), ParamType::real), ParamValue(-0.25));
  EXPECT_EQ(converted(scalar("2e-3"), ParamType::real), ParamValue(2e-3));
  EXPECT_EQ(converted(scalar("+1.5"), ParamType::real), ParamValue(1.5));
  for (const char* text : {"inf", "-inf", ".inf", "nan", ".NaN", "1e999"})
    EXPECT_FALSE(problem_of(scalar(text), ParamType::real).empty()) << text;
  EXPECT_NE(problem_of(scalar(".inf"), ParamType::real).find("finite"), std::string::npos);
  EXPECT_EQ(problem_of(scalar("fast"), ParamType::real), "got \"fast\"");
  EXPECT_EQ(problem_of(scalar("1.5m"), ParamType::real), "got \"1.5m\"");
}

TEST(ConvertRawParam, TextTakesAnyScalar) {
  EXPECT_EQ(converted(scalar("3"), ParamType::text), ParamValue(std::string("3")));
  EXPECT_EQ(converted(scalar(""), ParamType::text), ParamValue(std::string()));
}

TEST(ConvertRawParam, ListsOfReals) {
  EXPECT_EQ(converted(list({"1", "2.5", "-3"}), ParamType::real_list),
            ParamValue(std::vector<double>{1.0, 2.5, -3.0}));
  EXPECT_EQ(converted(list({}), ParamType::real_list), ParamValue(std::vector<double>{}));
  EXPECT_EQ(problem_of(list({"1", "x", "3"}), ParamType::real_list),
            "got [1, x, 3] (element 1, x, is not a finite number)");
}

TEST(ConvertRawParam, AScalarForAListOrAListForAScalarIsATypeError) {
  EXPECT_EQ(problem_of(scalar("3"), ParamType::real_list),
            "got the single value 3 (write [3] for a list of one)");
  EXPECT_EQ(problem_of(list({"1", "2"}), ParamType::real), "got the list [1, 2]");
  EXPECT_EQ(problem_of(list({"true"}), ParamType::boolean), "got the list [true]");
  EXPECT_EQ(problem_of(list({"a"}), ParamType::text), "got the list [a]");
}

TEST(ConvertRawParam, TheHintForAScalarWritesAListOfALengthTheSpecAllows) {
  ParamSpec per_axis = spec_of(ParamType::real_list);
  per_axis.sizes({3});
  EXPECT_EQ(problem_of(scalar("10"), per_axis),
            "got the single value 10 (write a list of 3, e.g. [10, 10, 10])");
  per_axis.sizes({0, 3});
  EXPECT_EQ(problem_of(scalar("10"), per_axis),
            "got the single value 10 (write a list of 3, e.g. [10, 10, 10])");
  per_axis.sizes({0, 1, 4, 9});
  EXPECT_EQ(problem_of(scalar("0.5"), per_axis),
            "got the single value 0.5 (write [0.5] for a list of one)");
  per_axis.sizes({0});
  EXPECT_EQ(problem_of(scalar("1"), per_axis), "got the single value 1 (write [])");
}

}  // namespace
}  // namespace foresight::detail
