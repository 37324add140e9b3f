// Test-only: the message with which make_motion refuses an obstacle spec, for the motion tests
// that check what a bad spec is told.
#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "world/motion.hpp"

namespace foresight::testing {

/// The message of the std::invalid_argument that make_motion throws for `spec`; a test failure
/// (and "") when it accepts the spec.
inline std::string motion_rejection(const ObstacleSpec& spec) {
  try {
    make_motion(spec, "");
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  ADD_FAILURE() << "make_motion accepted the spec";
  return {};
}

}  // namespace foresight::testing
