// Draw: a number a scenario either gives or draws afresh for every run seed: fixed, uniform in
// [low, high], normal (mean, standard deviation), or one of a list with equal odds.
//
// Draws make seeds into samples: an expression motion whose amplitude is `uniform [1, 3]` flies a
// different path for every seed, where a formula of t alone flies the same path for all of them.
// A draw consumes its stream (world/seeded_stream.hpp) in a fixed way, so the same seed gives the
// same value on every platform: uniform and choice one engine output, normal one Box-Muller
// half, fixed nothing.
#pragma once

#include <string>
#include <vector>

#include "world/seeded_stream.hpp"

namespace foresight {

struct Draw {
  enum class Kind { fixed, uniform, normal, choice };

  Kind kind = Kind::fixed;
  /// fixed: {value}; uniform: {low, high}; normal: {mean, standard deviation}; choice: the values.
  std::vector<double> values{0.0};

  static Draw fixed(double value) { return Draw{Kind::fixed, {value}}; }

  bool is_fixed() const { return kind == Kind::fixed; }
  /// The value of a fixed draw; throws std::logic_error for any other kind (a draw not yet made).
  double value() const;
  /// A value drawn from `stream` (a fixed draw returns its value and draws nothing).
  double sample(SeededStream& stream) const;
  /// Why the draw cannot be used (a wrong count of values, low > high, a negative deviation, a
  /// value that is not finite), or empty.
  std::string problem() const;
  /// "2.5", "uniform [1, 3]", "normal (0, 0.5)", "choice [-1, 1]": as messages and docs write it.
  std::string describe() const;
};

}  // namespace foresight
