// number_text: how error messages of framework/world print a number or a vector (10 significant
// digits, so that a rejected value reads as the user wrote it).
#pragma once

#include <sstream>
#include <string>

#include "foresight/types.hpp"

namespace foresight::detail {

inline std::string number_text(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

inline std::string number_text(const Vec3& value) {
  return "[" + number_text(value.x()) + ", " + number_text(value.y()) + ", " +
         number_text(value.z()) + "]";
}

}  // namespace foresight::detail
