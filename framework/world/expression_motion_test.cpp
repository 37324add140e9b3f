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

}  // namespace
}  // namespace foresight
