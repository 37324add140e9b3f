#include "world/expression_motion.hpp"

#include <muParser.h>

#include <cmath>
#include <stdexcept>

#include "world/number_text.hpp"

namespace foresight::detail {
namespace {

constexpr std::array<const char*, 3> kAxisNames = {"x", "y", "z"};
/// Step of the five-point derivative: its truncation error (~h^4) and rounding error
/// (~1e-16 |q| / h) are both far below a millimetre per second for motions on time scales of
/// 0.1 s or more.
constexpr double kDerivativeStep = 1e-3;

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

bool is_blank(const std::string& text) {
  return text.find_first_not_of(" \t\r\n") == std::string::npos;
}

/// A parser of one axis' expression, reading the variable t from `*t`.
void prepare_parser(mu::Parser& parser, const std::string& expression, double* t) {
  parser.DefineVar("t", t);
  // muparser's own _pi is 3.141592653589 when built with GCC (deliberately, for speed).
  parser.DefineConst("pi", kPi);
  parser.DefineConst("_pi", kPi);
  parser.SetExpr(expression);
}

/// Names other than t that the expression uses as variables, or empty when it does not parse even
/// with undefined variables allowed (the error then lies elsewhere).
std::string foreign_variables(const std::string& expression) {
  mu::Parser probe;
  double t = 0.0;
  std::string names;
  try {
    prepare_parser(probe, expression, &t);
    for (const auto& [name, storage] : probe.GetUsedVar()) {
      if (name != "t") names += (names.empty() ? "" : ", ") + quoted(name);
    }
  } catch (const mu::Parser::exception_type&) {
    return {};
  }
  return names;
}

std::string describe_parse_error(const std::string& axis, const std::string& expression,
                                 const mu::Parser::exception_type& error) {
  const std::string where = "expression motion: the " + axis + " expression " + quoted(expression);
  const std::string foreign = foreign_variables(expression);
  if (!foreign.empty()) {
    return where + " uses the variable(s) " + foreign + "; the only variable is t (seconds)";
  }
  std::string message = where + " does not parse at position " + std::to_string(error.GetPos()) +
                        ": " + error.GetMsg();
  if (error.GetCode() == mu::ecUNASSIGNABLE_TOKEN) {
    message += " (" + quoted(error.GetToken()) + " is not a function or constant muparser knows)";
  }
  return message;
}

class ExpressionMotion final : public Motion {
 public:
  explicit ExpressionMotion(const std::array<std::string, 3>& expressions)
      : expressions_(expressions) {
    for (std::size_t axis = 0; axis < 3; ++axis) prepare_axis(axis);
  }
  // Each parser holds the address of t_.
  ExpressionMotion(const ExpressionMotion&) = delete;
  ExpressionMotion& operator=(const ExpressionMotion&) = delete;

  Vec3 position(double t) const override {
    Vec3 position;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      t_ = t;
      position[axis] = finite_or_throw(axis, "position", t, parsers_[axis].Eval());
    }
    return position;
  }

  Vec3 velocity(double t) const override {
    Vec3 velocity;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      velocity[axis] =
          finite_or_throw(axis, "velocity", t, parsers_[axis].Diff(&t_, t, kDerivativeStep));
    }
    return velocity;
  }

 private:
  void prepare_axis(std::size_t axis) {
    const std::string& expression = expressions_[axis];
    const std::string axis_name = kAxisNames[axis];
    if (is_blank(expression)) {
      throw std::invalid_argument("expression motion: the " + axis_name +
                                  " expression is empty (give a formula in t, e.g. \"2*t\")");
    }
    double at_zero = 0.0;
    try {
      prepare_parser(parsers_[axis], expression, &t_);
      t_ = 0.0;
      at_zero = parsers_[axis].Eval();
    } catch (const mu::Parser::exception_type& error) {
      throw std::invalid_argument(describe_parse_error(axis_name, expression, error));
    }
    if (!std::isfinite(at_zero)) {
      throw std::invalid_argument("expression motion: the " + axis_name + " expression " +
                                  quoted(expression) + " is not finite at t = 0 (got " +
                                  number_text(at_zero) + ")");
    }
  }

  double finite_or_throw(std::size_t axis, const char* what, double t, double value) const {
    if (std::isfinite(value)) return value;
    throw MotionUndefinedError(static_cast<int>(axis),
                               "expression motion: the " + std::string(kAxisNames[axis]) + " " +
                                   what + " of " + quoted(expressions_[axis]) +
                                   " is not finite at t = " + number_text(t) + " (got " +
                                   number_text(value) + ")");
  }

  std::array<std::string, 3> expressions_;
  // muparser evaluates through a variable it holds the address of, and keeps evaluation state in
  // the parser: both change in const calls, which come from one thread.
  mutable double t_ = 0.0;
  mutable std::array<mu::Parser, 3> parsers_;
};

}  // namespace

std::unique_ptr<Motion> make_expression_motion(const std::array<std::string, 3>& expressions) {
  return std::make_unique<ExpressionMotion>(expressions);
}

}  // namespace foresight::detail
