// Expression motion: muparser formulas of t, their derivatives, and the messages for bad ones.
#include "world/expression_motion.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "world/motion.hpp"
#include "world/rejection_message.hpp"

namespace foresight {
namespace {

using ::testing::HasSubstr;
using testing::motion_rejection;

ObstacleSpec expression_spec(const std::string& x, const std::string& y, const std::string& z) {
  ObstacleSpec spec;
  spec.kind = MotionKind::expression;
  spec.expressions = {x, y, z};
  return spec;
}

TEST(ExpressionMotion, EvaluatesEachAxisAndItsDerivative) {
  const auto motion = make_motion(expression_spec("2*t", "sin(t)", "1"), "");
  for (double t = -3.0; t < 20.0; t += 0.7) {
    EXPECT_LT((motion->position(t) - Vec3(2.0 * t, std::sin(t), 1.0)).norm(), 1e-15) << t;
    // Five-point stencil with h = 1e-3: truncation h^4/30 |q^(5)|, rounding ~ 1e-16 |q| / h.
    EXPECT_LT((motion->velocity(t) - Vec3(2.0, std::cos(t), 0.0)).norm(), 1e-10) << t;
  }
}

TEST(ExpressionMotion, KnowsPiAndMuparserBuiltins) {
  const auto motion = make_motion(expression_spec("cos(pi*t)", "_pi", "t > 1 ? 3 : t^2"), "");
  EXPECT_LT((motion->position(0.5) - Vec3(std::cos(kPi * 0.5), kPi, 0.25)).norm(), 1e-15);
  EXPECT_NEAR(motion->position(2.0).z(), 3.0, 0.0);
}

TEST(ExpressionMotion, NamesAMisspelledFunction) {
  const std::string message = motion_rejection(expression_spec("sinn(t)", "0", "0"));
  EXPECT_THAT(message, HasSubstr("the x expression \"sinn(t)\" does not parse at position 0"));
  EXPECT_THAT(message, HasSubstr("\"sinn\" is not a function or constant muparser knows"));
}

TEST(ExpressionMotion, NamesAVariableOtherThanT) {
  EXPECT_THAT(motion_rejection(expression_spec("0", "t + y*speed", "0")),
              HasSubstr("the y expression \"t + y*speed\" uses the variable(s) \"speed\", \"y\"; "
                        "the only variable is t"));
}

TEST(ExpressionMotion, ReportsMuparserSyntaxErrorsWithPosition) {
  EXPECT_THAT(motion_rejection(expression_spec("0", "0", "t +")),
              HasSubstr("the z expression \"t +\" does not parse at position"));
  EXPECT_THAT(motion_rejection(expression_spec("0", "0", "t +")), HasSubstr("Unexpected end"));
  EXPECT_THAT(motion_rejection(expression_spec("sin(t", "0", "0")),
              HasSubstr("the x expression \"sin(t\" does not parse at position"));
}

TEST(ExpressionMotion, RejectsAnEmptyExpression) {
  EXPECT_THAT(motion_rejection(expression_spec("t", "  ", "0")),
              HasSubstr("the y expression is empty"));
}

TEST(ExpressionMotion, RejectsAnExpressionNotFiniteAtZero) {
  EXPECT_THAT(motion_rejection(expression_spec("t", "0", "1/t")),
              HasSubstr("the z expression \"1/t\" is not finite at t = 0"));
}

TEST(ExpressionMotion, ThrowsWhenItLeavesItsDomainLater) {
  const auto motion = make_motion(expression_spec("sqrt(1 - t)", "0", "0"), "");
  EXPECT_NO_THROW(motion->position(0.5));
  EXPECT_THROW(motion->position(2.0), std::domain_error);
  EXPECT_THROW(motion->velocity(2.0), std::domain_error);
}

TEST(ExpressionMotion, SaysWhichAxisLeftItsDomain) {
  const auto motion = make_motion(expression_spec("t", "0", "sqrt(1 - t)"), "");
  try {
    motion->position(2.0);
    FAIL() << "no MotionUndefinedError";
  } catch (const MotionUndefinedError& error) {
    EXPECT_EQ(error.axis(), 2);
    EXPECT_THAT(error.what(),
                HasSubstr("the z position of \"sqrt(1 - t)\" is not finite at t = 2"));
  }
}

ObstacleSpec warped_spec() {
  ObstacleSpec spec = expression_spec("a*cos(w)", "a*sin(w)", "h");
  spec.parameters = {{"a", Draw::fixed(3.0)}, {"h", Draw::fixed(1.5)}, {"c", Draw::fixed(0.5)}};
  spec.definitions = {{"w", "t - c*sin(t)"}};
  return spec;
}

TEST(ExpressionMotion, ParametersAreConstantsAndDefinitionsStandForTheirFormulas) {
  const auto motion = make_motion(warped_spec(), "");
  for (double t = 0.0; t < 10.0; t += 0.9) {
    const double w = t - 0.5 * std::sin(t);
    EXPECT_LT((motion->position(t) - Vec3(3.0 * std::cos(w), 3.0 * std::sin(w), 1.5)).norm(), 1e-14)
        << t;
    const double rate = 1.0 - 0.5 * std::cos(t);
    EXPECT_LT(
        (motion->velocity(t) - Vec3(-3.0 * std::sin(w), 3.0 * std::cos(w), 0.0) * rate).norm(),
        1e-9)
        << t;
  }
}

TEST(ExpressionMotion, DefinitionsUseTheOnesBeforeThem) {
  ObstacleSpec spec = expression_spec("v", "0", "0");
  spec.definitions = {{"u", "2*t"}, {"v", "u + u"}};
  EXPECT_NEAR(make_motion(spec, "")->position(1.5).x(), 6.0, 1e-15);
  spec.definitions = {{"v", "u + 1"}, {"u", "2*t"}};
  EXPECT_THAT(motion_rejection(spec),
              HasSubstr("the definition v \"u + 1\" uses the variable(s) \"u\""));
  EXPECT_THAT(motion_rejection(spec), HasSubstr("u is defined after it"));
}

TEST(ExpressionMotion, AnAxisUsingAnUnknownNameListsTheNamesItMayUse) {
  ObstacleSpec spec = warped_spec();
  spec.expressions[2] = "h + b";
  EXPECT_THAT(motion_rejection(spec),
              HasSubstr("the z expression \"h + b\" uses the variable(s) \"b\"; the names a "
                        "formula may use are t (seconds), the parameters a, h, c, the definitions "
                        "before it: w"));
}

TEST(ExpressionMotion, AParseErrorInADefinitionNamesIt) {
  ObstacleSpec spec = warped_spec();
  spec.definitions = {{"w", "t - c*sin(t"}};
  EXPECT_THAT(motion_rejection(spec), HasSubstr("the definition w \"t - c*sin(t\" does not parse"));
  spec = warped_spec();
  spec.expressions[0] = "a*cos(w";
  EXPECT_THAT(motion_rejection(spec),
              HasSubstr("(with its definitions substituted: \"a*cos((t - c*sin(t))\")"));
}

TEST(ExpressionMotion, NamesMustBeFreeAndUnique) {
  ObstacleSpec spec = warped_spec();
  spec.parameters.push_back({"sin", Draw::fixed(1.0)});
  EXPECT_THAT(motion_rejection(spec), HasSubstr("the parameter name \"sin\" is taken"));
  spec = warped_spec();
  spec.parameters.push_back({"t", Draw::fixed(1.0)});
  EXPECT_THAT(motion_rejection(spec), HasSubstr("\"t\" is taken"));
  spec = warped_spec();
  spec.definitions.push_back({"a", "2"});
  EXPECT_THAT(motion_rejection(spec), HasSubstr("\"a\" is given twice"));
  spec = warped_spec();
  spec.parameters.push_back({"2x", Draw::fixed(1.0)});
  EXPECT_THAT(motion_rejection(spec), HasSubstr("is not a name"));
}

TEST(ExpressionMotion, ASubstitutionThatExplodesIsRefused) {
  ObstacleSpec spec = expression_spec("d20", "0", "0");
  spec.definitions = {{"d0", "t"}};
  for (int k = 1; k <= 20; ++k)
    spec.definitions.push_back(
        {"d" + std::to_string(k), "d" + std::to_string(k - 1) + "+d" + std::to_string(k - 1)});
  EXPECT_THAT(motion_rejection(spec), HasSubstr("characters once its definitions are substituted"));
}

TEST(ExpressionMotion, ADrawnParameterMustBeDrawnFirst) {
  ObstacleSpec spec = warped_spec();
  spec.parameters[0].value = Draw{Draw::Kind::uniform, {1.0, 3.0}};
  EXPECT_THROW(make_motion(spec, ""), std::logic_error);
}

}  // namespace
}  // namespace foresight
