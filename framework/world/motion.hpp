// Motion: the true trajectory of one obstacle, position and velocity at any time.
//
// make_motion() builds the motion an ObstacleSpec describes and throws std::invalid_argument with
// a message naming the problem (and file:line for a samples file) when it cannot.
#pragma once

#include <memory>
#include <string>

#include "foresight/types.hpp"
#include "world/obstacle_spec.hpp"

namespace foresight {

class Motion {
 public:
  virtual ~Motion() = default;
  virtual Vec3 position(double t) const = 0;
  virtual Vec3 velocity(double t) const = 0;
};

/// `base_directory` resolves a relative samples_file.
std::unique_ptr<Motion> make_motion(const ObstacleSpec& spec, const std::string& base_directory);

}  // namespace foresight
