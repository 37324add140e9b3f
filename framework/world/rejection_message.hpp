// Test-only: the message with which a world function refuses bad input, for the world tests that
// check what a bad spec, layout or file is told.
#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "world/motion.hpp"

namespace foresight::testing {

/// The message of the std::invalid_argument that `call` throws; a test failure (and "") when it
/// throws none.
template <typename Call>
std::string rejection_message(Call&& call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  ADD_FAILURE() << "the input was accepted";
  return {};
}

/// The message with which make_motion refuses `spec`.
inline std::string motion_rejection(const ObstacleSpec& spec) {
  return rejection_message([&spec] { make_motion(spec, ""); });
}

}  // namespace foresight::testing
