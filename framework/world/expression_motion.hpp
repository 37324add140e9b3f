// Expression motion: an obstacle whose position is three muparser expressions of t (seconds), one
// per axis, so that users can add a motion without compiling, e.g. x = "3*cos(0.5*t)".
//
// The formulas may use named parameters (constants, e.g. the amplitude `a`; drawn per seed before
// the motion is built) and named definitions (sub-expressions, e.g. a time warp
// `w = t - 0.8*sin(t)/1`, written once and used by every axis). A definition may use the
// parameters and the definitions before it; it stands for its formula in parentheses, so
// `sin(w)` is `sin((t - 0.8*sin(t)/1))`. Names are identifiers ([A-Za-z_][A-Za-z0-9_]*), unique,
// and neither t nor a constant or function muparser knows.
//
// The expressions are checked when the motion is built: a parse error names the axis (or the
// definition), the expression and muparser's message and position; a name that is none of t, the
// parameters and the definitions is an error naming it; each axis is evaluated at t = 0 and must
// be finite. Besides muparser's built-ins (sin, cos, exp, sqrt, abs, min, max, ^, ?:, _e ...) the
// constants `pi` and `_pi` are the double nearest pi (muparser's GCC build truncates _pi to
// 3.141592653589). The velocity is muparser's five-point numerical derivative (Parser::Diff) with
// a fixed step of 1e-3 s. Evaluation is not thread-safe (muparser keeps state); calls come from one
// thread.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "world/motion.hpp"

namespace foresight::detail {

/// Longest formula, in characters, after definitions are substituted (muparser's own limit):
/// nested definitions could otherwise grow a formula exponentially.
inline constexpr std::size_t kMaxExpandedExpression = 20000;

/// Throws std::invalid_argument on an invalid expression, name or parameter (every parameter must
/// be fixed: drawn already). position() and velocity() throw MotionUndefinedError (a
/// std::domain_error) naming the axis, expression and t when the result is not finite.
std::unique_ptr<Motion> make_expression_motion(
    const std::array<std::string, 3>& expressions,
    const std::vector<ExpressionParameter>& parameters = {},
    const std::vector<ExpressionDefinition>& definitions = {});

}  // namespace foresight::detail
