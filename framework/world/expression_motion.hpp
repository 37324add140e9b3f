// Expression motion: an obstacle whose position is three muparser expressions of t (seconds), one
// per axis, so that users can add a motion without compiling, e.g. x = "3*cos(0.5*t)".
//
// The expressions are checked when the motion is built: a parse error names the axis, the
// expression and muparser's message and position; any variable other than t is an error naming
// it; each axis is evaluated at t = 0 and must be finite. Besides muparser's built-ins (sin, cos,
// exp, sqrt, abs, min, max, ^, ?:, _e ...) the constants `pi` and `_pi` are the double nearest
// pi (muparser's GCC build truncates _pi to 3.141592653589). The velocity is
// muparser's five-point numerical derivative (Parser::Diff) with a fixed step of 1e-3 s.
// Evaluation is not thread-safe (muparser keeps state); calls come from one thread.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "world/motion.hpp"

namespace foresight::detail {

/// Throws std::invalid_argument on an invalid expression. position() and velocity() throw
/// MotionUndefinedError naming the axis, expression and t when the result is not finite.
std::unique_ptr<Motion> make_expression_motion(const std::array<std::string, 3>& expressions);

}  // namespace foresight::detail
