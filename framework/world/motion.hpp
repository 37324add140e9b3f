// Motion: the true trajectory of one obstacle, position and velocity at any time.
//
// make_motion() builds the motion an ObstacleSpec describes and throws std::invalid_argument with
// a message naming the problem (and file:line for a samples file) when it cannot.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "foresight/types.hpp"
#include "world/obstacle_spec.hpp"

namespace foresight {

/// A motion has no finite value at some time (an expression leaving its domain). `axis` is the
/// axis (0, 1, 2) whose formula failed, or -1 when the failure is not one axis'.
class MotionUndefinedError : public std::domain_error {
 public:
  MotionUndefinedError(int axis, const std::string& what) : std::domain_error(what), axis_(axis) {}
  int axis() const { return axis_; }

 private:
  int axis_;
};

class Motion {
 public:
  virtual ~Motion() = default;
  virtual Vec3 position(double t) const = 0;
  virtual Vec3 velocity(double t) const = 0;
  /// The times between which data define the motion (a samples file's first and last time), or
  /// none for a formula, defined at every time.
  virtual std::optional<std::array<double, 2>> data_span() const { return std::nullopt; }
};

/// `base_directory` resolves a relative samples_file. A path (expression, samples) is flown as its
/// `path` timing says. Every expression parameter must be fixed (drawn: draw_parameters()).
std::unique_ptr<Motion> make_motion(const ObstacleSpec& spec, const std::string& base_directory);

}  // namespace foresight
