#include "world/expression_motion.hpp"

#include <muParser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "world/number_text.hpp"

namespace foresight::detail {
namespace {

constexpr std::array<const char*, 3> kAxisNames = {"x", "y", "z"};
/// Step of the five-point derivative: its truncation error (~h^4) and rounding error
/// (~1e-16 |q| / h) are both far below a millimetre per second for motions on time scales of
/// 0.1 s or more.
constexpr double kDerivativeStep = 1e-3;
static_assert(kMaxExpandedExpression <= static_cast<std::size_t>(mu::MaxLenExpression),
              "muparser refuses longer formulas itself, with a message that names no limit");
/// How much of a substituted formula a message shows.
constexpr std::size_t kShownFormula = 200;

using Constants = std::vector<std::pair<std::string, double>>;
/// Each definition's name and its formula with the definitions before it substituted.
using ExpandedDefinitions = std::vector<std::pair<std::string, std::string>>;

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

bool is_blank(const std::string& text) {
  return text.find_first_not_of(" \t\r\n") == std::string::npos;
}

bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

bool is_identifier(const std::string& name) {
  return !name.empty() && is_name_start(name.front()) &&
         std::all_of(name.begin(), name.end(), is_name_char);
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

/// A parser of one formula, reading the variable t from `*t`, with the parameters as constants.
void prepare_parser(mu::Parser& parser, const std::string& expression, double* t,
                    const Constants& constants) {
  parser.DefineVar("t", t);
  // muparser's own _pi is 3.141592653589 when built with GCC (deliberately, for speed).
  parser.DefineConst("pi", kPi);
  parser.DefineConst("_pi", kPi);
  for (const auto& [name, value] : constants) parser.DefineConst(name, value);
  parser.SetExpr(expression);
}

/// What the formulas may use besides muparser's built-ins, for messages.
struct Vocabulary {
  std::vector<std::string> parameters;
  std::vector<std::string> definitions;

  std::string describe() const {
    if (parameters.empty() && definitions.empty()) return "the only variable is t (seconds)";
    std::string text = "the names a formula may use are t (seconds)";
    if (!parameters.empty()) text += ", the parameters " + joined(parameters);
    if (!definitions.empty()) text += ", the definitions before it: " + joined(definitions);
    return text;
  }
};

/// `expression` with each defined name replaced by its formula in parentheses. A name is a run of
/// name characters that does not continue a number (the `e3` of `2e3`). `what` names the formula
/// in the error when the result grows past kMaxExpandedExpression.
std::string substituted(const std::string& expression, const ExpandedDefinitions& definitions,
                        const std::string& what) {
  if (definitions.empty()) return expression;
  std::string out;
  std::size_t i = 0;
  while (i < expression.size()) {
    const bool continues_token =
        i > 0 && (is_name_char(expression[i - 1]) || expression[i - 1] == '.');
    if (!is_name_start(expression[i]) || continues_token) {
      out += expression[i++];
      continue;
    }
    std::size_t end = i;
    while (end < expression.size() && is_name_char(expression[end])) ++end;
    const std::string name = expression.substr(i, end - i);
    const auto found =
        std::find_if(definitions.begin(), definitions.end(),
                     [&name](const auto& definition) { return definition.first == name; });
    out += found == definitions.end() ? name : "(" + found->second + ")";
    if (out.size() > kMaxExpandedExpression)
      throw std::invalid_argument("expression motion: " + what + " is longer than " +
                                  std::to_string(kMaxExpandedExpression) +
                                  " characters once its definitions are substituted");
    i = end;
  }
  return out;
}

/// Names other than t and the constants that the expression uses as variables, or empty when it
/// does not parse even with undefined variables allowed (the error then lies elsewhere).
std::vector<std::string> foreign_variables(const std::string& expression,
                                           const Constants& constants) {
  mu::Parser probe;
  double t = 0.0;
  std::vector<std::string> names;
  try {
    prepare_parser(probe, expression, &t, constants);
    for (const auto& [name, storage] : probe.GetUsedVar())
      if (name != "t") names.push_back(name);
  } catch (const mu::Parser::exception_type&) {
    return {};
  }
  return names;
}

/// `what` ("the x expression "..."") with, when definitions changed it, the formula parsed.
std::string formula_text(const std::string& what, const std::string& written,
                         const std::string& parsed) {
  const std::string text = what + " " + quoted(written);
  if (parsed == written) return text;
  const std::string shown = parsed.size() <= kShownFormula
                                ? quoted(parsed)
                                : quoted(parsed.substr(0, kShownFormula)) + "... (" +
                                      std::to_string(parsed.size()) + " characters)";
  return text + " (with its definitions substituted: " + shown + ")";
}

std::string describe_parse_error(const std::string& what, const std::string& written,
                                 const std::string& parsed, const Constants& constants,
                                 const Vocabulary& vocabulary,
                                 const std::vector<std::string>& later_definitions,
                                 const mu::Parser::exception_type& error) {
  const std::string where = "expression motion: " + formula_text(what, written, parsed);
  const std::vector<std::string> foreign = foreign_variables(parsed, constants);
  if (!foreign.empty()) {
    std::vector<std::string> quoted_names;
    std::vector<std::string> too_early;
    for (const std::string& name : foreign) {
      quoted_names.push_back(quoted(name));
      if (std::find(later_definitions.begin(), later_definitions.end(), name) !=
          later_definitions.end())
        too_early.push_back(name);
    }
    std::string message =
        where + " uses the variable(s) " + joined(quoted_names) + "; " + vocabulary.describe();
    if (!too_early.empty())
      message += " (" + joined(too_early) +
                 " is defined after it: a definition may use only those before it)";
    return message;
  }
  std::string message = where + " does not parse at position " + std::to_string(error.GetPos()) +
                        ": " + error.GetMsg();
  if (error.GetCode() == mu::ecUNASSIGNABLE_TOKEN) {
    message += " (" + quoted(error.GetToken()) + " is not a function or constant muparser knows)";
  }
  return message;
}

/// Checks the parameters' and definitions' names and returns the parameters as constants.
Constants checked_constants(const std::vector<ExpressionParameter>& parameters,
                            const std::vector<ExpressionDefinition>& definitions) {
  const mu::Parser builtins;
  std::vector<std::string> seen;
  const auto check_name = [&](const std::string& name, const char* kind) {
    const std::string where =
        std::string("expression motion: the ") + kind + " name " + quoted(name);
    if (!is_identifier(name))
      throw std::invalid_argument(where + " is not a name ([A-Za-z_][A-Za-z0-9_]*)");
    if (name == "t" || name == "pi" || name == "_pi" || builtins.GetConst().count(name) != 0 ||
        builtins.GetFunDef().count(name) != 0)
      throw std::invalid_argument(where +
                                  " is taken (by t, or a constant or function muparser knows)");
    if (std::find(seen.begin(), seen.end(), name) != seen.end())
      throw std::invalid_argument(where +
                                  " is given twice (parameters and definitions share "
                                  "one set of names)");
    seen.push_back(name);
  };
  Constants constants;
  for (const ExpressionParameter& parameter : parameters) {
    check_name(parameter.name, "parameter");
    if (!parameter.value.is_fixed())
      throw std::logic_error("expression motion: the parameter " + quoted(parameter.name) + " (" +
                             parameter.value.describe() + ") has not been drawn");
    if (!std::isfinite(parameter.value.value()))
      throw std::invalid_argument("expression motion: the parameter " + quoted(parameter.name) +
                                  " is not finite");
    constants.emplace_back(parameter.name, parameter.value.value());
  }
  for (const ExpressionDefinition& definition : definitions)
    check_name(definition.name, "definition");
  return constants;
}

class ExpressionMotion final : public Motion {
 public:
  ExpressionMotion(const std::array<std::string, 3>& expressions,
                   const std::vector<ExpressionParameter>& parameters,
                   const std::vector<ExpressionDefinition>& definitions)
      : expressions_(expressions), constants_(checked_constants(parameters, definitions)) {
    for (const ExpressionParameter& parameter : parameters)
      vocabulary_.parameters.push_back(parameter.name);
    ExpandedDefinitions expanded;
    for (std::size_t k = 0; k < definitions.size(); ++k) {
      expanded.emplace_back(definitions[k].name, expand_definition(definitions, k, expanded));
      vocabulary_.definitions.push_back(definitions[k].name);
    }
    for (std::size_t axis = 0; axis < 3; ++axis) prepare_axis(axis, expanded);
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
  /// Definition k with the ones before it substituted, checked to parse.
  std::string expand_definition(const std::vector<ExpressionDefinition>& definitions, std::size_t k,
                                const ExpandedDefinitions& before) const {
    const ExpressionDefinition& definition = definitions[k];
    const std::string what = "the definition " + definition.name;
    if (is_blank(definition.expression))
      throw std::invalid_argument("expression motion: " + what + " is empty");
    const std::string parsed = substituted(definition.expression, before, what);
    std::vector<std::string> later;
    for (std::size_t j = k + 1; j < definitions.size(); ++j) later.push_back(definitions[j].name);
    mu::Parser probe;
    double t = 0.0;
    try {
      prepare_parser(probe, parsed, &t, constants_);
      probe.Eval();  // muparser parses on the first evaluation; the value may be anything
    } catch (const mu::Parser::exception_type& error) {
      throw std::invalid_argument(describe_parse_error(what, definition.expression, parsed,
                                                       constants_, vocabulary_, later, error));
    }
    return parsed;
  }

  void prepare_axis(std::size_t axis, const ExpandedDefinitions& definitions) {
    const std::string& expression = expressions_[axis];
    const std::string what = std::string("the ") + kAxisNames[axis] + " expression";
    if (is_blank(expression)) {
      throw std::invalid_argument("expression motion: " + what +
                                  " is empty (give a formula in t, e.g. \"2*t\")");
    }
    const std::string parsed = substituted(expression, definitions, what);
    double at_zero = 0.0;
    try {
      prepare_parser(parsers_[axis], parsed, &t_, constants_);
      t_ = 0.0;
      at_zero = parsers_[axis].Eval();
    } catch (const mu::Parser::exception_type& error) {
      throw std::invalid_argument(
          describe_parse_error(what, expression, parsed, constants_, vocabulary_, {}, error));
    }
    if (!std::isfinite(at_zero)) {
      throw std::invalid_argument("expression motion: " + formula_text(what, expression, parsed) +
                                  " is not finite at t = 0 (got " + number_text(at_zero) + ")");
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
  Constants constants_;
  Vocabulary vocabulary_;
  // muparser evaluates through a variable it holds the address of, and keeps evaluation state in
  // the parser: both change in const calls, which come from one thread.
  mutable double t_ = 0.0;
  mutable std::array<mu::Parser, 3> parsers_;
};

}  // namespace

std::unique_ptr<Motion> make_expression_motion(
    const std::array<std::string, 3>& expressions,
    const std::vector<ExpressionParameter>& parameters,
    const std::vector<ExpressionDefinition>& definitions) {
  return std::make_unique<ExpressionMotion>(expressions, parameters, definitions);
}

}  // namespace foresight::detail
